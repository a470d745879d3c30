// Filmstrips and video drawn offscreen by the editor's renderer (EGL surfaceless).

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "core/export/video_encoder.hpp"
#include "editor/render/animation_video.hpp"
#include "editor/render/egl_context.hpp"
#include "editor/render/filmstrip.hpp"
#include "tests/core/export/export_test_helpers.hpp"
#include "tests/core/sim/sim_test_models.hpp"

namespace gac::editor {
namespace {

namespace fs = std::filesystem;

class AnimationPictures : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    context_ = EglContext::create(error);
    if (!context_) GTEST_SKIP() << "no offscreen OpenGL: " << error;
  }
  std::unique_ptr<EglContext> context_;
};

/// The walker with every body pure red, so its pixels are easy to find on the grey ground.
exports::test::RecordedAnimation redWalker() {
  Project project = sim::test::walker();
  for (Body& body : project.structure.bodies) body.colour = {1.0f, 0.0f, 0.0f};
  return exports::test::recordProject(project, 9, {30.0, 2.0});
}

bool isRed(exports::Rgb c) { return c.r > 90 && c.r > 2 * c.g + 20 && c.r > 2 * c.b + 20; }

TEST_F(AnimationPictures, FilmstripShowsTheCharacterInTheMiddleOfEveryFrame) {
  const auto animation = redWalker();
  FilmstripOptions options;
  options.frames = 4;
  options.frame_width = 160;
  options.frame_height = 200;
  auto strip = renderFilmstrip(animation.project, animation.model(), animation.trajectory(), options);
  ASSERT_TRUE(strip) << strip.diagnostics().toString();
  const exports::RgbImage& image = strip.value();
  EXPECT_EQ(image.width(), 4 * 160 + 3 * kFilmstripGap);
  EXPECT_EQ(image.height(), 200);
  for (int tile = 0; tile < 4; ++tile) {
    const int left = tile * (160 + kFilmstripGap);
    // The camera follows the character: its red pixels are centred in every frame.
    long count = 0, sum_x = 0, sum_y = 0;
    for (int y = 0; y < 200; ++y)
      for (int x = 0; x < 160; ++x)
        if (isRed(image.at(left + x, y))) ++count, sum_x += x, sum_y += y;
    ASSERT_GT(count, 500) << "tile " << tile;
    EXPECT_NEAR(static_cast<double>(sum_x) / count, 80.0, 25.0) << "tile " << tile;
    EXPECT_NEAR(static_cast<double>(sum_y) / count, 100.0, 45.0) << "tile " << tile;
    // The time label is white, in the top-left corner.
    int white = 0;
    for (int y = 8; y < 22; ++y)
      for (int x = 8; x < 120; ++x) white += image.at(left + x, y) == exports::Rgb{255, 255, 255};
    EXPECT_GT(white, 40) << "tile " << tile;
    // The ground with its grid below the character, the sky above: not one flat colour.
    EXPECT_NE(image.at(left + 5, 195), image.at(left + 5, 30));
    if (tile > 0) {
      EXPECT_EQ(image.at(left - 1, 100), (exports::Rgb{40, 40, 44}));  // the gap
    }
  }
}

TEST_F(AnimationPictures, FilmstripFramesSpanTheAnimation) {
  const auto animation = redWalker();
  const std::vector<std::size_t> frames = filmstripFrames(animation.trajectory(), 5);
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_EQ(frames.front(), 0u);
  EXPECT_EQ(frames.back(), animation.trajectory().frames.size() - 1);
  FilmstripOptions too_many;
  too_many.frames = 65;
  EXPECT_FALSE(renderFilmstrip(animation.project, animation.model(), animation.trajectory(), too_many));
}

TEST_F(AnimationPictures, VideoReportsProgressAndCancelLeavesNoFile) {
  if (!exports::findProgram("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  const auto animation = redWalker();
  const fs::path folder = fs::path(::testing::TempDir()) / "gac-animation-video";
  fs::remove_all(folder);
  fs::create_directories(folder);
  AnimationVideoOptions options;
  options.video.width = 64;
  options.video.height = 48;
  int calls = 0, last_total = 0;
  options.progress = [&](int done, int total) {
    ++calls;
    last_total = total;
    EXPECT_EQ(done, calls);
    return true;
  };
  const Diagnostics written = writeAnimationVideo(folder / "walk.mp4", animation.project, animation.model(),
                                                  animation.trajectory(), options);
  ASSERT_FALSE(written.hasErrors()) << written.toString();
  EXPECT_EQ(calls, 61);  // 2 s at 30 fps and t = 0
  EXPECT_EQ(last_total, 61);
  EXPECT_GT(fs::file_size(folder / "walk.mp4"), 1000u);

  options.progress = [](int done, int) { return done < 5; };  // Cancel after five frames
  const Diagnostics cancelled = writeAnimationVideo(folder / "cancelled.mp4", animation.project, animation.model(),
                                                    animation.trajectory(), options);
  EXPECT_TRUE(cancelled.hasErrors());
  EXPECT_NE(cancelled.toString().find("cancelled"), std::string::npos);
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(folder)) left.push_back(entry.path().filename().string());
  EXPECT_EQ(left, (std::vector<std::string>{"walk.mp4"}));  // no temporary file, no cancelled.mp4
}

}  // namespace
}  // namespace gac::editor
