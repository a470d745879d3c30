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
  double repainted_share = 1.0;  // mean share of the window's pixels a frame repainted
};

/// Statistics of `frame_ms` (milliseconds per frame) and of the frames' `repainted_shares`
/// (of the window's pixels); all zero when empty. The percentile is the nearest-rank one.
FrameStats computeFrameStats(std::vector<double> frame_ms, const std::vector<double>& repainted_shares = {});
/// {"median_ms": ..., "p95_ms": ..., "max_ms": ..., "frames": N, "repainted_share": S}
std::string frameStatsJson(const FrameStats& stats);

}  // namespace gac::editor
