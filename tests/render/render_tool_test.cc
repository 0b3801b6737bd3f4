// The real fleet-render executable on real logs written with LCM's writer:
// videos checked with ffprobe, pictures decoded, errors and exit codes.
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fleet/scene_t.hpp>
#include <fleet/world_state_t.hpp>

#include "tests/render/test_log.h"
#include "tools/render/palette.h"
#include "tools/render/png.h"

extern char** environ;

namespace fleet::render {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

struct ProcessResult {
  int exit_code{-1};
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `args` (args[0] looked up in PATH) to completion; stdout and stderr go to files.
ProcessResult run_process(const std::vector<std::string>& args, const std::string& dir) {
  const std::string out_path = dir + "/stdout.txt";
  const std::string err_path = dir + "/stderr.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (std::string& arg : copy) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ProcessResult run;
  if (error != 0) {
    run.err = "spawn failed";
    return run;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = slurp(out_path);
  run.err = slurp(err_path);
  return run;
}

int count_lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

class RenderToolTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("render-tool"); }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  ProcessResult render(std::vector<std::string> args) {
    args.insert(args.begin(), FLEET_RENDER_EXE);
    return run_process(args, dir_);
  }

  // codec_name, width, height, nb_read_frames of the first video stream.
  nlohmann::json probe(const std::string& video) {
    const ProcessResult run = run_process({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                                 "-show_entries", "stream=codec_name,width,height,nb_read_frames",
                                 "-of", "json", video},
                                dir_);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out, nullptr, false);
    if (json.is_discarded() || json["streams"].empty()) return nlohmann::json::object();
    return json["streams"][0];
  }

  std::string write_synthetic(const std::string& name, int frames = 60, int robots = 2) {
    test::write_log(path(name), test::synthetic_run(frames, robots));
    return path(name);
  }

  std::string dir_;
};

