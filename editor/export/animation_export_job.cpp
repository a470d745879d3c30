#include "editor/export/animation_export_job.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>

#include "core/export/animation_files.hpp"
#include "core/export/run_plot.hpp"
#include "core/export/run_plot_input.hpp"
#include "core/io/trajectory_file.hpp"
#include "core/sim/compile.hpp"
#include "editor/render/animation_video.hpp"
#include "editor/render/filmstrip.hpp"
#include "editor/render/png_file.hpp"

namespace gac::editor {

namespace fs = std::filesystem;
using exports::ExportFormat;

namespace {

std::string lowerExtension(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace

const std::vector<std::optional<ExportFormat>>& animationExportChoices() {
  static const std::vector<std::optional<ExportFormat>> choices = {
      std::nullopt,         ExportFormat::Csv, ExportFormat::Gltf,      ExportFormat::Glb, ExportFormat::Bvh,
      ExportFormat::Mp4,    ExportFormat::Gif, ExportFormat::Filmstrip, ExportFormat::Plot,
  };
  return choices;
}

const char* animationExportLabel(std::optional<ExportFormat> format) {
  if (!format) return "Trajectory JSON";
  switch (*format) {
    case ExportFormat::Csv: return "CSV";
    case ExportFormat::Gltf: return "glTF";
    case ExportFormat::Glb: return "GLB";
    case ExportFormat::Bvh: return "BVH";
    case ExportFormat::Mp4: return "MP4";
    case ExportFormat::Gif: return "GIF";
    case ExportFormat::Filmstrip: return "Filmstrip";
    case ExportFormat::Plot: return "Plot";
  }
  return "?";
}

std::optional<ExportFormat> animationExportFormatFor(const fs::path& path, std::optional<ExportFormat> chosen) {
  const std::string extension = lowerExtension(path);
  if (extension == ".json") return std::nullopt;
  if (extension == ".png") return chosen == ExportFormat::Plot ? ExportFormat::Plot : ExportFormat::Filmstrip;
  if (auto format = exports::exportFormatFromExtension(path)) return format;
  return chosen;
}

std::string withExportExtension(const std::string& file_name, std::optional<ExportFormat> format) {
  // "walk.trajectory.json" and "walk.csv" both come from the stem "walk".
  static const char* const kKnown[] = {".json", ".trajectory", ".csv", ".gltf", ".glb", ".bvh", ".mp4", ".gif", ".png"};
  fs::path name = file_name.empty() ? fs::path("animation") : fs::path(file_name);
  while (std::any_of(std::begin(kKnown), std::end(kKnown), [&](const char* known) { return lowerExtension(name) == known; }))
    name = name.parent_path() / name.stem();
  if (!format) return name.string() + ".trajectory.json";
  return name.string() + std::string(exports::exportFormatExtension(*format));
}

AnimationExportJob::AnimationExportJob(AnimationExportRequest request) : request_(std::move(request)) {}
AnimationExportJob::~AnimationExportJob() {
  if (video_ && !finished_) video_->cancel();
}

bool AnimationExportJob::isVideo() const {
  return request_.format == ExportFormat::Mp4 || request_.format == ExportFormat::Gif;
}
int AnimationExportJob::framesDone() const { return video_ ? video_->framesDone() : 0; }
int AnimationExportJob::framesTotal() const { return video_ ? video_->framesTotal() : 0; }

void AnimationExportJob::finish(bool failed, std::string message) {
  finished_ = true;
  failed_ = failed;
  message_ = std::move(message);
}

std::unique_ptr<AnimationExportJob> AnimationExportJob::start(AnimationExportRequest request) {
  std::unique_ptr<AnimationExportJob> job(new AnimationExportJob(std::move(request)));
  job->runAtOnce();
  return job;
}

void AnimationExportJob::runAtOnce() {
  const std::string name = request_.path.string();
  const std::optional<ExportFormat> format = request_.format;
  Diagnostics written;
  if (format == ExportFormat::Plot) {
    if (request_.run_directory.empty())
      return finish(true, "A plot needs a run directory: start an evolution or open a run first.");
    auto input = exports::loadRunPlotInput(request_.run_directory, true);
    if (!input) return finish(true, "Cannot plot the run:\n" + input.diagnostics().toString());
    exports::RunPlotOptions options;
    options.title = input->title;
    options.genes = input->genes;
    written = writePng(request_.path, exports::drawRunPlot(input->log, options).image);
    if (written.hasErrors()) return finish(true, "Cannot export the plot:\n" + written.toString());
    return finish(false, "Exported the run's fitness plot to " + name);
  }
  if (!request_.trajectory)
    return finish(true, "No animation is shown to export: start an evolution or open a run first.");
  const sim::Trajectory& trajectory = *request_.trajectory;
  if (!format) {
    written = io::saveTrajectory(request_.path, trajectory);
    if (written.hasErrors()) return finish(true, "Cannot export the animation:\n" + written.toString());
    return finish(false, "Exported the shown animation to " + name);
  }
  auto model = sim::compile(request_.project);
  if (!model) return finish(true, "The document does not compile:\n" + model.diagnostics().toString());
  model_ = std::move(model).value();
  if (trajectory.body_names.size() != model_->bodies.size() || trajectory.joint_names.size() != model_->hinges.size())
    return finish(true, "The shown animation is of another structure (the document changed since): show it again first.");
  const std::string label = animationExportLabel(format);
  if (exports::isAnimationFileFormat(*format)) {
    written = exports::writeAnimationFile(*format, request_.path, request_.project, *model_, trajectory);
  } else if (*format == ExportFormat::Filmstrip) {
    written = writeFilmstrip(request_.path, request_.project, *model_, trajectory, FilmstripOptions{});
  } else {
    AnimationVideoOptions options;
    options.video.format = *format == ExportFormat::Gif ? exports::VideoFormat::Gif : exports::VideoFormat::Mp4;
    if (*format == ExportFormat::Gif) options.video.width = 480, options.video.height = 270;
    auto started = AnimationVideoWriter::start(request_.path, request_.project, *model_, trajectory, options);
    if (!started) return finish(true, "Cannot export the video:\n" + started.diagnostics().toString());
    video_ = std::move(started).value();
    return;  // step() renders it
  }
  if (written.hasErrors()) return finish(true, "Cannot export the " + label + ":\n" + written.toString());
  std::string warnings;
  for (const Diagnostic& item : written.items()) warnings += " (" + item.message + ")";
  finish(false, "Exported the shown animation as " + label + " to " + name + warnings);
}

void AnimationExportJob::step(int max_frames, double budget_seconds) {
  if (finished_ || !video_) return;
  const auto start = std::chrono::steady_clock::now();
  bool stopped = false;  // ffmpeg stopped reading: finish() says why
  for (int done = 0; done < max_frames && !video_->allFramesWritten(); ++done) {
    if (!video_->writeNextFrame()) {
      stopped = true;
      break;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > budget_seconds) break;
  }
  if (!stopped && !video_->allFramesWritten()) return;
  const Diagnostics written = video_->finish();
  if (written.hasErrors()) return finish(true, "Cannot export the video:\n" + written.toString());
  finish(false, "Exported the shown animation as " + std::string(animationExportLabel(request_.format)) + " (" +
                    std::to_string(video_->framesDone()) + " frames) to " + request_.path.string());
}

void AnimationExportJob::cancel() {
  if (finished_) return;
  if (video_) video_->cancel();
  finish(false, "Export cancelled; " + request_.path.filename().string() + " was not written");
}

}  // namespace gac::editor
