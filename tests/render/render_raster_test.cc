// PNG round trip, software raster, font, overlay and the path picture.
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tools/render/font.h"
#include "tools/render/image.h"
#include "tools/render/overlay.h"
#include "tools/render/palette.h"
#include "tools/render/path_picture.h"
#include "tools/render/png.h"

namespace fleet::render {
namespace {

bool has_color(const Image& image, int x, int y, const Rgb& color, int tolerance = 3) {
  const uint8_t* p = image.pixel(x, y);
  return std::abs(p[0] - to_byte(color.r)) <= tolerance &&
         std::abs(p[1] - to_byte(color.g)) <= tolerance &&
         std::abs(p[2] - to_byte(color.b)) <= tolerance;
}

int count_color(const Image& image, const Rgb& color) {
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) count += has_color(image, x, y, color) ? 1 : 0;
  }
  return count;
}

TEST(RenderPngTest, RoundTripKeepsEveryPixel) {
  std::mt19937_64 random(42);
  Image image(37, 19);  // odd sizes catch stride mistakes
  for (uint8_t& byte : image.rgb) byte = static_cast<uint8_t>(random());
  for (int level : {1, 6, 9}) {
    const Image back = decode_png(encode_png(image, level));
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 19);
    EXPECT_EQ(back.rgb, image.rgb) << "level " << level;
  }
}

TEST(RenderPngTest, FlatImagesCompressWell) {
  const Image image(640, 480, {0.2f, 0.4f, 0.6f});
  EXPECT_LT(encode_png(image).size(), 10000u);
}

TEST(RenderPngTest, CorruptDataIsRejectedWithAReason) {
  const Image image(8, 8, {1, 0, 0});
  std::vector<uint8_t> png = encode_png(image);
  EXPECT_THROW(decode_png({}), std::runtime_error);
  std::vector<uint8_t> flipped = png;
  flipped[40] ^= 0xff;  // inside IDAT
  try {
    decode_png(flipped);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("CRC"), std::string::npos) << error.what();
  }
  std::vector<uint8_t> cut(png.begin(), png.begin() + static_cast<long>(png.size() / 2));
  EXPECT_THROW(decode_png(cut), std::runtime_error);
  EXPECT_THROW(read_png("/nonexistent/x.png"), std::runtime_error);
  EXPECT_THROW(write_png("/nonexistent/x.png", image), std::runtime_error);
}

TEST(RenderRasterTest, PolygonsLinesAndCirclesCoverWhatTheyShould) {
  Image image(100, 100, {1, 1, 1});
  const Rgb red{1, 0, 0};
  fill_polygon(image, {{10, 10}, {30, 10}, {30, 30}, {10, 30}}, red);
  EXPECT_TRUE(has_color(image, 20, 20, red));
  EXPECT_FALSE(has_color(image, 35, 20, red));
  EXPECT_NEAR(count_color(image, red), 400, 40);

  const Rgb blue{0, 0, 1};
  draw_line(image, {50, 50}, {90, 50}, 3.0f, blue);
  EXPECT_TRUE(has_color(image, 70, 50, blue));
  EXPECT_FALSE(has_color(image, 70, 55, blue));

  const Rgb green{0, 1, 0};
  fill_circle(image, {50, 80}, 8.0f, green);
  EXPECT_TRUE(has_color(image, 50, 80, green));
  EXPECT_FALSE(has_color(image, 50, 90, green));

  fill_rect(image, -10, -10, 500, 2, blue);  // clipped, no crash
  EXPECT_TRUE(has_color(image, 99, 1, blue));
  EXPECT_THROW(Image(0, 10), std::invalid_argument);
}

TEST(RenderRasterTest, TextDrawsGlyphsOfTheExpectedWidth) {
  Image image(200, 40, {0, 0, 0});
  const Rgb white{1, 1, 1};
  draw_text(image, 2, 2, "T 1.50 S", white, 2);
  EXPECT_EQ(text_width("T 1.50 S", 2), (8 * 6 - 1) * 2);
  EXPECT_GT(count_color(image, white), 60);
  // 'T' has a full top bar: its top row is lit across the glyph.
  for (int x = 2; x < 12; ++x) EXPECT_TRUE(has_color(image, x, 2, white)) << x;
  Image lower(60, 20), upper(60, 20);
  draw_text(lower, 0, 0, "tick", white);
  draw_text(upper, 0, 0, "TICK", white);
  EXPECT_EQ(lower.rgb, upper.rgb) << "lower case draws as upper case";
}

TEST(RenderRasterTest, EveryPrintableCharacterHasAGlyphOfItsOwn) {
  // ASCII 32..126, lower case excepted (drawn as upper case): no two draw alike, and only '?'
  // itself draws as '?'.
  const Rgb white{1, 1, 1};
  std::vector<std::pair<char, std::vector<uint8_t>>> drawn;
  for (int code = 32; code <= 126; ++code) {
    if (code >= 'a' && code <= 'z') continue;
    Image image(8, 8, {0, 0, 0});
    draw_text(image, 0, 0, std::string(1, static_cast<char>(code)), white);
    for (const auto& [other, pixels] : drawn) {
      EXPECT_NE(pixels, image.rgb) << "'" << static_cast<char>(code) << "' draws like '" << other
                                   << "'";
    }
    drawn.emplace_back(static_cast<char>(code), image.rgb);
  }
}

