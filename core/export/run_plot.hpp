#pragma once
// A run's progress as a picture (thesis fig. 5.13), drawn with the CPU raster: best and
// mean fitness over the generations with axes, ticks, labels and a legend; optionally a
// mutation-probability panel and a genes panel (the last generation's population, gene by
// gene, and the best genome). See docs/export.md for the colours.

#include <optional>
#include <string>
#include <vector>

#include "core/export/rgb_image.hpp"
#include "core/export/run_log.hpp"

namespace gac::exports {

/// The curve colours (docs/export.md lists them).
struct PlotColours {
  static constexpr Rgb kBest{31, 119, 180};       // blue
  static constexpr Rgb kMean{255, 127, 14};       // orange
  static constexpr Rgb kMutation{44, 160, 44};    // green
  static constexpr Rgb kPopulation{160, 160, 160};  // grey dots: every individual's genes
  static constexpr Rgb kBestGenes{214, 39, 40};   // red: the best genome
  static constexpr Rgb kAxis{0, 0, 0};
  static constexpr Rgb kGrid{228, 228, 228};
  static constexpr Rgb kBackground{255, 255, 255};
};

/// Where a panel's data area lies in the picture and which values its edges stand for.
struct PlotFrame {
  int left = 0, top = 0, right = 0, bottom = 0;  // pixels; the data area is [left, right] x [top, bottom]
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  double px(double x) const { return left + (x - x_min) / (x_max - x_min) * (right - left); }
  double py(double y) const { return bottom - (y - y_min) / (y_max - y_min) * (bottom - top); }
};

/// The genes panel's data: every individual of the last generation and the best genome.
struct GenesPanelData {
  std::vector<std::vector<double>> population;  // genes in [0,1]
  std::vector<double> best;
};

struct RunPlotOptions {
  int width = 900;
  int height = 0;                 // 0: 540, or 1080 with the extra panels
  std::string title;
  std::optional<GenesPanelData> genes;  // set: mutation-probability and genes panels too
};

struct RunPlot {
  RgbImage image{1, 1};
  PlotFrame fitness;
  std::optional<PlotFrame> mutation;
  std::optional<PlotFrame> genes;
};

/// Draws the plot of `log` (at least one generation).
RunPlot drawRunPlot(const std::vector<RunLogRow>& log, const RunPlotOptions& options);

/// Tick positions covering [low, high] at a round step (1, 2 or 5 times a power of ten): the
/// round step nearest (high - low) / target_count (rounding it up to the next round one could
/// leave two ticks on an axis); a tick at zero is exactly 0. Every plot's linear axes
/// (the exported PNG and the editor's) use it.
std::vector<double> niceTicks(double low, double high, int target_count = 5);

}  // namespace gac::exports
