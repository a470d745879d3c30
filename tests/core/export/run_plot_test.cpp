#include "core/export/run_plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace gac::exports {
namespace {

std::vector<RunLogRow> sampleLog() {
  std::vector<RunLogRow> log;
  for (int g = 1; g <= 20; ++g) {
    RunLogRow row;
    row.generation = g;
    row.best = 10.0 / g;                    // falls from 10 to 0.5
    row.mean = 12.0 / g + 1.0;
    row.worst = 30.0;
    row.mutation_probability = 0.4 / g;
    log.push_back(row);
  }
  return log;
}

/// Whether a pixel of `colour` lies within `radius` pixels of (x, y).
bool colourNear(const RgbImage& image, double x, double y, Rgb colour, int radius = 2) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx)
      if (image.at(static_cast<int>(std::lround(x)) + dx, static_cast<int>(std::lround(y)) + dy) == colour) return true;
  return false;
}

int countColour(const RgbImage& image, int x0, int y0, int x1, int y1, Rgb colour) {
  int count = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) count += image.at(x, y) == colour;
  return count;
}

TEST(RunPlot, CurvesPassThroughEveryGenerationsValues) {
  const std::vector<RunLogRow> log = sampleLog();
  const RunPlot plot = drawRunPlot(log, {});
  EXPECT_EQ(plot.image.width(), 900);
  EXPECT_EQ(plot.image.height(), 540);
  const PlotFrame& frame = plot.fitness;
  // The axes' ranges cover the data; generations run from the first to the last.
  EXPECT_EQ(frame.x_min, 1.0);
  EXPECT_EQ(frame.x_max, 20.0);
  EXPECT_LT(frame.y_min, 0.5);
  EXPECT_GT(frame.y_max, 13.0);
  for (const RunLogRow& row : log) {
    EXPECT_TRUE(colourNear(plot.image, frame.px(row.generation), frame.py(row.best), PlotColours::kBest))
        << "best at generation " << row.generation;
    EXPECT_TRUE(colourNear(plot.image, frame.px(row.generation), frame.py(row.mean), PlotColours::kMean))
        << "mean at generation " << row.generation;
  }
  // Between the curves, away from both, there is no curve colour.
  EXPECT_FALSE(colourNear(plot.image, frame.px(10), (frame.py(log[9].best) + frame.py(log[9].mean)) / 2,
                          PlotColours::kBest, 1));
  EXPECT_FALSE(plot.mutation.has_value());
  EXPECT_FALSE(plot.genes.has_value());
}

TEST(RunPlot, HasAxesTicksAndLabels) {
  const RunPlot plot = drawRunPlot(sampleLog(), {});
  const PlotFrame& frame = plot.fitness;
  const Rgb black = PlotColours::kAxis;
  // The y axis runs down the left edge of the data area, the x axis along its bottom.
  for (int y = frame.top; y < frame.bottom; y += 7) EXPECT_EQ(plot.image.at(frame.left, y), black) << y;
  for (int x = frame.left; x < frame.right; x += 7) EXPECT_EQ(plot.image.at(x, frame.bottom), black) << x;
  // Tick marks and their labels: black pixels left of the y axis at each tick, and below
  // the x axis at each generation tick.
  for (double t : niceTicks(frame.y_min, frame.y_max, std::clamp((frame.bottom - frame.top) / 45, 2, 6))) {
    const int y = static_cast<int>(std::lround(frame.py(t)));
    EXPECT_EQ(plot.image.at(frame.left - 4, y), black) << "y tick " << t;
    EXPECT_GT(countColour(plot.image, frame.left - 80, y - 8, frame.left - 8, y + 8, black), 10) << "y label " << t;
  }
  for (double t : niceTicks(frame.x_min, frame.x_max, std::clamp((frame.right - frame.left) / 70, 2, 10))) {
    const int x = static_cast<int>(std::lround(frame.px(t)));
    EXPECT_EQ(plot.image.at(x, frame.bottom + 4), black) << "x tick " << t;
    EXPECT_GT(countColour(plot.image, x - 20, frame.bottom + 9, x + 20, frame.bottom + 26, black), 10) << "x label " << t;
  }
  // The x axis label under the ticks and the y axis label, written upwards at the left.
  EXPECT_GT(countColour(plot.image, frame.left, frame.bottom + 28, frame.right, plot.image.height(), black), 100);
  EXPECT_GT(countColour(plot.image, 0, frame.top, 30, frame.bottom, black), 100);
  // The legend above the data area's right end: a stroke of each curve's colour and its label.
  EXPECT_GT(countColour(plot.image, frame.right - 260, frame.top - 30, frame.right, frame.top, PlotColours::kBest), 60);
  EXPECT_GT(countColour(plot.image, frame.right - 260, frame.top - 30, frame.right, frame.top, PlotColours::kMean), 60);
  EXPECT_GT(countColour(plot.image, frame.right - 260, frame.top - 30, frame.right, frame.top, black), 60);
}

