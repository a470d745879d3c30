#include "editor/gui/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/export/run_plot.hpp"
#include "editor/gui/widgets.hpp"

namespace gac::editor::gui {

namespace {

constexpr float kTickLength = 4.0f;
constexpr float kAxisGap = 4.0f;
constexpr int kWantedXTicks = 6;
constexpr int kWantedYTicks = 4;
constexpr double kWheelZoom = 0.8;  // one wheel notch (with Ctrl) keeps this much of the range
const ImU32 kAxisColour = IM_COL32(150, 150, 160, 255);
const ImU32 kGridColour = IM_COL32(255, 255, 255, 22);
const ImU32 kLabelColour = IM_COL32(190, 190, 200, 255);
const ImU32 kCursorColour = IM_COL32(255, 255, 255, 90);
const ImU32 kSelectionColour = IM_COL32(120, 160, 255, 60);

/// What the plot remembers between frames (ImGui state storage, under the plot's id).
struct PlotView {
  bool fitted = true;  // follows the whole x range as data arrives
  double x_low = 0.0, x_high = 1.0;
  bool log_scale = false;

  static PlotView load(ImGuiStorage& storage) {
    PlotView view;
    view.fitted = storage.GetBool(ImGui::GetID("fitted"), true);
    view.x_low = storage.GetFloat(ImGui::GetID("x_low"), 0.0f);
    view.x_high = storage.GetFloat(ImGui::GetID("x_high"), 1.0f);
    view.log_scale = storage.GetBool(ImGui::GetID("log"), false);
    return view;
  }
  void save(ImGuiStorage& storage) const {
    storage.SetBool(ImGui::GetID("fitted"), fitted);
    storage.SetFloat(ImGui::GetID("x_low"), static_cast<float>(x_low));
    storage.SetFloat(ImGui::GetID("x_high"), static_cast<float>(x_high));
    storage.SetBool(ImGui::GetID("log"), log_scale);
  }
};

/// Maps data to screen pixels inside the plot area.
struct Mapping {
  ImVec2 min, max;  // the plot area
  double x_low, x_high, y_low, y_high;
  bool log_scale;

  double yValue(double y) const { return log_scale ? std::log10(y) : y; }
  float screenX(double x) const {
    return min.x + static_cast<float>((x - x_low) / (x_high - x_low)) * (max.x - min.x);
  }
  float screenY(double y) const {
    const double low = yValue(y_low), high = yValue(y_high);
    return max.y - static_cast<float>((yValue(y) - low) / (high - low)) * (max.y - min.y);
  }
  double dataX(float screen_x) const { return x_low + (screen_x - min.x) / (max.x - min.x) * (x_high - x_low); }
};

bool usable(double y, bool log_scale) { return std::isfinite(y) && (!log_scale || y > 0.0); }

/// The y range of the lines over the visible x range, with a little room above and below.
void yRange(std::span<const double> x, const std::vector<PlotLine>& lines, const PlotOptions& options, double x_low,
            double x_high, bool log_scale, double& low, double& high) {
  if (options.fixed_y && !log_scale) {
    low = options.y_min, high = options.y_max;
    return;
  }
  low = std::numeric_limits<double>::infinity(), high = -low;
  for (const PlotLine& line : lines)
    for (std::size_t i = 0; i < x.size() && i < line.y.size(); ++i)
      if (x[i] >= x_low && x[i] <= x_high && usable(line.y[i], log_scale))
        low = std::min(low, line.y[i]), high = std::max(high, line.y[i]);
  if (!(low <= high)) {
    low = log_scale ? 0.1 : 0.0, high = 1.0;
    return;
  }
  if (log_scale) {
    if (high / low < 1.01) low /= 1.5, high *= 1.5;
    low /= std::pow(high / low, 0.05), high *= std::pow(high / low, 0.05);
    return;
  }
  if (high - low < 1e-12) {
    const double pad = std::max(std::abs(high) * 0.05, 1e-3);
    low -= pad, high += pad;
    return;
  }
  const double pad = (high - low) * 0.06;
  low -= pad, high += pad;
}

/// The index of the x nearest to `value`.
std::size_t nearestIndex(std::span<const double> x, double value) {
  auto it = std::lower_bound(x.begin(), x.end(), value);
  if (it == x.end()) return x.size() - 1;
  std::size_t index = static_cast<std::size_t>(it - x.begin());
  if (index > 0 && value - x[index - 1] < *it - value) --index;
  return index;
}

void drawLegend(const std::vector<PlotLine>& lines) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  bool first = true;
  for (const PlotLine& line : lines) {
    if (!line.in_legend) continue;
    if (!first) ImGui::SameLine(0.0f, 12.0f);
    first = false;
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float size = ImGui::GetTextLineHeight() * 0.6f;
    const float top = at.y + (ImGui::GetTextLineHeight() - size) * 0.5f;
    draw->AddRectFilled(ImVec2(at.x, top), ImVec2(at.x + size, top + size), line.colour);
    ImGui::Dummy(ImVec2(size + 3.0f, ImGui::GetTextLineHeight()));
    ImGui::SameLine(0.0f, 0.0f);
    if (line.y.empty()) ImGui::TextUnformatted(line.name.c_str());
    else ImGui::Text("%s %s", line.name.c_str(), tickLabel(line.y.back()).c_str());
  }
}

/// The readout at the hovered x: a vertical cursor, a dot on every line, a tooltip.
void drawHover(const Mapping& map, std::span<const double> x, const std::vector<PlotLine>& lines, std::size_t index,
               const char* x_name) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float sx = map.screenX(x[index]);
  draw->AddLine(ImVec2(sx, map.min.y), ImVec2(sx, map.max.y), kCursorColour);
  ImGui::BeginTooltip();
  ImGui::Text("%s %s", x_name, tickLabel(x[index]).c_str());
  int shown = 0;
  for (const PlotLine& line : lines) {
    if (index >= line.y.size()) continue;
    const double y = line.y[index];
    if (usable(y, map.log_scale)) draw->AddCircleFilled(ImVec2(sx, map.screenY(y)), 3.0f, line.colour);
    // Many lines (every gene): the highlighted one and the first few only.
    if (lines.size() > 8 && !line.highlighted && shown >= 4) continue;
    ++shown;
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(line.colour), "%s", line.name.c_str());
    ImGui::SameLine();
    ImGui::Text("%.6g", y);
  }
  ImGui::EndTooltip();
}

}  // namespace