TEST_F(RenderToolTest, VideoHasTheExpectedFramesSizeAndCodec) {
  const std::string log = write_synthetic("run.lcmlog");
  const ProcessResult run = render({log, "--out", path("video.mp4")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "") << "a clean log renders silently (no tty, no --progress)";
  EXPECT_THAT(run.out, HasSubstr("video.mp4"));
  const auto stream = probe(path("video.mp4"));
  EXPECT_EQ(stream.value("codec_name", ""), "h264");
  EXPECT_EQ(stream.value("width", 0), 1280);
  EXPECT_EQ(stream.value("height", 0), 720);
  EXPECT_EQ(stream.value("nb_read_frames", ""), "30") << "1 s of a 60 Hz world at 30 fps";
}

TEST_F(RenderToolTest, SpeedAndFpsPickFramesBySimTime) {
  const std::string log = write_synthetic("run.lcmlog", 120);
  const ProcessResult run = render({log, "--out", path("fast.mp4"), "--speed", "2", "--size", "320x240",
                          "--fps", "30", "--progress"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("30/30 frames")) << "--progress draws the bar on stderr";
  const auto stream = probe(path("fast.mp4"));
  EXPECT_EQ(stream.value("nb_read_frames", ""), "30") << "2 s of sim at 2x: 1 s of video";
  EXPECT_EQ(stream.value("width", 0), 320);
}

TEST_F(RenderToolTest, PathPictureShowsEachRobotsPathInItsColour) {
  const std::string log = write_synthetic("run.lcmlog");
  const ProcessResult run = render({log, "--paths", path("paths.png"), "--size", "800x600"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_FALSE(fs::exists(path("run.mp4"))) << "--paths alone makes no video";
  const Image image = read_png(path("paths.png"));
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 600);
  // Each robot's path is a horizontal line; find rows that hold many pixels of its colour.
  for (int id = 0; id < 2; ++id) {
    const Rgb c = robot_color(id);
    int best_row_count = 0;
    for (int y = 0; y < image.height; ++y) {
      int count = 0;
      for (int x = 0; x < image.width; ++x) {
        const uint8_t* p = image.pixel(x, y);
        count += std::abs(p[0] - to_byte(c.r)) < 4 && std::abs(p[1] - to_byte(c.g)) < 4 &&
                         std::abs(p[2] - to_byte(c.b)) < 4
                     ? 1
                     : 0;
      }
      best_row_count = std::max(best_row_count, count);
    }
    EXPECT_GT(best_row_count, 300) << "robot " << id << "'s 16 m path spans most of the width";
  }
  // A real decoder agrees the file is a PNG of that size.
  const ProcessResult ffprobe = run_process({"ffprobe", "-v", "error", "-show_entries",
                                   "stream=codec_name,width,height", "-of", "csv=p=0",
                                   path("paths.png")},
                                  dir_);
  EXPECT_EQ(ffprobe.exit_code, 0) << ffprobe.err;
  EXPECT_THAT(ffprobe.out, HasSubstr("png,800,600"));
}

// FLEET_WORLD carries only what moves and FLEET_SCENE the statics: the renderer
// draws the same picture as from a log whose every frame held everything.
TEST_F(RenderToolTest, StaticsFromTheSceneMessageDrawTheSamePicture) {
  const std::vector<test::RawEvent> full = test::synthetic_run(60, 2);
  std::vector<test::RawEvent> split;
  bool scene_written = false;
  for (const test::RawEvent& event : full) {
    if (event.channel != "FLEET_WORLD") {
      split.push_back(event);
      continue;
    }
    fleet::world_state_t world;
    ASSERT_GT(world.decode(event.data.data(), 0, static_cast<int>(event.data.size())), 0);
    fleet::scene_t scene{};
    std::vector<fleet::body_t> moving;
    for (const fleet::body_t& body : world.bodies) {
      (body.kind == fleet::body_t::KIND_STATIC ? scene.statics : moving).push_back(body);
    }
    if (!scene_written) {
      scene.run_id = world.run_id;
      scene.scenario = world.scenario;
      scene.num_statics = static_cast<int32_t>(scene.statics.size());
      split.push_back(test::encode_event("FLEET_SCENE", scene, event.timestamp_us - 1));
      scene_written = true;
    }
    world.bodies = moving;
    world.num_bodies = static_cast<int32_t>(moving.size());
    split.push_back(test::encode_event("FLEET_WORLD", world, event.timestamp_us));
  }
  test::write_log(path("full.lcmlog"), full);
  test::write_log(path("split.lcmlog"), split);
  ASSERT_EQ(render({path("full.lcmlog"), "--paths", path("full.png"), "--size", "400x300"}).exit_code, 0);
  const ProcessResult run = render({path("split.lcmlog"), "--paths", path("split.png"), "--size", "400x300"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Image a = read_png(path("full.png"));
  const Image b = read_png(path("split.png"));
  ASSERT_EQ(a.rgb.size(), b.rgb.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) differ += a.rgb[i] != b.rgb[i];
  EXPECT_EQ(differ, 0u) << "the statics of FLEET_SCENE are drawn as if every frame held them";
  if (differ != 0) {
    fs::copy_file(path("full.png"), std::string(FLEET_BINARY_DIR) + "/full.png", fs::copy_options::overwrite_existing);
    fs::copy_file(path("split.png"), std::string(FLEET_BINARY_DIR) + "/split.png", fs::copy_options::overwrite_existing);
  }
}

// --diff draws the other run's robots as ghosts: against a copy of the run with
// its robots shifted, the frame shows them where the plain frame has none.
TEST_F(RenderToolTest, DiffDrawsTheOtherRunsRobotsAsGhosts) {
  std::vector<test::RawEvent> shifted;
  for (const test::RawEvent& event : test::synthetic_run(30, 2)) {
    if (event.channel != "FLEET_WORLD") {
      shifted.push_back(event);
      continue;
    }
    fleet::world_state_t world;
    ASSERT_GT(world.decode(event.data.data(), 0, static_cast<int>(event.data.size())), 0);
    for (fleet::body_t& body : world.bodies) {
      if (body.kind == fleet::body_t::KIND_ROBOT) body.y_m += 2.5f;
    }
    shifted.push_back(test::encode_event("FLEET_WORLD", world, event.timestamp_us));
  }
  test::write_log(path("other.lcmlog"), shifted);
  const std::string log = write_synthetic("run.lcmlog", 30);
  auto frame_of = [&](const std::string& dir, std::vector<std::string> extra) {
    std::vector<std::string> args = {log, "--frames", path(dir), "--fps", "2", "--size", "320x240"};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult run = render(args);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return read_png(path(dir) + "/frame_000000.png");
  };
  const Image plain = frame_of("plain", {});
  const Image ghosts = frame_of("ghosts", {"--diff", path("other.lcmlog")});
  size_t changed = 0;
  for (size_t i = 0; i < plain.rgb.size(); ++i) changed += plain.rgb[i] != ghosts.rgb[i];
  EXPECT_GT(changed, 100u) << "the shifted run's robots appear as ghosts";
  const ProcessResult missing = render({log, "--paths", path("p.png"), "--diff", path("nope.lcmlog")});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.err, HasSubstr("nope.lcmlog"));
}

TEST_F(RenderToolTest, OurPngReaderReadsFfmpegsPngs) {
  const std::string log = write_synthetic("run.lcmlog", 10);
  ASSERT_EQ(render({log, "--frames", path("frames"), "--size", "160x120"}).exit_code, 0);
  const Image ours = read_png(path("frames/frame_000000.png"));
  // ffmpeg re-encodes with its own filter choices (paeth etc.): pixels must survive.
  const ProcessResult run = run_process({"ffmpeg", "-v", "error", "-y", "-i", path("frames/frame_000000.png"),
                               "-pred", "mixed", path("theirs.png")},
                              dir_);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Image theirs = read_png(path("theirs.png"));
  EXPECT_EQ(theirs.rgb, ours.rgb);
}

TEST_F(RenderToolTest, AllThreeViewsRenderAndDiffer) {
  const std::string log = write_synthetic("run.lcmlog", 30);
  std::vector<std::vector<uint8_t>> middles;
  for (const char* view : {"top", "chase", "orbit"}) {
    const std::string dir = path(std::string("frames-") + view);
    const ProcessResult run = render({log, "--frames", dir, "--size", "320x180", "--view", view});
    ASSERT_EQ(run.exit_code, 0) << view << ": " << run.err;
    int pngs = 0;
    for (const auto& entry : fs::directory_iterator(dir)) pngs += entry.path().extension() == ".png";
    EXPECT_EQ(pngs, 15) << view;
    const Image middle = read_png(dir + "/frame_000007.png");
    int distinct = 0;
    for (size_t i = 3; i < middle.rgb.size(); i += 3) distinct += middle.rgb[i] != middle.rgb[0];
    EXPECT_GT(distinct, 1000) << view << " is not a blank frame";
    middles.push_back(middle.rgb);
  }
  EXPECT_NE(middles[0], middles[1]);
  EXPECT_NE(middles[1], middles[2]);
}

TEST_F(RenderToolTest, ATruncatedLogRendersItsGoodPrefixAndSaysSo) {
  const std::string log = write_synthetic("full.lcmlog", 60);
  auto bytes = test::read_bytes(log);
  // Keep about two thirds, cutting inside an event.
  bytes.resize(bytes.size() * 2 / 3 + 7);
  test::write_bytes(path("cut.lcmlog"), bytes);
  const ProcessResult run = render({path("cut.lcmlog"), "--out", path("cut.mp4"), "--size", "320x240"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(count_lines(run.err), 1) << run.err;
  EXPECT_THAT(run.err, HasSubstr("cut at offset"));
  const auto stream = probe(path("cut.mp4"));
  const int frames = std::stoi(stream.value("nb_read_frames", "0"));
  EXPECT_GE(frames, 18);
  EXPECT_LE(frames, 21) << "about two thirds of 30";
}

TEST_F(RenderToolTest, GarbageInTheMiddleIsSkippedAndReported) {
  auto events = test::synthetic_run(60, 2);
  test::write_log(path("a.lcmlog"), {events.begin(), events.begin() + 60});
  test::write_log(path("b.lcmlog"), {events.begin() + 60, events.end()});
  auto bytes = test::read_bytes(path("a.lcmlog"));
  bytes.insert(bytes.end(), 100, 0xab);
  const auto tail = test::read_bytes(path("b.lcmlog"));
  bytes.insert(bytes.end(), tail.begin(), tail.end());
  test::write_bytes(path("garbage.lcmlog"), bytes);
  const ProcessResult run = render({path("garbage.lcmlog"), "--paths", path("p.png")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("fleet-render: rendered what could be read"));
  EXPECT_THAT(run.err, HasSubstr("unreadable bytes"));
  EXPECT_TRUE(fs::exists(path("p.png")));
}

TEST_F(RenderToolTest, ALogWithoutWorldFramesIsAClearError) {
  auto events = test::synthetic_run(10, 2);
  events.erase(std::remove_if(events.begin(), events.end(),
                              [](const test::RawEvent& e) { return e.channel == "FLEET_WORLD"; }),
               events.end());
  test::write_log(path("noworld.lcmlog"), events);
  const ProcessResult run = render({path("noworld.lcmlog"), "--out", path("x.mp4")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(count_lines(run.err), 1) << run.err;
  EXPECT_THAT(run.err, HasSubstr("has no FLEET_WORLD frames"));
  EXPECT_FALSE(fs::exists(path("x.mp4")));
}

TEST_F(RenderToolTest, EmptyAndMissingLogsAreClearErrors) {
  test::write_bytes(path("empty.lcmlog"), {});
  ProcessResult run = render({path("empty.lcmlog")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("is empty"));
  EXPECT_EQ(count_lines(run.err), 1);
  run = render({path("missing.lcmlog")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "fleet-render: cannot open log '" + path("missing.lcmlog") +
                         "': No such file or directory\n");
}

TEST_F(RenderToolTest, BadFlagsExitTwoWithOneLine) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--view", "side", "log"}, {"log", "--fps"}, {"log", "--wat"},
        {}}) {
    const ProcessResult run = render(args);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(count_lines(run.err), 1) << run.err;
    EXPECT_THAT(run.err, HasSubstr("fleet-render: "));
  }
  const ProcessResult help = render({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("--view"));
}

TEST_F(RenderToolTest, ChasingARobotThatIsNotThereIsAnError) {
  const std::string log = write_synthetic("run.lcmlog", 10);
  const ProcessResult run = render({log, "--view", "chase", "--robot", "7", "--out", path("c.mp4")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("--robot 7 is not in log"));
  EXPECT_THAT(run.err, HasSubstr("robots: 0, 1"));
}

TEST_F(RenderToolTest, AnUnwritableOutputFailsCleanly) {
  const std::string log = write_synthetic("run.lcmlog", 10);
  const ProcessResult run = render({log, "--out", "/nonexistent-dir/v.mp4", "--size", "160x120"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err, "fleet-render: cannot write video '/nonexistent-dir/v.mp4': No such file or directory\n");
}

}  // namespace
}  // namespace fleet::render
