#pragma once
// Where the editor's window goes when a session starts: where the last session left it, unless
// that place is no longer on a screen (a second screen unplugged, a smaller screen), in which
// case it moves onto the first screen, no larger than it.

#include <vector>

#include "editor/viewport/camera.hpp"

namespace gac::editor {

/// How much of a window must be on a screen to count as visible (its title bar can be grabbed).
inline constexpr double kVisibleWindowPixels = 100.0;

/// `wanted` (screen pixels) if at least kVisibleWindowPixels of it in each direction lie on one
/// of `screens` (their work areas), else moved (and shrunk if need be) onto the first screen.
/// Unchanged when no screen is known.
PixelRect visibleWindowRect(const PixelRect& wanted, const std::vector<PixelRect>& screens);

}  // namespace gac::editor
