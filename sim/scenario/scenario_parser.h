// Scenario files (docs/scenarios.md): YAML text -> a validated Scenario with
// every generator expanded. Errors are ScenarioError, one line naming file,
// line and field: "scenarios/bad.yaml:12: robots[1].goal_m: goal (3, 4) lies inside static box 7".
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.h"
#include "sim/scenario/scenario_error.h"

namespace fleet::sim {

// Caps on what one scenario may hold (after generators are expanded).
inline constexpr int kMaxBoxes = 100000;
inline constexpr int kMaxRobots = 10000;
inline constexpr int kMaxMovingObstacles = 10000;

// Pure: parses YAML text, validates, expands generators with the scenario
// seed (or `seed_override`, as if the file had that seed). `source` names the
// text in errors.
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);
Scenario parse_scenario(const std::string& yaml_text, const std::string& source,
                        std::optional<uint64_t> seed_override);

// Reads the file (the only I/O), then parse_scenario. A missing or unreadable
// file is a ScenarioError naming it.
Scenario load_scenario_file(const std::string& path);
Scenario load_scenario_file(const std::string& path, std::optional<uint64_t> seed_override);

// A built-in name ("u_shape": <scenarios_dir>/u_shape.yaml) or a path to an
// existing file -> that file's path. Anything else is a ScenarioError listing
// the built-in names.
std::string resolve_scenario_path(const std::string& name_or_path,
                                  const std::string& scenarios_dir);
// The built-in scenario names: the *.yaml files of `scenarios_dir`, sorted.
std::vector<std::string> builtin_scenario_names(const std::string& scenarios_dir);

// --agents N. Fewer robots than the scenario has: the first N. More: extra
// robots on rings (ellipses) around the arena centre, goals mirrored through the centre
// (the rule is in docs/scenarios.md); a ScenarioError when they do not fit.
void resize_fleet(Scenario& scenario, int robot_count);

}  // namespace fleet::sim
