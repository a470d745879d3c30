#pragma once
// Numbers as text: the shortest form that reads back to the same value.

#include <optional>
#include <string>
#include <string_view>

namespace gac {

/// Shortest decimal text that parses back to exactly `value` ("0.1", "5", "1e-07", "nan", "inf").
std::string formatNumber(double value);
/// Shortest decimal text that parses back to exactly the float `value`.
std::string formatNumber(float value);

/// The whole of `text` as a double (surrounding spaces allowed; "nan"/"inf" accepted so
/// that validation can name them); nullopt if it is not a number.
std::optional<double> parseNumber(std::string_view text);
/// The whole of `text` as a 64-bit integer (surrounding spaces allowed); nullopt if it is
/// not an integer or does not fit.
std::optional<long long> parseInteger(std::string_view text);

}  // namespace gac
