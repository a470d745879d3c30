#pragma once
// Video files through ffmpeg: frames go as raw RGB on a pipe (popen) to
// `ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i -`, which writes H.264 (yuv420p)
// MP4 or a GIF into a temporary file beside the output; finish() renames it over the
// output, so a failed or cancelled export leaves no half-written file. A GIF uses one
// palette for the whole clip, made by ffmpeg's palettegen from a few sample frames first.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/util/diagnostics.hpp"

namespace gac::exports {

enum class VideoFormat { Mp4, Gif };

struct VideoSettings {
  VideoFormat format = VideoFormat::Mp4;
  int width = 1280;         // pixels; even for MP4 (yuv420p)
  int height = 720;
  double fps = 60.0;
  std::string ffmpeg = "ffmpeg";  // program name (looked up in PATH) or path
};

/// The ffmpeg program's full path, if `program` (a name looked up in PATH, or a path) runs.
std::optional<std::filesystem::path> findProgram(const std::string& program);

/// The fastest rate up to `fps` a GIF plays exactly: its frame delays are whole hundredths
/// of a second (60 -> 50, 30 -> 25, 24 -> 20; 50 and 25 stay).
double gifFrameRate(double fps);

/// What is wrong with `settings` for `format` (empty when they are fine).
std::string checkVideoSettings(const VideoSettings& settings);

class VideoEncoder {
 public:
  /// Starts ffmpeg writing `output`; fails (naming the problem) when ffmpeg is missing or the
  /// settings are unusable.
  static Result<std::unique_ptr<VideoEncoder>> start(const std::filesystem::path& output, const VideoSettings& settings);
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;
  /// Cancels unless finished.
  ~VideoEncoder();

  /// GIF only, before the first frame: the clip's palette from these sample frames (each
  /// width x height x 3 bytes). Without it a GIF gets a palette per frame (larger files).
  Diagnostics makePalette(const std::vector<std::vector<std::uint8_t>>& sample_frames);
  /// Sends one frame: width x height x 3 bytes, RGB, top row first. False once ffmpeg has
  /// stopped reading (finish() then says why).
  bool writeFrame(const std::uint8_t* rgb);
  /// Waits for ffmpeg and moves the file into place; errors carry ffmpeg's own messages.
  Diagnostics finish();
  /// Stops ffmpeg and removes the temporary file; the output is left as it was.
  void cancel();
  int framesWritten() const { return frames_; }

 private:
  VideoEncoder(std::filesystem::path output, std::filesystem::path temporary, std::filesystem::path ffmpeg,
               VideoSettings settings)
      : output_(std::move(output)), temporary_(std::move(temporary)), ffmpeg_(std::move(ffmpeg)),
        settings_(std::move(settings)) {}
  /// The ffmpeg command line reading raw frames on stdin, writing `output`, its stderr to log_.
  std::string command(const std::string& filters_and_output) const;
  bool openPipe();
  int closePipe();
  void removeTemporaries();

  std::filesystem::path output_;
  std::filesystem::path temporary_;  // ffmpeg's output, renamed over output_ by finish()
  std::filesystem::path ffmpeg_;
  std::filesystem::path log_;        // ffmpeg's stderr
  std::filesystem::path palette_;    // GIF: the clip's palette (PNG), when made
  VideoSettings settings_;
  std::FILE* pipe_ = nullptr;       // opened by the first frame
  int frames_ = 0;
  bool broken_ = false;
  bool done_ = false;               // finished or cancelled
};

}  // namespace gac::exports
