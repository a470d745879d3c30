#pragma once
// The viewport's orbit camera: it circles a target point at a distance, with yaw about +Y
// and pitch above the ground plane. Stored in the document as EditorView.

#include "core/model/project.hpp"
#include "editor/math/view_math.hpp"

namespace gac::editor {

/// A rectangle in window pixels (origin top-left, y down).
struct PixelRect {
  double x = 0.0, y = 0.0, width = 1.0, height = 1.0;
  bool contains(double px, double py) const { return px >= x && py >= y && px < x + width && py < y + height; }
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

struct OrbitCamera {
  Vec3 target{0.0, 2.0, 0.0};
  double distance = 20.0;     // units from the target
  double yaw_deg = 45.0;      // about +Y, 0 = looking along -Z from +Z
  double pitch_deg = 20.0;    // above the horizon, clamped to (-89, 89)
  double fov_y_deg = 45.0;
  friend bool operator==(const OrbitCamera&, const OrbitCamera&) = default;

  /// Where the eye is.
  Vec3 eye() const;
  /// Unit vectors of the view: forward (into the screen), right and up.
  Vec3 forward() const;
  Vec3 right() const;
  Vec3 up() const;
  Mat4 view() const;
  Mat4 projection(double aspect) const;

  /// Turns by pixel deltas (dragging the mouse).
  void orbit(double dx_pixels, double dy_pixels);
  /// Moves the target in the view plane by pixel deltas, scaled so the ground follows the mouse.
  void pan(double dx_pixels, double dy_pixels, double viewport_height);
  /// Moves closer (positive steps) or away; never through the target.
  void zoom(double steps);
  /// Moves the target along the ground plane (thesis keys): forward/right in units.
  void moveOnGround(double forward_units, double right_units);
  /// Looks at `centre` from far enough to see a sphere of `radius`.
  void frame(Vec3 centre, double radius);

  /// The ray through window pixel (px, py) of viewport `rect`.
  Ray rayThroughPixel(const PixelRect& rect, double px, double py) const;
  /// Window pixel of world point `p`; false when it is behind the eye.
  bool project(const PixelRect& rect, Vec3 p, double& px, double& py) const;

  static OrbitCamera fromView(const EditorView& view);
  EditorView toView() const;
};

}  // namespace gac::editor
