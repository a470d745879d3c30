#pragma once
// Problems found in user input, each tied to the place it concerns.

#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace gac {

enum class Severity { Warning, Error };

/// The message for a name that is none of `names` (the allowed ones, comma-separated):
/// unknown WHAT "NAME" (expected one of: NAMES).
std::string unknownName(std::string_view what, std::string_view name, std::string_view names);

/// Where something came from: a file, a 1-based line (0 = unknown) and the element
/// (XML element name or JSON pointer) it concerns.
struct SourceRef {
  std::string file;
  int line = 0;
  std::string element;
};

/// One problem: "FILE:LINE: ELEMENT: message".
struct Diagnostic {
  Severity severity = Severity::Error;
  SourceRef where;
  std::string message;

  /// Formats as `FILE:LINE: ELEMENT: message` (warnings add "warning: " before the message).
  std::string toString() const;
};

/// A list of problems; a result is valid when it holds no error.
class Diagnostics {
 public:
  void error(SourceRef where, std::string message);
  void warning(SourceRef where, std::string message);
  void add(Diagnostic diagnostic) { items_.push_back(std::move(diagnostic)); }
  void append(const Diagnostics& other);

  bool hasErrors() const;
  std::size_t errorCount() const;
  const std::vector<Diagnostic>& items() const { return items_; }
  /// Every diagnostic, one per line.
  std::string toString() const;

 private:
  std::vector<Diagnostic> items_;
};

/// A value or the problems that prevented it; warnings may accompany a value.
template <typename T>
class Result {
 public:
  Result(T value, Diagnostics diagnostics = {})
      : value_(std::move(value)), diagnostics_(std::move(diagnostics)), ok_(true) {}
  static Result failure(Diagnostics diagnostics) { return Result(std::move(diagnostics)); }

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const T& value() const& { return *std::get_if<T>(&value_); }
  T& value() & { return *std::get_if<T>(&value_); }
  T&& value() && { return std::move(*std::get_if<T>(&value_)); }
  const T* operator->() const { return std::get_if<T>(&value_); }
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  explicit Result(Diagnostics diagnostics) : diagnostics_(std::move(diagnostics)), ok_(false) {}
  std::variant<std::monostate, T> value_;
  Diagnostics diagnostics_;
  bool ok_ = false;
};

}  // namespace gac