TEST(RunPlot, GenesOptionAddsMutationAndGenePanels) {
  RunPlotOptions options;
  options.title = "test run";
  GenesPanelData genes;
  genes.best = {0.1, 0.9, 0.5};
  genes.population = {{0.2, 0.3, 0.4}, {0.8, 0.7, 0.6}};
  options.genes = genes;
  const std::vector<RunLogRow> log = sampleLog();
  const RunPlot plot = drawRunPlot(log, options);
  EXPECT_EQ(plot.image.height(), 1080);
  ASSERT_TRUE(plot.mutation.has_value());
  ASSERT_TRUE(plot.genes.has_value());
  EXPECT_LT(plot.fitness.bottom, plot.mutation->top);
  EXPECT_LT(plot.mutation->bottom, plot.genes->top);
  for (const RunLogRow& row : log)
    EXPECT_TRUE(colourNear(plot.image, plot.mutation->px(row.generation), plot.mutation->py(row.mutation_probability),
                           PlotColours::kMutation));
  const PlotFrame& panel = *plot.genes;
  for (std::size_t i = 0; i < genes.best.size(); ++i) {
    EXPECT_TRUE(colourNear(plot.image, panel.px(static_cast<double>(i)), panel.py(genes.best[i]), PlotColours::kBestGenes, 0));
    for (const auto& genome : genes.population)
      EXPECT_TRUE(colourNear(plot.image, panel.px(static_cast<double>(i)), panel.py(genome[i]), PlotColours::kPopulation, 0));
  }
  // The title sits above the first panel.
  EXPECT_GT(countColour(plot.image, 0, 0, plot.image.width(), plot.fitness.top - 4, PlotColours::kAxis), 50);
}

TEST(RunPlot, SmallPanelsKeepTheirTickLabelsApart) {
  RunPlotOptions options;
  options.height = 700;  // a mutation panel of about 110 pixels
  options.genes = GenesPanelData{{{0.5}}, {0.5}};
  const RunPlot plot = drawRunPlot(sampleLog(), options);
  ASSERT_TRUE(plot.mutation.has_value());
  const PlotFrame& frame = *plot.mutation;
  const std::vector<double> ticks = niceTicks(frame.y_min, frame.y_max, std::clamp((frame.bottom - frame.top) / 45, 2, 6));
  ASSERT_GE(ticks.size(), 2u);
  // Neighbouring labels (14 pixels tall) are at least 20 pixels apart.
  EXPECT_GE(frame.py(ticks[0]) - frame.py(ticks[1]), 20.0);
}

TEST(RunPlot, OneGenerationAndFlatCurvesStillHaveRanges) {
  RunLogRow row;
  row.generation = 1;
  row.best = row.mean = 2.0;
  const RunPlot plot = drawRunPlot({row}, {});
  EXPECT_LT(plot.fitness.x_min, 1.0);
  EXPECT_GT(plot.fitness.x_max, 1.0);
  EXPECT_LT(plot.fitness.y_min, 2.0);
  EXPECT_GT(plot.fitness.y_max, 2.0);
  EXPECT_TRUE(colourNear(plot.image, plot.fitness.px(1), plot.fitness.py(2.0), PlotColours::kBest));
}

TEST(RunPlot, NiceTicksAreRoundNumbers) {
  EXPECT_EQ(niceTicks(0.0, 10.0), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(niceTicks(1.0, 20.0), (std::vector<double>{5, 10, 15, 20}));
  // Generations 1-14 asked for 6 ticks: a step of 2, not 5 (which left only 5 and 10: the
  // editor's generation axis once had two ticks).
  EXPECT_EQ(niceTicks(1.0, 14.0, 6), (std::vector<double>{2, 4, 6, 8, 10, 12, 14}));
  // A tick at zero is 0, not the rounding left of stepping up from below it.
  const std::vector<double> across = niceTicks(-0.3, 0.3, 6);
  EXPECT_NE(std::find(across.begin(), across.end(), 0.0), across.end());
  const std::vector<double> small = niceTicks(0.013, 0.052);
  ASSERT_FALSE(small.empty());
  EXPECT_NEAR(small.front(), 0.02, 1e-12);
}

TEST(RunLog, ParsesTheLogGacEvolveWrites) {
  const std::string text =
      "generation,best,mean,worst,mutation_probability,diversity,evaluations,seconds\n"
      "1,0.5,2.5,15,0.2,0.26,12,0.16\n"
      "2,0.25,0.9,1.3,0.1,0.14,17,0.2\n";
  auto log = parseRunLog(text, "log.csv");
  ASSERT_TRUE(log) << log.diagnostics().toString();
  ASSERT_EQ(log->size(), 2u);
  EXPECT_EQ(log.value()[1].generation, 2);
  EXPECT_EQ(log.value()[1].best, 0.25);
  EXPECT_EQ(log.value()[0].mutation_probability, 0.2);
  auto broken = parseRunLog("generation,best\n1,2\n", "log.csv");
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.diagnostics().toString().find("log.csv:1: the header has no \"mean\" column"), std::string::npos)
      << broken.diagnostics().toString();
  auto bad_line = parseRunLog(text + "3,x,1,1,1,1,1,1\n", "log.csv");
  ASSERT_FALSE(bad_line);
  EXPECT_NE(bad_line.diagnostics().toString().find("log.csv:4:"), std::string::npos);
}

}  // namespace
}  // namespace gac::exports