TEST(RenderRasterTest, OverlayNamesBehaviorsAndDrawsInTheCorner) {
  EXPECT_EQ(behavior_name(0), "GOAL");
  EXPECT_EQ(behavior_name(2), "BACKWARD");
  EXPECT_EQ(behavior_name(42), "?");
  EXPECT_EQ(status_name(RobotStatus::kReached), "REACHED");
  Frame frame;
  frame.tick = 120;
  frame.sim_time_s = 2.0;
  frame.robots.resize(20);
  for (int i = 0; i < 20; ++i) frame.robots[static_cast<size_t>(i)].id = i;
  Image image(640, 360, {0.5f, 0.5f, 0.5f});
  const Image before = image;
  draw_overlay(image, frame, "TOP");
  EXPECT_NE(image.rgb, before.rgb);
  EXPECT_TRUE(has_color(image, 639, 359, {0.5f, 0.5f, 0.5f})) << "the far corner stays clear";
}

TEST(RenderColorTest, RobotsGetDistinctColoursAndAvoidingIsRed) {
  for (int a = 0; a < 16; ++a) {
    for (int b = a + 1; b < 16; ++b) {
      const Rgb ca = robot_color(a), cb = robot_color(b);
      const float d = std::abs(ca.r - cb.r) + std::abs(ca.g - cb.g) + std::abs(ca.b - cb.b);
      EXPECT_GT(d, 0.05f) << a << " vs " << b;
    }
  }
  EXPECT_FALSE(is_avoiding(0));
  EXPECT_FALSE(is_avoiding(5));
  for (int8_t behavior = 1; behavior <= 4; ++behavior) EXPECT_TRUE(is_avoiding(behavior));
  const Rgb avoiding = body_color(0, 2);
  EXPECT_GT(avoiding.r, avoiding.g + 0.3f);
  EXPECT_GT(avoiding.r, avoiding.b + 0.3f);
}

PathScene two_robot_scene() {
  Frame frame;
  frame.scenario = "test";
  frame.arena_x_m = 20;
  frame.arena_y_m = 10;
  Body box;
  box.kind = BodyKind::kStatic;
  box.center_m = {0, 0, 0.5f};
  box.half_extents_m = {1, 1, 0.5f};
  frame.bodies.push_back(box);
  PathRecorder recorder;
  for (int tick = 0; tick <= 100; ++tick) {
    frame.sim_time_s = tick * 0.1;
    frame.robots.clear();
    for (int id = 0; id < 2; ++id) {
      Robot robot;
      robot.id = id;
      robot.goal_m = {8, id == 0 ? -3.0f : 3.0f};
      robot.has_body = true;
      robot.body.center_m = {-8.0f + 0.16f * tick, robot.goal_m.y(), 0.5f};
      robot.status = tick == 100 ? RobotStatus::kReached : RobotStatus::kRunning;
      frame.robots.push_back(robot);
    }
    frame.at_fault_robots.clear();
    if (tick == 60) frame.at_fault_robots.push_back(1);  // robot 1 causes a contact at x = 1.6
    recorder.add(frame);
  }
  return recorder.scene();
}

TEST(RenderPathPictureTest, RecorderKeepsStartsGoalsAndBoxes) {
  const PathScene scene = two_robot_scene();
  ASSERT_EQ(scene.robots.size(), 2u);
  EXPECT_EQ(scene.static_boxes.size(), 1u);
  EXPECT_NEAR(scene.duration_s, 10.0, 1e-9);
  EXPECT_NEAR(scene.robots[0].points_m.front().x(), -8.0f, 1e-5f);
  EXPECT_NEAR(scene.robots[0].points_m.back().x(), 8.0f, 1e-4f);
  EXPECT_EQ(scene.robots[1].final_status, RobotStatus::kReached);
}

TEST(RenderPathPictureTest, AnAtFaultContactIsCrossedWhereTheRobotWas) {
  const PathScene scene = two_robot_scene();
  EXPECT_TRUE(scene.robots[0].at_fault_contacts_m.empty());
  ASSERT_EQ(scene.robots[1].at_fault_contacts_m.size(), 1u);
  EXPECT_NEAR(scene.robots[1].at_fault_contacts_m[0].x(), 1.6f, 1e-4f);
  EXPECT_NEAR(scene.robots[1].at_fault_contacts_m[0].y(), 3.0f, 1e-4f);
  const Image image = draw_paths(scene, 800, 500);
  const PixelMap map = fit_scene(scene, 800, 500);
  const Eigen::Vector2f at = map.to_pixel({1.6f, 3.0f});
  EXPECT_TRUE(has_color(image, static_cast<int>(at.x()), static_cast<int>(at.y()), kContactColor));
  const Eigen::Vector2f clean = map.to_pixel({1.6f, -3.0f});  // robot 0 passed there without one
  EXPECT_FALSE(has_color(image, static_cast<int>(clean.x()), static_cast<int>(clean.y()), kContactColor));
}

TEST(RenderPathPictureTest, PathsAreDrawnInTheRobotsColourOverTheBoxes) {
  const PathScene scene = two_robot_scene();
  const Image image = draw_paths(scene, 800, 500);
  const PixelMap map = fit_scene(scene, 800, 500);
  for (int id = 0; id < 2; ++id) {
    const float y = id == 0 ? -3.0f : 3.0f;
    for (float x : {-4.0f, 0.0f, 4.0f}) {
      const Eigen::Vector2f p = map.to_pixel({x, y});
      EXPECT_TRUE(has_color(image, static_cast<int>(p.x()), static_cast<int>(p.y()), robot_color(id)))
          << "robot " << id << " at x " << x;
    }
  }
  const Eigen::Vector2f box = map.to_pixel({0, 0});
  EXPECT_TRUE(has_color(image, static_cast<int>(box.x()), static_cast<int>(box.y()),
                        {0.35f, 0.35f, 0.38f}));
  const Eigen::Vector2f corner = map.to_pixel({-10, -5});
  EXPECT_GE(corner.x(), 0.0f);
  EXPECT_LE(corner.y(), 500.0f);
}

}  // namespace
}  // namespace fleet::render
