#pragma once
// The editor's one plot widget (ImGui 1.86 has only sparklines): lines over an x axis (the
// generations) with ticks and labelled axes, the values under the mouse, zoom and pan over
// the x range and a log scale. Its view is kept in ImGui's state storage under its id, as an
// ImGui widget keeps its own, so panels hold no plot state.
//
// Mouse: hover reads the values at the nearest x; drag over a range zooms into it; the wheel
// zooms about the pointer; right (or middle) drag pans; double-click fits all again. Above
// the plot: its legend, "Log" (when allowed) and "Fit". Each drawn tick label is recorded in
// the widget registry as "ID x tick LABEL" / "ID y tick LABEL" for scripted tests.

#include <imgui.h>

#include <span>
#include <string>
#include <vector>

namespace gac::editor::gui {

struct PlotLine {
  std::string name;
  std::span<const double> y;  // one value per x
  ImU32 colour = IM_COL32(255, 255, 255, 255);
  bool highlighted = false;   // drawn thicker; the other lines are dimmed while one is
  bool in_legend = true;      // named above the plot with its latest value
};

struct PlotOptions {
  float height = 120.0f;
  bool log_scale_allowed = true;  // offers "Log" (values <= 0 are left out on a log scale)
  bool fixed_y = false;           // y spans [y_min, y_max] whatever the data (e.g. probabilities)
  double y_min = 0.0;
  double y_max = 1.0;
  const char* x_name = "generation";
};

/// Draws plot `id` across the available width: each line's values against `x` (ascending).
void plot(const char* id, std::span<const double> x, const std::vector<PlotLine>& lines, const PlotOptions& options);

/// Ticks of a log scale over [low, high] (both > 0): the powers of ten, with 2 and 5 times
/// them when the range spans fewer than three decades (every digit, or evenly spaced values,
/// when that leaves fewer than two).
std::vector<double> logTicks(double low, double high);
/// A tick's label: "%g" with at most 4 significant digits ("0.001", "250", "1e+06").
std::string tickLabel(double value);

/// A line's points as drawn (screen pixels, x ascending): within each pixel column only the
/// first, lowest, highest and last point, in their order, so that a line costs vertices by the
/// plot's width, not by the generations of a long run (each frame draws every plot again).
/// Exposed for tests.
std::vector<ImVec2> pointsToDraw(std::span<const ImVec2> points);

}  // namespace gac::editor::gui
