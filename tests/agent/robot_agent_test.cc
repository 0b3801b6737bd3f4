// RobotAgent's WELCOME: the parameters the controller is made with.
#include "agent/robot_agent.h"

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <string>

namespace fleet::agent {
namespace {

fleet::run_control_t welcome_for(int robot_id) {
  fleet::run_control_t msg{};
  msg.kind = fleet::run_control_t::WELCOME;
  msg.robot_id = robot_id;
  msg.physics = {10.0, 6.67, 1.0, 1.0, 1.41421, 1.0 / 60.0};
  msg.controller = "fleet";
  msg.num_params = 0;
  return msg;
}

// Makes the named controller and keeps the parameters it was made with.
ControllerFactory recording(ControllerParams& made_with) {
  return [&made_with](const std::string& name, const ControllerParams& params) {
    made_with = params;
    return make_controller(name, params);
  };
}

TEST(AgentRobotAgentTest, EachRobotDrawsFromAKnotStreamOfItsOwn) {
  ControllerParams three;
  RobotAgent agent3(3, std::nullopt, {}, recording(three));
  agent3.welcome(welcome_for(3));
  ControllerParams five;
  RobotAgent agent5(5, std::nullopt, {}, recording(five));
  agent5.welcome(welcome_for(5));
  EXPECT_EQ(three.knot_seed, 3.0);
  EXPECT_EQ(five.knot_seed, 5.0);
}

TEST(AgentRobotAgentTest, AKnotSeedGivenOverridesTheRobotId) {
  ControllerParams made_with;
  RobotAgent from_cli(3, std::nullopt, {{"knot_seed", 42.0}}, recording(made_with));
  from_cli.welcome(welcome_for(3));
  EXPECT_EQ(made_with.knot_seed, 42.0);
  fleet::run_control_t msg = welcome_for(3);
  msg.num_params = 1;
  msg.param_names = {"knot_seed"};
  msg.param_values = {7.0};
  RobotAgent from_scenario(3, std::nullopt, {}, recording(made_with));
  from_scenario.welcome(msg);
  EXPECT_EQ(made_with.knot_seed, 7.0);
}

}  // namespace
}  // namespace fleet::agent
