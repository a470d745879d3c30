#pragma once
// The editor's Export animation...: the shown animation in any of `gac export`'s formats
// (docs/export.md) or as its trajectory JSON. Files, filmstrips and plots are written at
// once; video renders a few frames per window frame in the editor's own GL context, so
// the window shows a progress bar and Cancel works.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/export/export_format.hpp"
#include "core/model/project.hpp"
#include "core/sim/model.hpp"
#include "core/sim/trajectory.hpp"

namespace gac::editor {

class AnimationVideoWriter;

/// What the export dialog offers, in its order; none is the trajectory JSON.
const std::vector<std::optional<exports::ExportFormat>>& animationExportChoices();
/// The dialog's label of a choice ("Trajectory JSON", "CSV", "glTF", "GLB", "BVH", "MP4",
/// "GIF", "Filmstrip", "Plot"): what scripts click.
const char* animationExportLabel(std::optional<exports::ExportFormat> format);
/// The format a file name asks for: its extension (.json: the trajectory), else `chosen`
/// (a .png is a filmstrip unless the plot is chosen).
std::optional<exports::ExportFormat> animationExportFormatFor(const std::filesystem::path& path,
                                                              std::optional<exports::ExportFormat> chosen);
/// `file_name` with the extension of `format` ("animation.csv", "animation.trajectory.json").
std::string withExportExtension(const std::string& file_name, std::optional<exports::ExportFormat> format);

struct AnimationExportRequest {
  std::filesystem::path path;
  std::optional<exports::ExportFormat> format;       // none: the trajectory JSON
  Project project;                                   // the document (bodies' colours, view, scene)
  std::shared_ptr<const sim::Trajectory> trajectory;  // the shown animation
  std::filesystem::path run_directory;               // for the plot
};

class AnimationExportJob {
 public:
  /// Starts the export; everything but video is written here. Needs the GL context current
  /// (filmstrip, video).
  static std::unique_ptr<AnimationExportJob> start(AnimationExportRequest request);
  ~AnimationExportJob();

  /// Video: renders and sends frames until `max_frames` are done or `budget_seconds` have
  /// passed, and finishes the file after the last. Needs the GL context current.
  void step(int max_frames, double budget_seconds);
  /// Stops a video export; nothing is written.
  void cancel();

  bool finished() const { return finished_; }
  bool failed() const { return failed_; }
  /// What happened, for the status bar (or, when failed, the error dialog).
  const std::string& message() const { return message_; }
  const std::filesystem::path& path() const { return request_.path; }
  bool isVideo() const;
  int framesDone() const;
  int framesTotal() const;

 private:
  explicit AnimationExportJob(AnimationExportRequest request);
  void finish(bool failed, std::string message);
  void runAtOnce();

  AnimationExportRequest request_;
  std::optional<sim::Model> model_;
  std::unique_ptr<AnimationVideoWriter> video_;
  bool finished_ = false;
  bool failed_ = false;
  std::string message_;
};

}  // namespace gac::editor
