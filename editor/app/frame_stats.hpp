#pragma once
// Frame time statistics for --frame-stats: median, 95th percentile and maximum.

#include <string>
#include <vector>

namespace gac::editor {

struct FrameStats {
  double median_ms = 0.0;
  double p95_ms = 0.0;
  double max_ms = 0.0;
  std::size_t frames = 0;
};

/// Statistics of `frame_ms` (milliseconds per frame); all zero when empty. The
/// percentile is the nearest-rank one.
FrameStats computeFrameStats(std::vector<double> frame_ms);
/// {"median_ms": ..., "p95_ms": ..., "max_ms": ..., "frames": N}
std::string frameStatsJson(const FrameStats& stats);

}  // namespace gac::editor
