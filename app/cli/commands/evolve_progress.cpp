#include "app/cli/commands/evolve_progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace gac::cli {

namespace {

constexpr int kBarWidth = 24;  // characters

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long total = std::lround(seconds);
  char text[32];
  if (total >= 3600) std::snprintf(text, sizeof text, "%ldh%02ldm", total / 3600, (total / 60) % 60);
  else if (total >= 60) std::snprintf(text, sizeof text, "%ldm%02lds", total / 60, total % 60);
  else std::snprintf(text, sizeof text, "%lds", total);
  return text;
}

}  // namespace

ProgressStyle chooseProgressStyle(std::FILE* stream, bool quiet) {
  if (quiet) return ProgressStyle::Quiet;
  return isatty(fileno(stream)) ? ProgressStyle::Bar : ProgressStyle::Lines;
}

EvolveProgress::EvolveProgress(ProgressStyle style, int total_generations, std::FILE* stream, ga::GenerationStats start,
                               std::optional<double> budget_seconds)
    : style_(style),
      total_generations_(std::max(1, total_generations)),
      stream_(stream),
      start_(start),
      budget_seconds_(budget_seconds) {}

void EvolveProgress::onGeneration(const ga::GenerationStats& stats, const ga::Population&) {
  if (style_ == ProgressStyle::Quiet) return;
  const double seconds = stats.seconds - start_.seconds;
  const double evaluations = static_cast<double>(stats.evaluations - start_.evaluations);
  const int generations = stats.generation - start_.generation;
  const double rate = seconds > 0 ? evaluations / seconds : 0.0;
  double eta = generations > 0 ? (total_generations_ - stats.generation) * seconds / generations : NAN;
  double done = static_cast<double>(stats.generation) / total_generations_;
  if (budget_seconds_ && *budget_seconds_ > 0) {
    // The budget is checked between generations: the run ends after the one that spends it.
    const double budget_left = std::max(0.0, *budget_seconds_ - seconds);
    eta = std::isfinite(eta) ? std::min(eta, budget_left) : budget_left;
    done = std::max(done, seconds / *budget_seconds_);
  }
  if (style_ == ProgressStyle::Lines) {
    std::fprintf(stream_, "generation %d/%d best %.6g mean %.6g evaluations/s %.1f eta %s\n", stats.generation,
                 total_generations_, stats.best, stats.mean, rate, formatDuration(eta).c_str());
  } else {
    const int filled = std::clamp(static_cast<int>(done * kBarWidth), 0, kBarWidth);
    const std::string bar = std::string(filled, '#') + std::string(kBarWidth - filled, '.');
    std::fprintf(stream_, "\r[%s] %d/%d  best %.6g  mean %.6g  %.1f eval/s  ETA %s\033[K", bar.c_str(),
                 stats.generation, total_generations_, stats.best, stats.mean, rate, formatDuration(eta).c_str());
    bar_drawn_ = true;
  }
  std::fflush(stream_);
}

void EvolveProgress::finish() {
  if (bar_drawn_) std::fputc('\n', stream_);
  bar_drawn_ = false;
  std::fflush(stream_);
}

}  // namespace gac::cli
