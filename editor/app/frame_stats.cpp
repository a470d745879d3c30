#include "editor/app/frame_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace gac::editor {

FrameStats computeFrameStats(std::vector<double> frame_ms, const std::vector<double>& repainted_shares) {
  FrameStats stats;
  stats.frames = frame_ms.size();
  stats.repainted_share = repainted_shares.empty() ? 0.0
                          : std::accumulate(repainted_shares.begin(), repainted_shares.end(), 0.0) /
                                static_cast<double>(repainted_shares.size());
  if (frame_ms.empty()) return stats;
  std::sort(frame_ms.begin(), frame_ms.end());
  std::size_t n = frame_ms.size();
  stats.median_ms = n % 2 == 1 ? frame_ms[n / 2] : 0.5 * (frame_ms[n / 2 - 1] + frame_ms[n / 2]);
  std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n)));
  stats.p95_ms = frame_ms[std::clamp<std::size_t>(rank, 1, n) - 1];
  stats.max_ms = frame_ms.back();
  return stats;
}

std::string frameStatsJson(const FrameStats& stats) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "{\"median_ms\": %.3f, \"p95_ms\": %.3f, \"max_ms\": %.3f, \"frames\": %zu, \"repainted_share\": %.3f}\n",
                stats.median_ms, stats.p95_ms, stats.max_ms, stats.frames, stats.repainted_share);
  return buffer;
}

}  // namespace gac::editor
