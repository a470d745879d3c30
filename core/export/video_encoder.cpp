#include "core/export/video_encoder.hpp"

#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "core/util/number_format.hpp"

namespace gac::exports {

namespace fs = std::filesystem;

namespace {

/// `text` in single quotes for /bin/sh.
std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// While alive, a write into a pipe ffmpeg has closed fails with EPIPE in this thread
/// instead of killing the process with SIGPIPE; the signal it leaves pending is consumed.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_signal_);
    sigaddset(&pipe_signal_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_signal_, &previous_);
  }
  ~SigpipeBlock() {
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGPIPE) && !sigismember(&previous_, SIGPIPE)) {
      const timespec no_wait{0, 0};
      sigtimedwait(&pipe_signal_, nullptr, &no_wait);
    }
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;

 private:
  sigset_t pipe_signal_;
  sigset_t previous_;
};

std::string readLog(const fs::path& log) {
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  std::string out = text.str();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

std::optional<fs::path> findProgram(const std::string& program) {
  if (program.empty()) return std::nullopt;
  if (program.find('/') != std::string::npos) {
    if (::access(program.c_str(), X_OK) == 0) return fs::path(program);
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::istringstream folders(path ? path : "/usr/bin:/bin");
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    const fs::path candidate = fs::path(folder.empty() ? "." : folder) / program;
    std::error_code error;
    if (fs::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

double gifFrameRate(double fps) {
  if (!(fps > 0.0)) return fps;
  const double delay = std::ceil(100.0 / fps - 1e-9);  // hundredths of a second per frame
  return 100.0 / delay;
}

std::string checkVideoSettings(const VideoSettings& settings) {
  if (settings.width < 16 || settings.height < 16 || settings.width > 7680 || settings.height > 4320)
    return "video size must be from 16x16 to 7680x4320, got " + std::to_string(settings.width) + "x" +
           std::to_string(settings.height);
  if (settings.format == VideoFormat::Mp4 && (settings.width % 2 != 0 || settings.height % 2 != 0))
    return "MP4 (H.264, yuv420p) needs an even width and height, got " + std::to_string(settings.width) + "x" +
           std::to_string(settings.height);
  if (!(settings.fps > 0.0 && settings.fps <= 1000.0)) return "frame rate must be in (0, 1000], got " + formatNumber(settings.fps);
  return {};
}

Result<std::unique_ptr<VideoEncoder>> VideoEncoder::start(const fs::path& output, const VideoSettings& settings) {
  using Started = Result<std::unique_ptr<VideoEncoder>>;
  Diagnostics diagnostics;
  const SourceRef where{output.string(), 0, ""};
  if (std::string problem = checkVideoSettings(settings); !problem.empty()) {
    diagnostics.error(where, problem);
    return Started::failure(diagnostics);
  }
  const auto ffmpeg = findProgram(settings.ffmpeg);
  if (!ffmpeg) {
    diagnostics.error(where, "ffmpeg (\"" + settings.ffmpeg +
                                 "\") was not found; install it (Debian: apt-get install ffmpeg) to write video");
    return Started::failure(diagnostics);
  }
  // The temporary file is created here, beside the output (so the rename stays on one file
  // system), and ffmpeg overwrites it.
  std::string temporary = output.string() + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) {
    diagnostics.error(where, std::string("cannot create a temporary file beside it: ") + std::strerror(errno));
    return Started::failure(diagnostics);
  }
  ::fchmod(fd, 0644);  // mkstemp makes it 0600; videos are meant to be shared
  ::close(fd);
  auto encoder = std::unique_ptr<VideoEncoder>(new VideoEncoder(output, temporary, *ffmpeg, settings));
  encoder->log_ = temporary + ".log";
  return Started(std::move(encoder));
}

std::string VideoEncoder::command(const std::string& filters_and_output) const {
  return shellQuoted(ffmpeg_.string()) + " -nostdin -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
         std::to_string(settings_.width) + "x" + std::to_string(settings_.height) + " -r " +
         formatNumber(settings_.fps) + " -i - " + filters_and_output + " 2>" + shellQuoted(log_.string());
}

Diagnostics VideoEncoder::makePalette(const std::vector<std::vector<std::uint8_t>>& sample_frames) {
  Diagnostics diagnostics;
  const SourceRef where{output_.string(), 0, ""};
  if (settings_.format != VideoFormat::Gif || pipe_ || done_ || sample_frames.empty()) return diagnostics;
  const fs::path palette = temporary_.string() + ".palette.png";
  std::FILE* pipe = ::popen(command("-vf palettegen=stats_mode=full -frames:v 1 -update 1 -f image2 " +
                                    shellQuoted(palette.string()))
                                .c_str(),
                            "w");
  if (!pipe) {
    diagnostics.error(where, std::string("cannot start ffmpeg: ") + std::strerror(errno));
    return diagnostics;
  }
  const std::size_t size = static_cast<std::size_t>(settings_.width) * static_cast<std::size_t>(settings_.height) * 3;
  int status = -1;
  {
    SigpipeBlock block;
    for (const auto& frame : sample_frames)
      if (frame.size() != size || std::fwrite(frame.data(), 1, size, pipe) != size) break;
    status = ::pclose(pipe);
  }
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string log = readLog(log_);
    diagnostics.error(where, "ffmpeg could not make the GIF's palette" + (log.empty() ? std::string() : ": " + log));
    std::error_code error;
    fs::remove(palette, error);
    return diagnostics;
  }
  palette_ = palette;
  return diagnostics;
}

bool VideoEncoder::openPipe() {
  std::string arguments;
  if (settings_.format == VideoFormat::Mp4) {
    arguments = "-an -c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p -movflags +faststart -f mp4 ";
  } else if (!palette_.empty()) {
    // One palette for the clip: the background stays identical from frame to frame, so
    // ffmpeg stores only the changed rectangles.
    arguments = "-i " + shellQuoted(palette_.string()) +
                " -an -lavfi '[0:v][1:v]paletteuse=dither=bayer:bayer_scale=5:diff_mode=rectangle' -f gif ";
  } else {
    arguments = "-an -vf 'split[a][b];[a]palettegen=stats_mode=single[p];[b][p]paletteuse=new=1:dither=bayer' -f gif ";
  }
  pipe_ = ::popen(command(arguments + shellQuoted(temporary_.string())).c_str(), "w");
  broken_ = pipe_ == nullptr;
  return pipe_ != nullptr;
}

VideoEncoder::~VideoEncoder() {
  if (!done_) cancel();
}

bool VideoEncoder::writeFrame(const std::uint8_t* rgb) {
  if (done_ || broken_) return false;
  if (!pipe_ && !openPipe()) return false;
  const std::size_t size = static_cast<std::size_t>(settings_.width) * static_cast<std::size_t>(settings_.height) * 3;
  SigpipeBlock block;
  if (std::fwrite(rgb, 1, size, pipe_) != size) {
    broken_ = true;
    return false;
  }
  ++frames_;
  return true;
}

int VideoEncoder::closePipe() {
  if (!pipe_) return -1;
  SigpipeBlock block;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  return status;
}

void VideoEncoder::removeTemporaries() {
  std::error_code error;
  fs::remove(log_, error);
  if (!palette_.empty()) fs::remove(palette_, error);
}

Diagnostics VideoEncoder::finish() {
  Diagnostics diagnostics;
  const SourceRef where{output_.string(), 0, ""};
  if (done_) {
    diagnostics.error(where, "the video was already finished or cancelled");
    return diagnostics;
  }
  done_ = true;
  const bool opened = pipe_ != nullptr;
  const int status = closePipe();
  const bool ok = opened && status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0 && !broken_;
  std::error_code error;
  if (!ok || frames_ == 0) {
    const std::string log = readLog(log_);
    diagnostics.error(where, frames_ == 0 && !broken_ ? std::string("no frames to encode")
                                                      : "ffmpeg failed" + (log.empty() ? std::string() : ": " + log));
    fs::remove(temporary_, error);
  } else {
    fs::rename(temporary_, output_, error);
    if (error) {
      diagnostics.error(where, "cannot replace the file: " + error.message());
      fs::remove(temporary_, error);
    }
  }
  removeTemporaries();
  return diagnostics;
}

void VideoEncoder::cancel() {
  if (done_) return;
  done_ = true;
  closePipe();  // ffmpeg sees the end of its input, finishes and exits
  std::error_code error;
  fs::remove(temporary_, error);
  removeTemporaries();
}

}  // namespace gac::exports
