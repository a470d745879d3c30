#include "editor/script/widget_registry.hpp"

namespace gac::editor {

std::string visibleLabel(std::string_view label) {
  auto hashes = label.find("##");
  return std::string(label.substr(0, hashes));
}

void WidgetRegistry::record(std::string_view label, double min_x, double min_y, double max_x, double max_y) {
  std::string visible = visibleLabel(label);
  if (visible.empty() || max_x <= min_x || max_y <= min_y) return;
  rects_[visible] = {min_x, min_y, max_x, max_y, frame_};
}

std::optional<WidgetRect> WidgetRegistry::find(const std::string& label) const {
  auto found = rects_.find(label);
  // A widget not drawn in the latest frame is not on screen (a closed menu or dialog).
  if (found == rects_.end() || found->second.frame != frame_) return std::nullopt;
  return found->second;
}

std::vector<std::pair<std::string, WidgetRect>> WidgetRegistry::drawn() const {
  std::vector<std::pair<std::string, WidgetRect>> out;
  for (const auto& [label, rect] : rects_)
    if (rect.frame == frame_) out.emplace_back(label, rect);
  return out;
}

}  // namespace gac::editor
