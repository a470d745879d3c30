#include "core/export/run_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gac::exports {

namespace {

constexpr int kTextScale = 2;

std::string tickLabel(double value, double step) {
  if (std::abs(value) < step * 1e-9) value = 0.0;
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

/// [low, high] widened a little, and made non-empty.
std::pair<double, double> paddedRange(double low, double high) {
  if (!std::isfinite(low) || !std::isfinite(high)) return {0.0, 1.0};
  if (high - low < 1e-12 * std::max(1.0, std::abs(high))) {
    const double pad = std::max(std::abs(high) * 0.1, 0.5);
    return {low - pad, high + pad};
  }
  const double pad = (high - low) * 0.05;
  return {low - pad, high + pad};
}

struct Series {
  std::vector<double> x, y;
  Rgb colour;
  std::string label;
};

/// Grid, ticks and labels of one panel.
void drawAxes(RgbImage& image, PlotFrame& frame, const std::string& x_label, const std::string& y_label,
              bool integer_x) {
  // About one tick per 70 pixels across and 45 up, so labels never crowd a small panel.
  std::vector<double> x_ticks = niceTicks(frame.x_min, frame.x_max, std::clamp((frame.right - frame.left) / 70, 2, 10));
  if (integer_x) {
    std::vector<double> whole;
    for (double t : x_ticks)
      if (std::abs(t - std::round(t)) < 1e-9) whole.push_back(std::round(t));
    x_ticks = whole;
  }
  const std::vector<double> y_ticks = niceTicks(frame.y_min, frame.y_max, std::clamp((frame.bottom - frame.top) / 45, 2, 6));
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
  for (double t : y_ticks) {
    const int y = static_cast<int>(std::lround(frame.py(t)));
    image.fillRect(frame.left + 1, y, frame.right, y + 1, PlotColours::kGrid);
    image.fillRect(frame.left - 6, y, frame.left, y + 1, PlotColours::kAxis);
    const std::string label = tickLabel(t, y_step);
    image.drawText(frame.left - 10 - textWidth(label, kTextScale), y - textHeight(kTextScale) / 2, label,
                   PlotColours::kAxis, kTextScale);
  }
  for (double t : x_ticks) {
    const int x = static_cast<int>(std::lround(frame.px(t)));
    image.fillRect(x, frame.top, x + 1, frame.bottom, PlotColours::kGrid);
    image.fillRect(x, frame.bottom + 1, x + 1, frame.bottom + 7, PlotColours::kAxis);
    const std::string label = tickLabel(t, x_step);
    image.drawText(x - textWidth(label, kTextScale) / 2, frame.bottom + 10, label, PlotColours::kAxis, kTextScale);
  }
  image.drawText((frame.left + frame.right - textWidth(x_label, kTextScale)) / 2,
                 frame.bottom + 14 + textHeight(kTextScale), x_label, PlotColours::kAxis, kTextScale);
  image.drawTextUp(8, (frame.top + frame.bottom + textWidth(y_label, kTextScale)) / 2, y_label, PlotColours::kAxis,
                   kTextScale);
}

/// The axes: the left and bottom edges of the data area, two pixels wide, over the curves.
void drawAxisLines(RgbImage& image, const PlotFrame& frame) {
  image.fillRect(frame.left - 1, frame.top, frame.left + 1, frame.bottom + 2, PlotColours::kAxis);
  image.fillRect(frame.left - 1, frame.bottom, frame.right + 1, frame.bottom + 2, PlotColours::kAxis);
}

void drawSeries(RgbImage& image, const PlotFrame& frame, const Series& series) {
  for (std::size_t i = 0; i + 1 < series.x.size(); ++i)
    image.drawLine(frame.px(series.x[i]), frame.py(series.y[i]), frame.px(series.x[i + 1]), frame.py(series.y[i + 1]),
                   series.colour, 3);
  if (series.x.size() == 1) image.drawDot(frame.px(series.x[0]), frame.py(series.y[0]), series.colour, 7);
}

/// The legend in a row above the data area's right end, so it never hides data.
void drawLegend(RgbImage& image, const PlotFrame& frame, const std::vector<Series>& series) {
  int x = frame.right;
  const int y = frame.top - textHeight(kTextScale) - 8;
  for (auto s = series.rbegin(); s != series.rend(); ++s) {
    x -= textWidth(s->label, kTextScale);
    image.drawText(x, y, s->label, PlotColours::kAxis, kTextScale);
    image.fillRect(x - 38, y + 5, x - 8, y + 8, s->colour);
    x -= 38 + 24;
  }
}

/// Panel rows: the fitness panel gets half of the picture when the others are there.
PlotFrame panelFrame(int width, int top, int bottom) {
  PlotFrame frame;
  frame.left = 110;
  frame.right = width - 30;
  frame.top = top + 30;  // room for the legend
  frame.bottom = bottom - 60;
  return frame;
}

}  // namespace

std::vector<double> niceTicks(double low, double high, int target_count) {
  std::vector<double> ticks;
  if (!(high > low) || !std::isfinite(low) || !std::isfinite(high)) return ticks;
  const double raw = (high - low) / std::max(target_count, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  const double step = (fraction < 1.5 ? 1.0 : fraction < 3.0 ? 2.0 : fraction < 7.0 ? 5.0 : 10.0) * magnitude;
  for (double t = std::ceil(low / step - 1e-9) * step; t <= high + step * 1e-9; t += step)
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

RunPlot drawRunPlot(const std::vector<RunLogRow>& log, const RunPlotOptions& options) {
  const bool extra = options.genes.has_value();
  const int width = std::max(options.width, 320);
  const int height = std::max(options.height > 0 ? options.height : (extra ? 1080 : 540), 240);
  RunPlot plot;
  plot.image = RgbImage(width, height, PlotColours::kBackground);
  RgbImage& image = plot.image;
  const int title_height = options.title.empty() ? 8 : textHeight(kTextScale) + 20;
  if (!options.title.empty())
    image.drawText((width - textWidth(options.title, kTextScale)) / 2, 10, options.title, PlotColours::kAxis, kTextScale);

  const int fitness_bottom = extra ? title_height + (height - title_height) / 2 : height;
  plot.fitness = panelFrame(width, title_height, fitness_bottom);

  Series best{{}, {}, PlotColours::kBest, "best"};
  Series mean{{}, {}, PlotColours::kMean, "mean"};
  Series mutation{{}, {}, PlotColours::kMutation, "mutation probability"};
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const RunLogRow& row : log) {
    best.x.push_back(row.generation), best.y.push_back(row.best);
    mean.x.push_back(row.generation), mean.y.push_back(row.mean);
    mutation.x.push_back(row.generation), mutation.y.push_back(row.mutation_probability);
    for (double v : {row.best, row.mean})
      if (std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
  }
  const double first = log.empty() ? 0.0 : log.front().generation;
  const double last = log.empty() ? 1.0 : log.back().generation;
  const auto [x_min, x_max] = last > first ? std::pair{first, last} : std::pair{first - 1.0, first + 1.0};
  std::tie(plot.fitness.y_min, plot.fitness.y_max) = paddedRange(low, high);
  plot.fitness.x_min = x_min, plot.fitness.x_max = x_max;
  drawAxes(image, plot.fitness, "generation", "fitness (lower is better)", true);
  drawSeries(image, plot.fitness, mean);
  drawSeries(image, plot.fitness, best);  // on top: the curve that matters most
  drawAxisLines(image, plot.fitness);
  drawLegend(image, plot.fitness, {best, mean});
  if (!extra) return plot;

  const int mutation_bottom = fitness_bottom + (height - fitness_bottom) * 2 / 5;
  PlotFrame frame = panelFrame(width, fitness_bottom, mutation_bottom);
  double mutation_high = 0.0;
  for (double v : mutation.y)
    if (std::isfinite(v)) mutation_high = std::max(mutation_high, v);
  frame.x_min = x_min, frame.x_max = x_max;
  frame.y_min = 0.0, frame.y_max = mutation_high > 0.0 ? mutation_high * 1.1 : 1.0;
  drawAxes(image, frame, "generation", "mutation p", true);
  drawSeries(image, frame, mutation);
  drawAxisLines(image, frame);
  plot.mutation = frame;

  const GenesPanelData& genes = *options.genes;
  std::size_t dimension = genes.best.size();
  for (const auto& genome : genes.population) dimension = std::max(dimension, genome.size());
  frame = panelFrame(width, mutation_bottom, height);
  frame.x_min = -0.5, frame.x_max = std::max<double>(static_cast<double>(dimension) - 0.5, 0.5);
  frame.y_min = 0.0, frame.y_max = 1.0;
  drawAxes(image, frame, "gene", "gene value", true);
  for (const auto& genome : genes.population)
    for (std::size_t i = 0; i < genome.size(); ++i)
      image.drawDot(frame.px(static_cast<double>(i)), frame.py(genome[i]), PlotColours::kPopulation, 3);
  Series best_genes{{}, {}, PlotColours::kBestGenes, "best genome"};
  for (std::size_t i = 0; i < genes.best.size(); ++i) {
    best_genes.x.push_back(static_cast<double>(i));
    best_genes.y.push_back(genes.best[i]);
  }
  for (std::size_t i = 0; i < best_genes.x.size(); ++i)
    image.drawDot(frame.px(best_genes.x[i]), frame.py(best_genes.y[i]), best_genes.colour, 7);
  drawAxisLines(image, frame);
  Series population{{}, {}, PlotColours::kPopulation, "last generation"};
  drawLegend(image, frame, {best_genes, population});
  plot.genes = frame;
  return plot;
}

}  // namespace gac::exports
