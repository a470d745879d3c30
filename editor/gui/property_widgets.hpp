#pragma once
// Inspector rows for the model's value types (doubles, Vec3, AxisFlags, body names).
// Each returns true when the user changed the value this frame.

#include <string>

#include <vector>

#include "core/model/structure.hpp"

namespace gac::editor::gui {

/// A drag field; with min < max the value (dragged or typed) stays in [min, max]. Scripts
/// click it by its label.
bool editDouble(const char* label, double& value, float speed = 0.01f, double min = 0.0, double max = 0.0,
                const char* format = "%.3f");
/// Three drag fields in a row; scripts click each as "LABEL x", "LABEL y", "LABEL z".
bool editVec3(const char* label, Vec3& value, float speed = 0.01f, const char* format = "%.3f");
/// editVec3 whose components stay in [min, max] however they are entered.
bool editVec3InRange(const char* label, Vec3& value, double min, double max, float speed = 0.01f,
                     const char* format = "%.3f");
bool editAxisFlags(const char* label, AxisFlags& flags);
bool editInt(const char* label, int& value, int min, int max);

/// How editNumberList shows a list: row i is the drag field "PREFIX i+1 UNIT" (scripts click it
/// by that label) with an "x" beside it while more than min_count are left; below the rows, the
/// button add_label while fewer than max_count.
struct NumberListStyle {
  const char* row_prefix;  // "Step"
  const char* row_unit;    // " (s)"
  const char* add_label;   // "Add time step"
  float speed;
  double min, max;
  const char* format;
  std::size_t min_count = 0;
  std::size_t max_count = static_cast<std::size_t>(-1);
};
enum class ListEdit { None, Changed, Removed, Added };
/// Edits `values` in place (a new row gets `added_value`); says what the user did this frame.
ListEdit editNumberList(std::vector<double>& values, const NumberListStyle& style, double added_value);
/// A combo of the structure's bodies; with `allow_com`, "" is offered as "centre of mass".
bool editBodyReference(const char* label, std::string& body, const Structure& structure, bool allow_com);
/// A text field over a std::string.
bool editText(const char* label, std::string& text);
/// Problems in red, one per line, wrapped.
void problemList(const std::vector<const Diagnostic*>& problems);

}  // namespace gac::editor::gui
