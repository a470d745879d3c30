// `gac export SOURCE --out FILE [--format F]`: an animation (a run's best, or a project's
// genome) as CSV, glTF/GLB, BVH, MP4, GIF or a filmstrip PNG, or a run's fitness plot PNG.
// Every file is written atomically; bad input gets a message and exit code 1.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/command.hpp"
#include "app/cli/commands/evolve_progress.hpp"
#include "core/export/animation_files.hpp"
#include "core/export/animation_recording.hpp"
#include "core/export/export_format.hpp"
#include "core/export/export_source.hpp"
#include "core/export/run_plot.hpp"
#include "core/export/run_plot_input.hpp"
#include "core/export/video_encoder.hpp"
#include "core/util/number_format.hpp"
#ifdef GAC_WITH_RENDER
#include "editor/render/animation_video.hpp"
#include "editor/render/egl_context.hpp"
#include "editor/render/filmstrip.hpp"
#include "editor/render/png_file.hpp"
#endif

namespace gac::cli {

namespace {

namespace fs = std::filesystem;
using exports::ExportFormat;

struct ExportOptions {
  std::string source;
  std::string out;
  std::string format;
  std::string genome;
  std::optional<double> fps;
  std::optional<double> seconds;
  double unit_scale = 1.0;
  bool no_ground = false;
  std::string size;
  int frames = 6;
  bool plot_genes = false;
  std::string ffmpeg = "ffmpeg";
  bool quiet = false;
};

int fail(const std::string& message) {
  std::cerr << "gac export: " << message << "\n";
  return 1;
}

void printDiagnostics(const Diagnostics& diagnostics) {
  const std::string text = diagnostics.toString();
  if (!text.empty()) std::cerr << text;
}

/// "WxH" as two positive numbers.
std::optional<std::pair<int, int>> parseSize(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) return std::nullopt;
  const auto width = parseInteger(text.substr(0, x));
  const auto height = parseInteger(text.substr(x + 1));
  if (!width || !height || *width < 1 || *height < 1 || *width > 16384 || *height > 16384) return std::nullopt;
  return std::pair<int, int>{static_cast<int>(*width), static_cast<int>(*height)};
}

std::pair<int, int> defaultSize(ExportFormat format, bool plot_genes) {
  switch (format) {
    case ExportFormat::Mp4: return {1280, 720};
    case ExportFormat::Gif: return {480, 270};
    case ExportFormat::Filmstrip: return {320, 400};
    case ExportFormat::Plot: return {900, plot_genes ? 1080 : 540};
    default: return {0, 0};
  }
}

/// Why `out` cannot be written, or an empty string.
std::string checkWritable(const fs::path& out) {
  std::error_code error;
  if (out.empty()) return "--out is empty";
  if (fs::is_directory(out, error)) return out.string() + ": is a folder; --out names the file to write";
  const fs::path folder = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, error)) return out.string() + ": the folder " + folder.string() + " does not exist";
  if (::access(folder.c_str(), W_OK) != 0) return out.string() + ": the folder " + folder.string() + " is not writable";
  return {};
}

/// Progress of rendered frames on stderr: a bar on a terminal, a line per tenth otherwise.
class FrameProgress {
 public:
  FrameProgress(ProgressStyle style) : style_(style), start_(std::chrono::steady_clock::now()) {}
  bool operator()(int done, int total) {
    if (style_ == ProgressStyle::Quiet) return true;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done > 0 ? seconds * (total - done) / done : 0.0;
    if (style_ == ProgressStyle::Bar) {
      constexpr int kWidth = 30;
      const int filled = total > 0 ? done * kWidth / total : kWidth;
      std::fprintf(stderr, "\r[%s%s] %d/%d frames  %.1f s  ETA %.0f s\033[K", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '.').c_str(), done, total, seconds, eta);
      if (done == total) std::fputc('\n', stderr);
    } else if (done == total || done * 10 / total != (done - 1) * 10 / total) {
      std::fprintf(stderr, "rendered %d/%d frames (%.1f s)\n", done, total, seconds);
    }
    std::fflush(stderr);
    return true;
  }

 private:
  ProgressStyle style_;
  std::chrono::steady_clock::time_point start_;
};

