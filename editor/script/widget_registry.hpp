#pragma once
// Where each labelled widget was last drawn, so scripts can `click LABEL`.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gac::editor {

/// A widget's rectangle in window pixels and the frame it was drawn in.
struct WidgetRect {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  long frame = 0;
  double centreX() const { return (min_x + max_x) * 0.5; }
  double centreY() const { return (min_y + max_y) * 0.5; }
};

/// The visible part of an ImGui label: everything before "##".
std::string visibleLabel(std::string_view label);

class WidgetRegistry {
 public:
  /// Starts a frame; rectangles recorded from now on carry this frame number.
  void beginFrame(long frame) { frame_ = frame; }
  /// Records the rectangle of the widget labelled `label` (its id suffix is ignored).
  void record(std::string_view label, double min_x, double min_y, double max_x, double max_y);
  /// The last rectangle drawn for that visible label, if drawn in the latest frame.
  std::optional<WidgetRect> find(const std::string& label) const;
  long frame() const { return frame_; }
  /// Every label drawn in the latest frame with its rectangle, by label.
  std::vector<std::pair<std::string, WidgetRect>> drawn() const;

 private:
  std::map<std::string, WidgetRect, std::less<>> rects_;
  long frame_ = 0;
};

}  // namespace gac::editor
