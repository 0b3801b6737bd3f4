// Frame selection by sim time, trails, and world_state_t -> Frame.
#include <stdexcept>

#include <gtest/gtest.h>

#include <fleet/world_state_t.hpp>

#include "tests/render/test_log.h"
#include "tools/render/frame_decode.h"
#include "tools/render/frame_selection.h"
#include "tools/render/trail.h"

namespace fleet::render {
namespace {

std::vector<double> ticks_60hz(int count, int first_tick = 0) {
  std::vector<double> times;
  for (int i = 0; i < count; ++i) times.push_back((first_tick + i) * (1.0 / 60.0));
  return times;
}

TEST(RenderFrameSelectionTest, ThirtyFpsOfASixtyHertzWorldTakesEverySecondFrame) {
  const auto chosen = select_frames(ticks_60hz(60), 30.0, 1.0);
  ASSERT_EQ(chosen.size(), 30u);
  for (size_t k = 0; k < chosen.size(); ++k) EXPECT_EQ(chosen[k], static_cast<int64_t>(2 * k));
}

TEST(RenderFrameSelectionTest, SpeedTwoPlaysTwiceAsFast) {
  const auto chosen = select_frames(ticks_60hz(60), 30.0, 2.0);
  ASSERT_EQ(chosen.size(), 15u);
  for (size_t k = 0; k < chosen.size(); ++k) EXPECT_EQ(chosen[k], static_cast<int64_t>(4 * k));
  const auto same_rate = select_frames(ticks_60hz(60), 60.0, 2.0);
  ASSERT_EQ(same_rate.size(), 30u) << "60 fps at 2x: every 2nd world frame";
  EXPECT_EQ(same_rate[1], 2);
}

TEST(RenderFrameSelectionTest, MatchingRatesTakeEveryFrameAndStartTimeDoesNotMatter) {
  const auto chosen = select_frames(ticks_60hz(60, 1000), 60.0, 1.0);
  ASSERT_EQ(chosen.size(), 60u);
  for (size_t k = 0; k < chosen.size(); ++k) EXPECT_EQ(chosen[k], static_cast<int64_t>(k));
}

TEST(RenderFrameSelectionTest, AFasterVideoHoldsWorldFrames) {
  const auto chosen = select_frames(ticks_60hz(10), 120.0, 1.0);
  ASSERT_EQ(chosen.size(), 19u);  // 9/60 s at 1/120 s steps, both ends included
  EXPECT_EQ(chosen[0], 0);
  EXPECT_EQ(chosen[1], 0);
  EXPECT_EQ(chosen[2], 1);
  EXPECT_EQ(chosen.back(), 9);
}

TEST(RenderFrameSelectionTest, GapsInTheLogHoldTheLastFrame) {
  std::vector<double> times = {0.0, 0.1, 1.0};
  const auto chosen = select_frames(times, 10.0, 1.0);
  ASSERT_EQ(chosen.size(), 11u);
  EXPECT_EQ(chosen[1], 1);
  EXPECT_EQ(chosen[9], 1);
  EXPECT_EQ(chosen[10], 2);
}

TEST(RenderFrameSelectionTest, FramesSteppingBackInTimeAreNeverChosen) {
  std::vector<double> times = {0.0, 0.1, 0.2, 0.05, 0.3, 0.4};
  const auto chosen = select_frames(times, 10.0, 1.0);
  ASSERT_EQ(chosen.size(), 5u);
  for (int64_t index : chosen) EXPECT_NE(index, 3);
  EXPECT_EQ(chosen.back(), 5);
}

TEST(RenderFrameSelectionTest, EmptyAndBadInput) {
  EXPECT_TRUE(select_frames({}, 30.0, 1.0).empty());
  EXPECT_EQ(select_frames({5.0}, 30.0, 1.0).size(), 1u);
  EXPECT_THROW(select_frames({0.0}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(select_frames({0.0}, 30.0, -1.0), std::invalid_argument);
  EXPECT_THROW(select_frames({0.0}, std::nan(""), 1.0), std::invalid_argument);
}

TEST(RenderTrailTest, KeepsTheNewestPointsInOrder) {
  Trail trail(4, 0.0f);
  for (int i = 0; i < 6; ++i) trail.push(static_cast<float>(i), 0.0f, i);
  ASSERT_EQ(trail.size(), 4u);
  EXPECT_EQ(trail.at(0).x_m, 2.0f);
  EXPECT_EQ(trail.at(3).x_m, 5.0f);
  EXPECT_THROW(trail.at(4), std::out_of_range);
  trail.clear();
  EXPECT_EQ(trail.size(), 0u);
}

TEST(RenderTrailTest, DropsPointsCloserThanTheSpacing) {
  Trail trail(10, 0.5f);
  trail.push(0.0f, 0.0f, 0.0);
  trail.push(0.1f, 0.1f, 1.0);  // standing nearly still
  trail.push(0.6f, 0.0f, 2.0);
  ASSERT_EQ(trail.size(), 2u);
  EXPECT_EQ(trail.at(1).time_s, 2.0);
}

TEST(RenderTrailTest, AlphaFadesWithAge) {
  EXPECT_FLOAT_EQ(trail_alpha(0.0, 10.0), 1.0f);
  EXPECT_FLOAT_EQ(trail_alpha(5.0, 10.0), 0.5f);
  EXPECT_FLOAT_EQ(trail_alpha(20.0, 10.0), 0.0f);
  EXPECT_FLOAT_EQ(trail_alpha(-1.0, 10.0), 1.0f);
  EXPECT_FLOAT_EQ(trail_alpha(3.0, 0.0), 1.0f) << "no fading";
  TrailSet set(8, 0.0f);
  set.push(3, 1, 1, 0);
  set.push(1, 2, 2, 0);
  set.push(3, 2, 2, 1);
  ASSERT_EQ(set.trails().size(), 2u);
  EXPECT_EQ(set.trails().at(3).size(), 2u);
}

TEST(RenderFrameDecodeTest, SplitsBodiesAndAttachesRobotsById) {
  fleet::world_state_t message = test::synthetic_frame(30, 3);
  std::swap(message.robots[0], message.robots[2]);  // order in the message must not matter
  message.robots[1].active_rays_mask = 0b101;
  const Frame frame = to_frame(message);
  EXPECT_EQ(frame.tick, 30);
  EXPECT_DOUBLE_EQ(frame.sim_time_s, 0.5);
  EXPECT_EQ(frame.scenario, "synthetic");
  EXPECT_EQ(frame.bodies.size(), 8u) << "7 static + 1 moving; robots are apart";
  ASSERT_EQ(frame.robots.size(), 3u);
  for (int id = 0; id < 3; ++id) {
    const Robot& robot = frame.robots[static_cast<size_t>(id)];
    EXPECT_EQ(robot.id, id);
    ASSERT_TRUE(robot.has_body);
    EXPECT_EQ(robot.body.kind, BodyKind::kRobot);
    EXPECT_FLOAT_EQ(robot.body.center_m.y(), robot.goal_m.y());
    EXPECT_EQ(robot.rays.size(), 7u);
  }
  EXPECT_TRUE(frame.robots[1].rays[0].active);
  EXPECT_FALSE(frame.robots[1].rays[1].active);
  EXPECT_TRUE(frame.robots[1].rays[2].active);
}

TEST(RenderFrameDecodeTest, ARobotWithoutABodyIsKeptButMarked) {
  fleet::world_state_t message = test::synthetic_frame(0, 2);
  message.bodies.pop_back();  // robot 1's body
  message.num_bodies = static_cast<int32_t>(message.bodies.size());
  const Frame frame = to_frame(message);
  ASSERT_EQ(frame.robots.size(), 2u);
  EXPECT_TRUE(frame.robots[0].has_body);
  EXPECT_FALSE(frame.robots[1].has_body);
}

TEST(RenderFrameDecodeTest, InconsistentMessagesThrowWithTheTick) {
  fleet::world_state_t message = test::synthetic_frame(7, 1);
  message.num_bodies += 1;
  try {
    to_frame(message);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("tick 7"), std::string::npos) << error.what();
  }
  message = test::synthetic_frame(7, 1);
  message.bodies[0].kind = 9;
  EXPECT_THROW(to_frame(message), std::runtime_error);
}

}  // namespace
}  // namespace fleet::render