std::vector<double> logTicks(double low, double high) {
  if (!(low > 0.0) || !(high > low)) return {};
  auto multiplesOf = [&](std::initializer_list<double> multiples) {
    std::vector<double> ticks;
    for (int decade = static_cast<int>(std::floor(std::log10(low)));
         decade <= static_cast<int>(std::ceil(std::log10(high))); ++decade)
      for (double multiple : multiples) {
        const double tick = multiple * std::pow(10.0, decade);
        if (tick >= low * (1 - 1e-9) && tick <= high * (1 + 1e-9)) ticks.push_back(tick);
      }
    return ticks;
  };
  if (std::log10(high / low) >= 3.0) return multiplesOf({1.0});
  std::vector<double> ticks = multiplesOf({1.0, 2.0, 5.0});
  // Less than a decade across: every digit, else evenly spaced values.
  if (ticks.size() < 2) ticks = multiplesOf({1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0});
  if (ticks.size() < 2) ticks = exports::niceTicks(low, high, kWantedYTicks);
  return ticks;
}

std::string tickLabel(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

void plot(const char* id, std::span<const double> x, const std::vector<PlotLine>& lines, const PlotOptions& options) {
  ImGui::PushID(id);
  ImGuiStorage& storage = *ImGui::GetStateStorage();
  PlotView view = PlotView::load(storage);

  // Legend and controls.
  drawLegend(lines);
  const float controls = (options.log_scale_allowed ? 60.0f : 0.0f) + 40.0f;
  ImGui::SameLine(std::max(ImGui::GetCursorPosX() + 8.0f, ImGui::GetWindowContentRegionMax().x - controls));
  if (options.log_scale_allowed) {
    ImGui::Checkbox("Log", &view.log_scale);
    recordLastItem((std::string(id) + " log scale").c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Logarithmic vertical scale");
    ImGui::SameLine();
  }
  if (ImGui::SmallButton("Fit")) view.fitted = true;
  recordLastItem((std::string(id) + " fit").c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show every %s again (or double-click the plot)", options.x_name);

  if (x.empty()) {
    ImGui::TextDisabled("(no data yet)");
    view.save(storage);
    ImGui::PopID();
    return;
  }
  const double data_low = x.front(), data_high = std::max(x.back(), x.front() + 1.0);
  if (view.fitted) view.x_low = data_low, view.x_high = data_high;

  // The y range decides the width of the labels on the left.
  double y_low = 0.0, y_high = 1.0;
  yRange(x, lines, options, view.x_low, view.x_high, view.log_scale, y_low, y_high);
  std::vector<double> y_ticks =
      view.log_scale ? logTicks(y_low, y_high) : exports::niceTicks(y_low, y_high, kWantedYTicks);
  float label_width = 0.0f;
  for (double tick : y_ticks) label_width = std::max(label_width, ImGui::CalcTextSize(tickLabel(tick).c_str()).x);

  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(ImGui::GetContentRegionAvail().x, 120.0f);
  const float text_height = ImGui::GetTextLineHeight();
  Mapping map;
  map.min = ImVec2(origin.x + label_width + kTickLength + kAxisGap, origin.y + 2.0f);
  map.max = ImVec2(origin.x + width - 4.0f, origin.y + options.height - text_height - kTickLength - kAxisGap);
  map.x_low = view.x_low, map.x_high = view.x_high, map.y_low = y_low, map.y_high = y_high;
  map.log_scale = view.log_scale;

  ImGui::InvisibleButton("area", ImVec2(width, options.height),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  recordLastItem(id);
  const bool hovered = ImGui::IsItemHovered();
  const ImGuiIO& io = ImGui::GetIO();

  // Zoom and pan.
  const bool inside = io.MousePos.x >= map.min.x && io.MousePos.x <= map.max.x;
  if (hovered && ImGui::IsMouseDoubleClicked(0)) view.fitted = true;
  if (hovered && io.KeyCtrl && io.MouseWheel != 0.0f && inside) {
    const double pivot = map.dataX(io.MousePos.x);
    const double keep = std::pow(kWheelZoom, io.MouseWheel);
    view.x_low = pivot - (pivot - view.x_low) * keep;
    view.x_high = pivot + (view.x_high - pivot) * keep;
    view.fitted = false;
  }
  const bool panning = ImGui::IsItemActive() && (ImGui::IsMouseDragging(1) || ImGui::IsMouseDragging(2));
  if (panning) {
    const double shift = -io.MouseDelta.x / (map.max.x - map.min.x) * (view.x_high - view.x_low);
    view.x_low += shift, view.x_high += shift;
    view.fitted = false;
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const bool selecting = ImGui::IsItemActive() && ImGui::IsMouseDragging(0, 2.0f);
  const float press_x = io.MouseClickedPos[0].x;
  if (selecting) {
    draw->AddRectFilled(ImVec2(std::clamp(std::min(press_x, io.MousePos.x), map.min.x, map.max.x), map.min.y),
                        ImVec2(std::clamp(std::max(press_x, io.MousePos.x), map.min.x, map.max.x), map.max.y),
                        kSelectionColour);
  }
  if (ImGui::IsItemDeactivated() && std::abs(io.MousePos.x - press_x) > 4.0f && !ImGui::IsMouseReleased(1) &&
      !ImGui::IsMouseReleased(2)) {
    const double a = map.dataX(std::clamp(press_x, map.min.x, map.max.x));
    const double b = map.dataX(std::clamp(io.MousePos.x, map.min.x, map.max.x));
    if (std::abs(b - a) > 1e-9) {
      view.x_low = std::min(a, b), view.x_high = std::max(a, b);
      view.fitted = false;
    }
  }
  if (view.x_high - view.x_low < 1.0) {  // at most one generation across: no closer
    const double centre = (view.x_low + view.x_high) * 0.5;
    view.x_low = centre - 0.5, view.x_high = centre + 0.5;
  }
  map.x_low = view.x_low, map.x_high = view.x_high;

  // Axes, grid, ticks and their labels.
  draw->AddRect(map.min, map.max, kAxisColour);
  const std::string tick_prefix = std::string(id);
  for (double tick : y_ticks) {
    const float sy = map.screenY(tick);
    if (sy < map.min.y - 0.5f || sy > map.max.y + 0.5f) continue;
    draw->AddLine(ImVec2(map.min.x, sy), ImVec2(map.max.x, sy), kGridColour);
    draw->AddLine(ImVec2(map.min.x - kTickLength, sy), ImVec2(map.min.x, sy), kAxisColour);
    const std::string label = tickLabel(tick);
    const ImVec2 size = ImGui::CalcTextSize(label.c_str());
    const ImVec2 at(map.min.x - kTickLength - 2.0f - size.x, sy - size.y * 0.5f);
    draw->AddText(at, kLabelColour, label.c_str());
    recordRect((tick_prefix + " y tick " + label).c_str(), at, ImVec2(at.x + size.x, at.y + size.y));
  }
  const std::vector<double> x_ticks = exports::niceTicks(view.x_low, view.x_high, kWantedXTicks);
  for (double tick : x_ticks) {
    if (std::abs(tick - std::round(tick)) > 1e-9) continue;  // whole generations only
    const float sx = map.screenX(tick);
    draw->AddLine(ImVec2(sx, map.min.y), ImVec2(sx, map.max.y), kGridColour);
    draw->AddLine(ImVec2(sx, map.max.y), ImVec2(sx, map.max.y + kTickLength), kAxisColour);
    const std::string label = tickLabel(tick);
    const ImVec2 size = ImGui::CalcTextSize(label.c_str());
    const ImVec2 at(std::clamp(sx - size.x * 0.5f, map.min.x - size.x * 0.5f, map.max.x - size.x), map.max.y + kTickLength + 1.0f);
    draw->AddText(at, kLabelColour, label.c_str());
    recordRect((tick_prefix + " x tick " + label).c_str(), at, ImVec2(at.x + size.x, at.y + size.y));
  }

  // The lines: dimmed ones first, the highlighted one on top.
  const bool any_highlighted = std::any_of(lines.begin(), lines.end(), [](const PlotLine& l) { return l.highlighted; });
  draw->PushClipRect(map.min, map.max, true);
  std::vector<ImVec2> points;
  for (int pass = 0; pass < 2; ++pass) {
    for (const PlotLine& line : lines) {
      if ((pass == 1) != line.highlighted) continue;
      ImU32 colour = line.colour;
      if (any_highlighted && !line.highlighted) colour = (colour & 0x00FFFFFF) | (IM_COL32_A_MASK & IM_COL32(0, 0, 0, 70));
      points.clear();
      auto flush = [&] {
        const std::vector<ImVec2> drawn = pointsToDraw(points);
        if (drawn.size() >= 2)
          draw->AddPolyline(drawn.data(), static_cast<int>(drawn.size()), colour, 0, line.highlighted ? 2.5f : 1.5f);
        else if (drawn.size() == 1) draw->AddCircleFilled(drawn[0], 2.0f, colour);
        points.clear();
      };
      // Only the generations in view, and one either side for the lines leaving it.
      const std::size_t count = std::min(x.size(), line.y.size());
      const auto first = std::lower_bound(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(count), view.x_low);
      const auto last = std::upper_bound(first, x.begin() + static_cast<std::ptrdiff_t>(count), view.x_high);
      const std::size_t begin = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, first - x.begin() - 1));
      const std::size_t end = std::min(count, static_cast<std::size_t>(last - x.begin()) + 1);
      for (std::size_t i = begin; i < end; ++i) {
        if (!usable(line.y[i], view.log_scale)) {
          flush();
          continue;
        }
        points.emplace_back(map.screenX(x[i]), map.screenY(line.y[i]));
      }
      flush();
    }
  }
  draw->PopClipRect();

  if (hovered && inside && !selecting && !panning)
    drawHover(map, x, lines, nearestIndex(x, map.dataX(io.MousePos.x)), options.x_name);
  view.save(storage);
  ImGui::PopID();
}

std::vector<ImVec2> pointsToDraw(std::span<const ImVec2> points) {
  std::vector<ImVec2> drawn;
  std::size_t column_start = 0;
  auto close_column = [&](std::size_t end) {  // the points [column_start, end) share a pixel column
    if (end == column_start) return;
    std::size_t lowest = column_start, highest = column_start;
    for (std::size_t i = column_start; i < end; ++i) {
      if (points[i].y < points[lowest].y) lowest = i;
      if (points[i].y > points[highest].y) highest = i;
    }
    std::size_t kept[] = {column_start, std::min(lowest, highest), std::max(lowest, highest), end - 1};
    for (std::size_t k = 0; k < 4; ++k)
      if (k == 0 || kept[k] != kept[k - 1]) drawn.push_back(points[kept[k]]);
  };
  for (std::size_t i = 1; i <= points.size(); ++i)
    if (i == points.size() || std::floor(points[i].x) != std::floor(points[column_start].x)) {
      close_column(i);
      column_start = i;
    }
  return drawn;
}

}  // namespace gac::editor::gui
