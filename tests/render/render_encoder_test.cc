// VideoEncoder against the real ffmpeg, and against stand-ins that fail.
#include "tools/render/video_encoder.h"

#include <sys/wait.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/render/test_log.h"

namespace fleet::render {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

bool no_children_left() {
  int status = 0;
  return ::waitpid(-1, &status, WNOHANG) == -1 && errno == ECHILD;
}

class RenderEncoderTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("render-encoder"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(RenderEncoderTest, EncodesFramesIntoAnMp4) {
  const std::string out = dir_ + "/v.mp4";
  {
    VideoEncoder encoder(out, 64, 48, 25.0);
    Image frame(64, 48, {0.2f, 0.5f, 0.8f});
    for (int i = 0; i < 10; ++i) encoder.write(frame);
    EXPECT_EQ(encoder.frames_written(), 10);
    encoder.finish();
  }
  EXPECT_TRUE(fs::exists(out));
  EXPECT_GT(fs::file_size(out), 100u);
  EXPECT_TRUE(no_children_left());
}

TEST_F(RenderEncoderTest, WrongFrameSizeIsRefused) {
  VideoEncoder encoder(dir_ + "/v.mp4", 64, 48, 25.0);
  EXPECT_THROW(encoder.write(Image(32, 48)), std::runtime_error);
  encoder.finish();
  EXPECT_THROW(encoder.write(Image(64, 48)), std::runtime_error) << "finished";
}

TEST_F(RenderEncoderTest, AbandonedVideoIsRemovedAndTheChildReaped) {
  const std::string out = dir_ + "/v.mp4";
  {
    VideoEncoder encoder(out, 64, 48, 25.0);
    encoder.write(Image(64, 48));
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(no_children_left());
}

TEST_F(RenderEncoderTest, AMissingEncoderIsAClearError) {
  try {
    VideoEncoder encoder(dir_ + "/v.mp4", 64, 48, 25.0, "fleet-no-such-ffmpeg");
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_THAT(error.what(), HasSubstr("cannot start 'fleet-no-such-ffmpeg'"));
  }
}

TEST_F(RenderEncoderTest, AnEncoderThatDiesIsAnErrorNotASignal) {
  bool threw = false;
  try {
    VideoEncoder encoder(dir_ + "/v.mp4", 640, 480, 25.0, "false");
    const Image frame(640, 480);
    for (int i = 0; i < 100; ++i) encoder.write(frame);  // 90 MB: far more than any buffer
    encoder.finish();
  } catch (const std::runtime_error& error) {
    threw = true;
    EXPECT_THAT(error.what(), HasSubstr("ffmpeg"));
  }
  EXPECT_TRUE(threw);
  EXPECT_TRUE(no_children_left());
}

}  // namespace
}  // namespace fleet::render