int runExport(const ExportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<ExportFormat> format;
  if (!options.format.empty()) {
    format = exports::parseExportFormat(options.format);
    if (!format) return fail("unknown format \"" + options.format + "\"; use one of " + exports::exportFormatList());
  } else {
    format = exports::exportFormatFromExtension(options.out);
    if (!format)
      return fail("cannot tell the format from \"" + options.out + "\"; give --format (one of " +
                  exports::exportFormatList() + ")");
  }
  if (!(options.unit_scale > 0.0 && std::isfinite(options.unit_scale)))
    return fail("--unit-scale must be a positive number, got " + formatNumber(options.unit_scale));
  exports::RecordingOptions recording_options{options.fps, options.seconds};
  if (std::string problem = exports::checkRecordingOptions(recording_options); !problem.empty()) return fail(problem);
  std::pair<int, int> size = defaultSize(*format, options.plot_genes);
  if (!options.size.empty()) {
    const auto parsed = parseSize(options.size);
    if (!parsed) return fail("--size must be WIDTHxHEIGHT in pixels (like 1280x720), got \"" + options.size + "\"");
    size = *parsed;
  }
  if (options.frames < 1 || options.frames > 64) return fail("--frames must be from 1 to 64, got " + std::to_string(options.frames));
  if (std::string problem = checkWritable(options.out); !problem.empty()) return fail(problem);
  if (*format == ExportFormat::Gif && options.fps && exports::gifFrameRate(*options.fps) != *options.fps)
    std::cerr << "gac export: warning: GIF frame delays are whole hundredths of a second: " << formatNumber(*options.fps)
              << " fps plays at " << formatNumber(exports::gifFrameRate(*options.fps)) << " fps\n";
  const fs::path out = options.out;
  const std::string format_name(exports::exportFormatName(*format));

#ifndef GAC_WITH_RENDER
  if (exports::isRenderedFormat(*format) || *format == ExportFormat::Plot)
    return fail(format_name + " needs the renderer library; this gac was built without the editor (GAC_BUILD_EDITOR)");
#endif

  if (*format == ExportFormat::Plot) {
    auto input = exports::loadRunPlotInput(options.source, options.plot_genes);
    printDiagnostics(input.diagnostics());
    if (!input) return 1;
    exports::RunPlotOptions plot_options;
    plot_options.width = size.first;
    plot_options.height = size.second;
    plot_options.title = input->title;
    plot_options.genes = input->genes;
    const exports::RunPlot plot = exports::drawRunPlot(input->log, plot_options);
#ifdef GAC_WITH_RENDER
    const Diagnostics written = editor::writePng(out, plot.image);
    printDiagnostics(written);
    if (written.hasErrors()) return 1;
#endif
    if (!options.quiet)
      std::cout << "wrote " << out.string() << ": plot of " << input->log.size() << " generations, "
                << plot.image.width() << "x" << plot.image.height() << "\n";
    return 0;
  }

  std::optional<fs::path> genome_file;
  if (!options.genome.empty()) genome_file = fs::path(options.genome);
  auto source = exports::loadExportSource(options.source, genome_file);
  printDiagnostics(source.diagnostics());
  if (!source) return 1;
  const exports::ExportSource& animation = source.value();
  if (*format == ExportFormat::Gif && !options.fps)  // the playback rate, made one a GIF can hold
    recording_options.fps = exports::gifFrameRate(animation.project.scene.playback_rate);
  const exports::Recording recording = exports::recordAnimation(*animation.problem, animation.genome, recording_options);
  if (recording.blew_up)
    std::cerr << "gac export: warning: the physics blew up (" << recording.blow_up_reason
              << "); the animation stops there\n";
  const sim::Trajectory& trajectory = recording.trajectory;
  const sim::Model& model = animation.problem->model();
  const double simulated = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  Diagnostics written;
  if (exports::isAnimationFileFormat(*format)) {
    exports::AnimationFileOptions file_options;
    file_options.unit_scale = options.unit_scale;
    file_options.ground = !options.no_ground;
    written = exports::writeAnimationFile(*format, out, animation.project, model, trajectory, file_options);
  }
#ifdef GAC_WITH_RENDER
  else {
    std::string error;
    auto context = editor::EglContext::create(error);
    if (!context) return fail(error);
    if (*format == ExportFormat::Filmstrip) {
      editor::FilmstripOptions filmstrip;
      filmstrip.frames = options.frames;
      filmstrip.frame_width = size.first;
      filmstrip.frame_height = size.second;
      filmstrip.ground = !options.no_ground;
      written = editor::writeFilmstrip(out, animation.project, model, trajectory, filmstrip);
    } else {
      editor::AnimationVideoOptions video;
      video.video.format = *format == ExportFormat::Gif ? exports::VideoFormat::Gif : exports::VideoFormat::Mp4;
      video.video.width = size.first;
      video.video.height = size.second;
      video.video.ffmpeg = options.ffmpeg;
      video.ground = !options.no_ground;
      video.progress = FrameProgress(chooseProgressStyle(stderr, options.quiet));
      written = editor::writeAnimationVideo(out, animation.project, model, trajectory, video);
    }
  }
#endif
  printDiagnostics(written);
  if (written.hasErrors()) return 1;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!options.quiet) {
    std::printf("wrote %s: %s, %zu frames at %s fps (%.3g s of animation) from %s; simulated in %.2f s, %.2f s in all\n",
                out.string().c_str(), format_name.c_str(), trajectory.frames.size(), formatNumber(trajectory.rate).c_str(),
                trajectory.frames.empty() ? 0.0 : trajectory.frames.back().time, animation.genome_origin.c_str(),
                simulated, seconds);
  }
  return 0;
}

}  // namespace

void registerExportCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand(
      "export", "Write an animation as csv, gltf, glb, bvh, mp4, gif or a filmstrip PNG, or a run's fitness plot PNG");
  command->add_option("SOURCE", options->source,
                      "run directory (its best genome), or a project (NAME.gac.json, its folder, a thesis folder)")
      ->required();
  command->add_option("--out", options->out, "the file to write")->required();
  command->add_option("--format", options->format,
                      "one of " + exports::exportFormatList() + " (default: from --out's extension)");
  command->add_option("--genome", options->genome,
                      "genome file ({\"genome\": [...]} or a list); default: the run's best, or the project's kept animation");
  command->add_option("--fps", options->fps, "frames per second (default: the project's playback rate)");
  command->add_option("--seconds", options->seconds, "seconds of animation (default: the task's duration)");
  command->add_option("--unit-scale", options->unit_scale,
                      "multiplies every length in csv, gltf/glb and bvh (default 1: thesis units; see docs/export.md)");
  command->add_flag("--no-ground", options->no_ground, "leave the ground out (gltf/glb, video, filmstrip)");
  command->add_option("--size", options->size,
                      "WIDTHxHEIGHT pixels: the video (1280x720 mp4, 480x270 gif), each filmstrip frame (320x400) or "
                      "the plot (900x540)");
  command->add_option("--frames", options->frames, "filmstrip: how many frames side by side (default 6)");
  command->add_flag("--plot-genes", options->plot_genes, "plot: add the mutation probability and genes panels");
  command->add_option("--ffmpeg", options->ffmpeg, "ffmpeg program for mp4 and gif (default: ffmpeg in PATH)");
  command->add_flag("--quiet", options->quiet, "print nothing but problems");
  command->callback([options, &context] { context.exit_code = runExport(*options); });
}

}  // namespace gac::cli
