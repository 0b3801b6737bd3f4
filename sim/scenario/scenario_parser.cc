#include "sim/scenario/scenario_parser.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "sim/scenario/default_sensors.h"
#include "sim/scenario/generators.h"
#include "sim/scenario/layout_check.h"
#include "sim/scenario/pedestrian_groups.h"
#include "sim/scenario/reachability.h"
#include "sim/scenario/seeded_random.h"
#include "sim/scenario/static_clearance.h"
#include "sim/scenario/text_format.h"
#include "sim/scenario/yaml_fields.h"

namespace fleet::sim {
namespace {

constexpr size_t kMaxGenerators = 1000;
constexpr size_t kMaxRays = 64;
constexpr size_t kMaxWaypoints = 10000;
constexpr size_t kMaxControllerParams = 256;
constexpr int64_t kMaxGroupSize = 20;
constexpr double kMaxArenaSize_m = 1e6;
constexpr double kMaxTime_s = 1e7;
// Salts that keep generator, moving obstacle and crowd streams apart when no
// `seed` key is given.
constexpr uint64_t kGeneratorSalt = 1ULL << 32;
constexpr uint64_t kMovingSalt = 2ULL << 32;
constexpr uint64_t kStartJitterSalt = 3ULL << 32;  // + the robot's index
constexpr double kMaxStartJitter_m = 100.0;
// Draws of the random static generators before a blocked layout is an error
// (docs/scenarios.md "Seeds").
constexpr int kMaxLayoutDraws = 64;

bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

std::string stem_of(const std::string& source) {
  const size_t slash = source.find_last_of('/');
  std::string name = slash == std::string::npos ? source : source.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name = name.substr(0, dot);
  return name.empty() ? "scenario" : name;
}

// Where an expanded box or moving obstacle came from, for error messages.
struct Origin {
  std::string path;
  int line{0};
};

struct RobotLines {
  Field start;
  Field goal;
};

class Parser {
 public:
  // `draw` 0 is the file's own layout; draw k > 0 reseeds every random
  // static generator with derive_seed(its seed, k).
  Parser(const FieldReader& reader, std::optional<uint64_t> seed_override, int draw)
      : reader_(reader), seed_override_(seed_override), draw_(draw) {}

  Scenario run(const Field& root);
  // Whether a redraw could change the static boxes.
  bool has_random_static_boxes() const { return random_static_; }
  [[noreturn]] void fail_unreachable(const UnreachableGoal& blocked, int draws) const;

 private:
  void parse_arena(const Field& field);
  void parse_robot_body(const Field& field);
  void parse_sensors(const Field& field);
  void parse_neighbours(const Field& field);
  void parse_stepping(const Field& field);
  void parse_robots(const Field& field);
  RobotSpec parse_robot(const Field& field);
  void parse_boxes(const Field& field);
  void parse_generators(const Field& field);
  void parse_generator(const Field& field, size_t index);
  std::vector<BoxSpec> parse_rooms(const Field& field, uint64_t salt);
  void parse_moving_list(const Field& field);
  void parse_pedestrians(const Field& field);
  // `motion: path | social_force` of a single moving obstacle.
  bool parse_motion(const MapFields& map) const;
  void parse_moving(const Field& field, size_t index);
  // `group: {size, spacing_m}`: the members of `entry`'s group (pedestrian_groups.h), checked.
  std::vector<MovingObstacleSpec> parse_group(const MovingObstacleSpec& entry, const Field& field);
  Region2 parse_region(const Field& field) const;
  // The value of `key` in a mapping, before its keys are checked (they depend on it).
  Field peek(const Field& field, const std::string& key) const;
  void parse_faults(const Field& field);
  uint64_t stream_seed(const MapFields& map, uint64_t default_salt) const;
  // stream_seed for a random static generator: changes with the draw.
  uint64_t static_seed(const MapFields& map, uint64_t default_salt);
  KeepOut keep_out(const MapFields& map) const;
  void add_boxes(const std::vector<BoxSpec>& boxes, const Field& origin);
  void add_moving(const std::vector<MovingObstacleSpec>& moving, const Field& origin);
  void check_inside_arena(const Field& field, const Eigen::Vector2d& p_m) const;
  // Static-aware paths: every leg keeps the footprint clear of the static boxes.
  void check_path_clear(const MovingObstacleSpec& spec, const std::vector<Field>& point_fields);
  void check_start_clear(const MovingObstacleSpec& spec, const Field& at, const Eigen::Vector2d& start_m);
  const StaticClearance& static_clearance();
  void check_layout();
  std::string box_origin(int index) const;

  const FieldReader& reader_;
  std::optional<uint64_t> seed_override_;
  int draw_{0};
  bool random_static_{false};
  Scenario scenario_;
  std::vector<RobotLines> robot_lines_;
  std::vector<Origin> origins_;
  std::vector<int> box_origin_;     // index into origins_, per box
  std::vector<int> moving_origin_;  // index into origins_, per moving obstacle
  std::optional<StaticClearance> clearance_;  // built on first use, once every box is known
  size_t clearance_boxes_{0};
};

// `faults:` a list of fault specs, as `--fault` takes them (fault_spec.h).
void Parser::parse_faults(const Field& field) {
  for (const Field& item : reader_.sequence(field, 10000, "faults")) {
    try {
      scenario_.faults.push_back(parse_fault_spec(reader_.text(item)));
      check_faults_for_run(scenario_.faults, static_cast<int>(scenario_.robots.size()));
    } catch (const std::invalid_argument& error) {
      reader_.fail(item, error.what());
    }
  }
}

Scenario Parser::run(const Field& root) {
  const MapFields top(reader_, root,
                      {"name", "description", "seed", "arena", "boxes", "generators", "moving",
                       "pedestrians", "robots", "sensors", "robot", "stepping", "goal_radius_m",
                       "start_jitter_m", "faults"});
  scenario_.name = stem_of(reader_.source());
  if (auto f = top.get("name")) {
    scenario_.name = reader_.text(*f);
    if (!is_identifier(scenario_.name)) reader_.fail(*f, "use letters, digits, '_', '-' or '.'");
  }
  if (auto f = top.get("description")) scenario_.description = reader_.text(*f);
  scenario_.seed = 1;
  if (auto f = top.get("seed")) scenario_.seed = reader_.seed(*f);
  if (seed_override_) scenario_.seed = *seed_override_;

  if (auto f = top.get("arena")) parse_arena(*f);
  if (auto f = top.get("robot")) parse_robot_body(*f);
  scenario_.sensors.rays = default_rays();
  if (auto f = top.get("sensors")) parse_sensors(*f);
  if (auto f = top.get("stepping")) parse_stepping(*f);
  if (auto f = top.get("goal_radius_m")) scenario_.goal_radius_m = reader_.positive(*f);
  if (auto f = top.get("start_jitter_m")) {
    scenario_.start_jitter_m = reader_.non_negative(*f);
    if (scenario_.start_jitter_m > kMaxStartJitter_m) {
      reader_.fail(*f, "start_jitter_m is capped at " + format_number(kMaxStartJitter_m) + " m");
    }
  }
  parse_robots(top.require("robots"));
  if (auto f = top.get("boxes")) parse_boxes(*f);
  if (auto f = top.get("generators")) parse_generators(*f);
  if (auto f = top.get("moving")) parse_moving_list(*f);
  if (auto f = top.get("pedestrians")) parse_pedestrians(*f);
  if (auto f = top.get("faults")) parse_faults(*f);
  check_layout();
  return scenario_;
}

void Parser::parse_arena(const Field& field) {
  const MapFields map(reader_, field, {"size_m", "walls", "wall_height_m", "wall_thickness_m"});
  ArenaSpec& arena = scenario_.arena;
  if (auto f = map.get("size_m")) {
    Eigen::Vector2d size;
    if (f->node.IsSequence()) {
      size = reader_.vec2(*f);
    } else {
      size.setConstant(reader_.number(*f));
    }
    if (!(size.minCoeff() > 0.0)) reader_.fail(*f, "arena sizes must be > 0");
    if (size.maxCoeff() > kMaxArenaSize_m) {
      reader_.fail(*f, "arena sizes are capped at " + format_number(kMaxArenaSize_m) + " m");
    }
    arena.size_x_m = size.x();
    arena.size_y_m = size.y();
  }
  if (auto f = map.get("walls")) arena.walls = reader_.boolean(*f);
  if (auto f = map.get("wall_height_m")) arena.wall_height_m = reader_.positive(*f);
  if (auto f = map.get("wall_thickness_m")) {
    arena.wall_thickness_m = reader_.positive(*f);
    if (arena.walls && 2.0 * arena.wall_thickness_m >= std::min(arena.size_x_m, arena.size_y_m)) {
      reader_.fail(*f, "walls this thick leave no floor inside the arena");
    }
  }
}

void Parser::parse_robot_body(const Field& field) {
  const MapFields map(reader_, field, {"half_extents_m", "mass_kg"});
  if (auto f = map.get("half_extents_m"))
    scenario_.robot_body.half_extents_m = reader_.half_extents(*f);
  if (auto f = map.get("mass_kg")) scenario_.robot_body.mass_kg = reader_.positive(*f);
}

void Parser::parse_sensors(const Field& field) {
  const MapFields map(reader_, field,
                      {"rays", "max_ranges_m", "height_m", "noise_sigma_m", "dropout_prob",
                       "neighbours"});
  SensorSpec& sensors = scenario_.sensors;
  if (auto f = map.get("neighbours")) parse_neighbours(*f);
  if (auto f = map.get("height_m")) sensors.height_m = reader_.positive(*f);
  if (auto f = map.get("noise_sigma_m")) sensors.noise_sigma_m = reader_.non_negative(*f);
  if (auto f = map.get("dropout_prob")) sensors.dropout_prob = reader_.probability(*f);
  if (auto f = map.get("rays")) {
    const std::vector<Field> items = reader_.sequence(*f, kMaxRays, "rays");
    if (items.empty())
      reader_.fail(*f, "needs at least one ray (leave the key out for the thesis seven)");
    sensors.rays.clear();
    for (const Field& item : items) {
      const MapFields ray(reader_, item, {"name", "angle_deg", "angle_rad", "max_range_m"});
      RaySpec spec;
      const Field name = ray.require("name");
      spec.name = reader_.text(name);
      if (!is_identifier(spec.name)) reader_.fail(name, "use letters, digits, '_', '-' or '.'");
      for (const RaySpec& other : sensors.rays) {
        if (other.name == spec.name) reader_.fail(name, "duplicate ray name '" + spec.name + "'");
      }
      const auto angle = ray.angle_rad("angle");
      if (!angle) reader_.fail(item, "missing required key 'angle_deg' (or 'angle_rad')");
      spec.angle_rad = *angle;
      spec.max_range_m = reader_.positive(ray.require("max_range_m"));
      sensors.rays.push_back(spec);
    }
  }
  if (auto f = map.get("max_ranges_m")) {
    std::vector<std::string> names;
    for (const RaySpec& ray : sensors.rays) names.push_back(ray.name);
    const MapFields ranges(reader_, *f, names);
    for (RaySpec& ray : sensors.rays) {
      if (auto r = ranges.get(ray.name)) ray.max_range_m = reader_.positive(*r);
    }
  }
}

void Parser::parse_neighbours(const Field& field) {
  const MapFields map(reader_, field,
                      {"radius_m", "position_noise_sigma_m", "velocity_noise_sigma_mps",
                       "dropout_prob", "moving"});
  NeighbourSensorSpec& n = scenario_.sensors.neighbours;
  n.enabled = true;
  if (auto f = map.get("radius_m")) n.radius_m = reader_.positive(*f);
  if (auto f = map.get("moving")) n.moving = reader_.boolean(*f);
  if (auto f = map.get("position_noise_sigma_m")) n.position_noise_sigma_m = reader_.non_negative(*f);
  if (auto f = map.get("velocity_noise_sigma_mps"))
    n.velocity_noise_sigma_mps = reader_.non_negative(*f);
  if (auto f = map.get("dropout_prob")) n.dropout_prob = reader_.probability(*f);
}

void Parser::parse_stepping(const Field& field) {
  const MapFields map(reader_, field, {"dt_s", "control_rate_hz", "max_time_s"});
  SteppingSpec& stepping = scenario_.stepping;
  if (auto f = map.get("dt_s")) {
    stepping.dt_s = reader_.positive(*f);
    if (stepping.dt_s > 1.0) reader_.fail(*f, "a step longer than 1 s is not a simulation step");
  }
  if (auto f = map.get("control_rate_hz")) {
    stepping.control_rate_hz = reader_.positive(*f);
    if (stepping.control_rate_hz > 1.0 / stepping.dt_s * (1.0 + 1e-6)) {
      reader_.fail(*f, "must not exceed the physics rate 1/dt_s = " +
                           format_number(1.0 / stepping.dt_s) + " Hz");
    }
  }
  if (auto f = map.get("max_time_s")) {
    stepping.max_time_s = reader_.positive(*f);
    if (stepping.max_time_s > kMaxTime_s) {
      reader_.fail(*f, "max_time_s is capped at " + format_number(kMaxTime_s) + " s");
    }
  }
}

void Parser::parse_robots(const Field& field) {
  const std::vector<Field> items = reader_.sequence(field, kMaxRobots, "robots");
  if (items.empty()) reader_.fail(field, "needs at least one robot");
  for (const Field& item : items) scenario_.robots.push_back(parse_robot(item));
}

RobotSpec Parser::parse_robot(const Field& field) {
  const MapFields map(reader_, field,
                      {"start_m", "goal_m", "yaw_deg", "yaw_rad", "controller", "params"});
  RobotSpec robot;
  const Field start = map.require("start_m");
  const Field goal = map.require("goal_m");
  robot.start_m = reader_.vec2(start);
  robot.goal_m = reader_.vec2(goal);
  if (scenario_.start_jitter_m > 0.0) {
    // Its own stream per robot: robots added or removed leave the others' draws alone.
    SeededRandom random(derive_seed(scenario_.seed, kStartJitterSalt + scenario_.robots.size()));
    const double j = scenario_.start_jitter_m;
    const double dx = random.uniform(-j, j);
    robot.start_m += Eigen::Vector2d(dx, random.uniform(-j, j));
  }
  const Eigen::Vector2d to_goal = robot.goal_m - robot.start_m;
  // Facing the goal by default: the thesis robot turns there first anyway.
  robot.start_yaw_rad = map.angle_rad("yaw").value_or(
      to_goal.squaredNorm() > 0.0 ? std::atan2(to_goal.y(), to_goal.x()) : 0.0);
  if (auto f = map.get("controller")) {
    robot.controller = reader_.text(*f);
    if (!is_identifier(robot.controller)) reader_.fail(*f, "use letters, digits, '_', '-' or '.'");
  }
  if (auto f = map.get("params")) {
    const YAML::Node& n = f->node;
    if (!n.IsNull() && !n.IsMap()) reader_.fail(*f, "expected a mapping of parameter name: number");
    if (n.IsMap() && n.size() > kMaxControllerParams) {
      reader_.fail(*f, std::to_string(n.size()) + " parameters exceed the cap of " +
                           std::to_string(kMaxControllerParams));
    }
    for (auto it = n.begin(); n.IsMap() && it != n.end(); ++it) {
      const int line = it->first.Mark().line + 1;
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : "";
      const Field value{it->second, f->path + "." + key, line};
      if (!is_identifier(key))
        reader_.fail(value, "parameter names use letters, digits, '_', '-' or '.'");
      if (robot.controller_params.count(key) != 0) reader_.fail(value, "duplicate parameter");
      robot.controller_params[key] = reader_.number(value);
    }
  }
  robot_lines_.push_back({start, goal});
  return robot;
}

void Parser::parse_boxes(const Field& field) {
  const std::vector<Field> items = reader_.sequence(field, kMaxBoxes, "boxes");
  for (const Field& item : items) {
    const MapFields map(reader_, item, {"center_m", "half_extents_m", "yaw_deg", "yaw_rad"});
    BoxSpec box;
    box.half_extents_m = reader_.half_extents(map.require("half_extents_m"));
    const auto [center, has_z] = reader_.vec2_or_3(map.require("center_m"));
    box.center_m = {center.x(), center.y(), has_z ? center.z() : box.half_extents_m.z()};
    box.yaw_rad = map.angle_rad("yaw").value_or(0.0);
    add_boxes({box}, item);
  }
}

void Parser::parse_generators(const Field& field) {
  const std::vector<Field> items = reader_.sequence(field, kMaxGenerators, "generators");
  for (size_t i = 0; i < items.size(); ++i) parse_generator(items[i], i);
}

Field Parser::peek(const Field& field, const std::string& key) const {
  if (!field.node.IsMap()) reader_.fail(field, "expected a mapping (key: value lines)");
  for (auto it = field.node.begin(); it != field.node.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return {it->second, field.path + "." + key, it->first.Mark().line + 1};
    }
  }
  reader_.fail(field, "missing required key '" + key + "'");
}

Region2 Parser::parse_region(const Field& field) const {
  const MapFields map(reader_, field, {"min_m", "max_m"});
  Region2 region{reader_.vec2(map.require("min_m")), reader_.vec2(map.require("max_m"))};
  if (!(region.max_m.array() > region.min_m.array()).all()) {
    reader_.fail(field, "needs min_m < max_m on both axes, got " + format_point(region.min_m) +
                            " and " + format_point(region.max_m));
  }
  return region;
}

uint64_t Parser::stream_seed(const MapFields& map, uint64_t default_salt) const {
  const auto f = map.get("seed");
  return derive_seed(scenario_.seed, f ? reader_.seed(*f) : default_salt);
}

uint64_t Parser::static_seed(const MapFields& map, uint64_t default_salt) {
  random_static_ = true;
  const uint64_t seed = stream_seed(map, default_salt);
  return draw_ == 0 ? seed : derive_seed(seed, static_cast<uint64_t>(draw_));
}

KeepOut Parser::keep_out(const MapFields& map) const {
  KeepOut keep_out;
  // Default: the robot's circumscribed radius, so nothing generated touches a robot at its start.
  keep_out.radius_m = scenario_.robot_body.half_extents_m.head<2>().norm();
  if (auto f = map.get("keep_out_m")) keep_out.radius_m = reader_.non_negative(*f);
  for (const RobotSpec& robot : scenario_.robots) {
    keep_out.points_m.push_back(robot.start_m);
    keep_out.points_m.push_back(robot.goal_m);
  }
  return keep_out;
}

void Parser::parse_generator(const Field& field, size_t index) {
  const std::string type =
      reader_.choice(peek(field, "type"), {"random_boxes", "wall_of_cubes", "quadrant_cubes", "rooms"});
  const size_t room = static_cast<size_t>(kMaxBoxes) - scenario_.boxes.size();
  auto count = [&](const MapFields& map, const char* key, int64_t min, int64_t per_item) {
    const Field f = map.require(key);
    const int64_t n = reader_.integer(f, min, kMaxBoxes / per_item, "boxes");
    if (static_cast<size_t>(n * per_item) > room) {
      reader_.fail(f,
                   "would bring the static boxes to " +
                       std::to_string(scenario_.boxes.size() + static_cast<size_t>(n * per_item)) +
                       ", over the cap of " + std::to_string(kMaxBoxes));
    }
    return static_cast<int>(n);
  };
  const uint64_t salt = kGeneratorSalt | index;
  std::vector<BoxSpec> boxes;
  try {
    if (type == "random_boxes") {
      const MapFields map(reader_, field,
                          {"type", "count", "cover", "region", "half_extent_m", "cubes",
                           "random_yaw", "center_z_m", "keep_out_m", "seed"});
      RandomBoxesParams params;
      const auto cover = map.get("cover");
      if (cover && map.has("count")) reader_.fail(*cover, "give 'count' or 'cover', not both");
      if (!cover) params.count = count(map, "count", 0, 1);
      params.region = parse_region(map.require("region"));
      std::tie(params.half_extent_min_m, params.half_extent_max_m) =
          reader_.positive_range(map.require("half_extent_m"));
      if (auto f = map.get("cubes")) params.cubes = reader_.boolean(*f);
      if (cover) {
        const double fraction = reader_.number(*cover);
        if (!(fraction > 0.0) || fraction > 1.0) reader_.fail(*cover, "must be in (0, 1]");
        params.count = count_for_cover(fraction, params.region, params.half_extent_min_m,
                                       params.half_extent_max_m, params.cubes);
        if (static_cast<size_t>(params.count) > room) {
          reader_.fail(*cover, "needs " + std::to_string(params.count) +
                                   " boxes, over the cap of " + std::to_string(kMaxBoxes));
        }
      }
      if (auto f = map.get("random_yaw")) params.random_yaw = reader_.boolean(*f);
      if (auto f = map.get("center_z_m")) params.center_z_m = reader_.number(*f);
      params.seed = static_seed(map, salt);
      boxes = random_boxes(params, keep_out(map));
    } else if (type == "wall_of_cubes") {
      const MapFields map(reader_, field,
                          {"type", "from_m", "to_m", "count", "half_extent_m", "center_z_m"});
      WallOfCubesParams params;
      params.from_m = reader_.vec2(map.require("from_m"));
      params.to_m = reader_.vec2(map.require("to_m"));
      params.count = count(map, "count", 1, 1);
      params.half_extent_m = reader_.positive(map.require("half_extent_m"));
      if (auto f = map.get("center_z_m")) params.center_z_m = reader_.number(*f);
      boxes = wall_of_cubes(params);
    } else if (type == "quadrant_cubes") {
      const MapFields map(reader_, field,
                          {"type", "count_per_quadrant", "coordinate_limit", "half_extent_m",
                           "center_z_m", "keep_out_m", "seed"});
      QuadrantCubesParams params;
      params.count_per_quadrant = count(map, "count_per_quadrant", 0, 4);
      if (auto f = map.get("coordinate_limit")) {
        params.coordinate_limit = static_cast<int>(reader_.integer(*f, 1, 1000000, ""));
      }
      params.half_extent_m = reader_.positive(map.require("half_extent_m"));
      if (auto f = map.get("center_z_m")) params.center_z_m = reader_.number(*f);
      params.seed = static_seed(map, salt);
      boxes = quadrant_cubes(params, keep_out(map));
    } else {
      boxes = parse_rooms(field, salt);
    }
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    reader_.fail(field, e.what());
  }
  add_boxes(boxes, field);
}

std::vector<BoxSpec> Parser::parse_rooms(const Field& field, uint64_t salt) {
  const MapFields map(reader_, field,
                      {"type", "rooms", "region", "wall_thickness_m", "wall_height_m",
                       "door_width_m", "door_clearance_m", "seed"});
  RoomsParams params;
  const Field grid = map.require("rooms");
  const std::vector<Field> counts = reader_.sequence(grid, 2, "room counts");
  if (counts.size() != 2) reader_.fail(grid, "expected [rooms along x, rooms along y]");
  params.rooms_x = static_cast<int>(reader_.integer(counts[0], 1, kMaxRoomsPerAxis, "rooms"));
  params.rooms_y = static_cast<int>(reader_.integer(counts[1], 1, kMaxRoomsPerAxis, "rooms"));
  if (auto f = map.get("region")) {
    params.region = parse_region(*f);
  } else {
    const double wall = scenario_.arena.walls ? scenario_.arena.wall_thickness_m : 0.0;
    const Eigen::Vector2d inner{0.5 * scenario_.arena.size_x_m - wall,
                                0.5 * scenario_.arena.size_y_m - wall};
    params.region = {-inner, inner};
  }
  if (auto f = map.get("wall_thickness_m")) params.wall_thickness_m = reader_.positive(*f);
  if (auto f = map.get("wall_height_m")) params.wall_height_m = reader_.positive(*f);
  if (auto f = map.get("door_width_m")) {
    std::tie(params.door_width_min_m, params.door_width_max_m) = reader_.positive_range(*f);
  }
  // Default: a robot's width, so the straight line is walled for the whole body.
  params.door_clearance_m = 2.0 * scenario_.robot_body.half_extents_m.head<2>().maxCoeff();
  if (auto f = map.get("door_clearance_m")) params.door_clearance_m = reader_.non_negative(*f);
  for (const RobotSpec& robot : scenario_.robots) {
    params.avoid_lines_m.emplace_back(robot.start_m, robot.goal_m);
  }
  params.seed = static_seed(map, salt);
  return rooms(params);
}

void Parser::parse_moving_list(const Field& field) {
  const std::vector<Field> items = reader_.sequence(field, kMaxMovingObstacles, "moving obstacles");
  for (size_t i = 0; i < items.size(); ++i) parse_moving(items[i], i);
}

void Parser::parse_moving(const Field& field, size_t index) {
  const std::string pattern =
      reader_.choice(peek(field, "pattern"), {"back_and_forth", "loop", "random_walk", "crowd"});
  const size_t room = static_cast<size_t>(kMaxMovingObstacles) - scenario_.moving.size();
  const uint64_t salt = kMovingSalt | index;
  if (pattern == "crowd") {
    const MapFields map(reader_, field,
                        {"pattern", "count", "region", "motion", "axis", "speed_mps",
                         "half_extent_m", "half_height_m", "keep_out_m", "seed", "pass_through", "walk"});
    CrowdParams params;
    const Field count = map.require("count");
    params.count =
        static_cast<int>(reader_.integer(count, 0, kMaxMovingObstacles, "moving obstacles"));
    if (static_cast<size_t>(params.count) > room) {
      reader_.fail(count,
                   "would bring the moving obstacles to " +
                       std::to_string(scenario_.moving.size() + static_cast<size_t>(params.count)) +
                       ", over the cap of " + std::to_string(kMaxMovingObstacles));
    }
    params.region = parse_region(map.require("region"));
    check_inside_arena(map.require("region"), params.region.min_m);
    check_inside_arena(map.require("region"), params.region.max_m);
    bool social_force = false;
    if (auto f = map.get("motion")) {
      const std::string motion = reader_.choice(*f, {"random_walk", "back_and_forth", "social_force"});
      social_force = motion == "social_force";
      params.motion = motion == "random_walk" ? CrowdMotion::kRandomWalk : CrowdMotion::kBackAndForth;
    }
    if (auto f = map.get("walk")) {
      if (!social_force) reader_.fail(*f, "only a crowd of motion: social_force chooses its walk");
      params.motion = reader_.choice(*f, {"lanes", "random"}) == "random" ? CrowdMotion::kRandomWalk
                                                                          : CrowdMotion::kBackAndForth;
    }
    if (auto f = map.get("axis")) {
      params.axis = reader_.choice(*f, {"x", "y"}) == "x" ? CrowdAxis::kX : CrowdAxis::kY;
    }
    if (auto f = map.get("speed_mps")) {
      std::tie(params.speed_min_mps, params.speed_max_mps) = reader_.positive_range(*f);
    }
    if (auto f = map.get("half_extent_m")) {
      std::tie(params.half_extent_min_m, params.half_extent_max_m) = reader_.positive_range(*f);
    }
    if (auto f = map.get("half_height_m")) params.half_height_m = reader_.positive(*f);
    params.seed = stream_seed(map, salt);
    if (auto f = map.get("pass_through")) params.pass_through = reader_.boolean(*f);
    if (!params.pass_through) params.statics = &static_clearance();
    try {
      std::vector<MovingObstacleSpec> members = crowd(params, keep_out(map));
      for (MovingObstacleSpec& m : members) m.social_force = social_force;
      add_moving(members, field);
    } catch (const ScenarioError&) {
      throw;
    } catch (const std::exception& e) {
      reader_.fail(field, e.what());
    }
    return;
  }
  if (room == 0) {
    reader_.fail(field,
                 "over the cap of " + std::to_string(kMaxMovingObstacles) + " moving obstacles");
  }
  MovingObstacleSpec spec;
  std::optional<Field> group;
  if (pattern == "random_walk") {
    const MapFields map(reader_, field,
                        {"pattern", "region", "start_m", "speed_mps", "half_extents_m", "seed",
                         "pass_through", "motion", "group"});
    spec.social_force = parse_motion(map);
    group = map.get("group");
    spec.pattern = MovingPattern::kRandomWalk;
    const Field region_field = map.require("region");
    const Region2 region = parse_region(region_field);
    check_inside_arena(region_field, region.min_m);
    check_inside_arena(region_field, region.max_m);
    spec.region_min_m = region.min_m;
    spec.region_max_m = region.max_m;
    if (auto f = map.get("start_m")) {
      const Eigen::Vector2d start = reader_.vec2(*f);
      if ((start.array() < region.min_m.array()).any() ||
          (start.array() > region.max_m.array()).any()) {
        reader_.fail(*f, "start " + format_point(start) + " lies outside the region");
      }
      spec.waypoints_m = {start};
    }
    if (auto f = map.get("speed_mps")) spec.speed_mps = reader_.positive(*f);
    if (auto f = map.get("half_extents_m")) spec.half_extents_m = reader_.half_extents(*f);
    if (auto f = map.get("pass_through")) spec.pass_through = reader_.boolean(*f);
    spec.seed = stream_seed(map, salt);
    if (!spec.pass_through) {
      const Field at = map.get("start_m") ? *map.get("start_m") : region_field;
      check_start_clear(spec, at,
                        spec.waypoints_m.empty() ? Eigen::Vector2d(0.5 * (region.min_m + region.max_m))
                                                 : spec.waypoints_m.front());
    }
  } else {
    const MapFields map(reader_, field,
                        {"pattern", "waypoints_m", "speed_mps", "half_extents_m", "pass_through", "motion",
                         "group"});
    spec.social_force = parse_motion(map);
    group = map.get("group");
    spec.pattern = pattern == "loop" ? MovingPattern::kLoop : MovingPattern::kBackAndForth;
    const Field waypoints = map.require("waypoints_m");
    const std::vector<Field> points = reader_.sequence(waypoints, kMaxWaypoints, "waypoints");
    if (points.size() < 2) reader_.fail(waypoints, "needs at least two points");
    for (const Field& p : points) {
      const Eigen::Vector2d point = reader_.vec2(p);
      check_inside_arena(p, point);
      if (!spec.waypoints_m.empty() && (point - spec.waypoints_m.back()).norm() < 1e-9) {
        reader_.fail(p, "repeats the previous point");
      }
      spec.waypoints_m.push_back(point);
    }
    if (spec.pattern == MovingPattern::kLoop &&
        (spec.waypoints_m.front() - spec.waypoints_m.back()).norm() < 1e-9) {
      reader_.fail(points.back(), "a loop closes by itself: do not repeat the first point");
    }
    if (auto f = map.get("speed_mps")) spec.speed_mps = reader_.positive(*f);
    if (auto f = map.get("half_extents_m")) spec.half_extents_m = reader_.half_extents(*f);
    if (auto f = map.get("pass_through")) spec.pass_through = reader_.boolean(*f);
    spec.seed = derive_seed(scenario_.seed, salt);
    if (!spec.pass_through) check_path_clear(spec, points);
  }
  add_moving(group ? parse_group(spec, *group) : std::vector<MovingObstacleSpec>{spec}, field);
}

std::vector<MovingObstacleSpec> Parser::parse_group(const MovingObstacleSpec& entry, const Field& field) {
  const MapFields map(reader_, field, {"size", "spacing_m"});
  if (!entry.social_force) reader_.fail(field, "only pedestrians walk in groups: add motion: social_force");
  GroupSpec group;
  const Field size = map.require("size");
  group.size = static_cast<int>(reader_.integer(size, 2, kMaxGroupSize, "members"));
  const size_t room = static_cast<size_t>(kMaxMovingObstacles) - scenario_.moving.size();
  if (static_cast<size_t>(group.size) > room) {
    reader_.fail(size, "would bring the moving obstacles over the cap of " + std::to_string(kMaxMovingObstacles));
  }
  if (auto f = map.get("spacing_m")) {
    group.spacing_m = reader_.positive(*f);
    const double diameter_m = 2.0 * entry.half_extents_m.x();
    if (group.spacing_m <= diameter_m) {
      reader_.fail(*f, "must exceed a member's diameter (" + format_number(diameter_m) + " m): they would overlap");
    }
  }
  std::vector<MovingObstacleSpec> members =
      group_members(entry, group, static_cast<int>(scenario_.moving.size()));
  for (size_t k = 1; k < members.size(); ++k) {
    const MovingObstacleSpec& m = members[k];
    const std::string who = "member " + std::to_string(k) + "'s ";
    for (const Eigen::Vector2d& w : m.waypoints_m) check_inside_arena(field, w);
    if (m.pattern == MovingPattern::kRandomWalk) {
      const Eigen::Vector2d start = m.waypoints_m.front();
      if ((start.array() < m.region_min_m.array()).any() || (start.array() > m.region_max_m.array()).any()) {
        reader_.fail(field, who + "start " + format_point(start) + " lies outside the region");
      }
    }
    if (!m.pass_through) check_start_clear(m, field, m.waypoints_m.front());
  }
  return members;
}

void Parser::add_boxes(const std::vector<BoxSpec>& boxes, const Field& origin) {
  if (scenario_.boxes.size() + boxes.size() > static_cast<size_t>(kMaxBoxes)) {
    reader_.fail(origin, "over the cap of " + std::to_string(kMaxBoxes) + " static boxes");
  }
  origins_.push_back({origin.path, origin.line});
  for (const BoxSpec& box : boxes) {
    scenario_.boxes.push_back(box);
    box_origin_.push_back(static_cast<int>(origins_.size()) - 1);
  }
}

void Parser::add_moving(const std::vector<MovingObstacleSpec>& moving, const Field& origin) {
  origins_.push_back({origin.path, origin.line});
  for (const MovingObstacleSpec& m : moving) {
    scenario_.moving.push_back(m);
    moving_origin_.push_back(static_cast<int>(origins_.size()) - 1);
  }
}

void Parser::check_inside_arena(const Field& field, const Eigen::Vector2d& p_m) const {
  const Eigen::Vector2d half{0.5 * scenario_.arena.size_x_m, 0.5 * scenario_.arena.size_y_m};
  if ((p_m.cwiseAbs().array() > half.array()).any()) {
    reader_.fail(field, "point " + format_point(p_m) + " lies outside the arena (x in [" +
                            format_number(-half.x()) + ", " + format_number(half.x()) +
                            "], y in [" + format_number(-half.y()) + ", " +
                            format_number(half.y()) + "])");
  }
}

bool Parser::parse_motion(const MapFields& map) const {
  const std::optional<Field> f = map.get("motion");
  return f && reader_.choice(*f, {"path", "social_force"}) == "social_force";
}

void Parser::parse_pedestrians(const Field& field) {
  const MapFields map(reader_, field, {"sees_robots", "personal_space_m", "robot_sidestep"});
  if (auto f = map.get("sees_robots")) scenario_.pedestrians.sees_robots = reader_.boolean(*f);
  if (auto f = map.get("personal_space_m")) scenario_.pedestrians.personal_space_m = reader_.non_negative(*f);
  if (auto f = map.get("robot_sidestep")) {
    scenario_.pedestrians.robot_sidestep = reader_.non_negative(*f);
    if (scenario_.pedestrians.robot_sidestep > 100.0) reader_.fail(*f, "at most 100");
  }
}

const StaticClearance& Parser::static_clearance() {
  if (!clearance_ || clearance_boxes_ != scenario_.boxes.size()) {
    clearance_.emplace(scenario_.boxes);
    clearance_boxes_ = scenario_.boxes.size();
  }
  return *clearance_;
}

void Parser::check_start_clear(const MovingObstacleSpec& spec, const Field& at, const Eigen::Vector2d& start_m) {
  const std::optional<SweptHit> hit = static_clearance().first_hit(start_m, start_m, spec.half_extents_m);
  if (!hit) return;
  reader_.fail(at, "the obstacle's start " + format_point(start_m) + " overlaps the static box " +
                       box_origin(hit->box_index) + "; move it or set pass_through: true");
}

void Parser::check_path_clear(const MovingObstacleSpec& spec, const std::vector<Field>& point_fields) {
  const std::vector<Eigen::Vector2d>& w = spec.waypoints_m;
  const size_t legs = spec.pattern == MovingPattern::kLoop ? w.size() : w.size() - 1;
  for (size_t i = 0; i < legs; ++i) {
    const Eigen::Vector2d& from = w[i];
    const Eigen::Vector2d& to = w[(i + 1) % w.size()];
    const std::optional<SweptHit> hit = static_clearance().first_hit(from, to, spec.half_extents_m);
    if (!hit) continue;
    reader_.fail(point_fields[i], "the leg " + format_point(from) + " -> " + format_point(to) +
                                      " meets the static box " + box_origin(hit->box_index) +
                                      " with the obstacle's centre at " + format_point(hit->where_m) +
                                      "; move the path or set pass_through: true");
  }
}

void Parser::check_layout() {
  const std::optional<LayoutIssue> issue = find_layout_issue(scenario_);
  if (!issue) return;
  const RobotLines& lines = robot_lines_[static_cast<size_t>(issue->robot_index)];
  const Field& at = issue->subject == LayoutIssue::Subject::kRobotGoal ? lines.goal : lines.start;
  std::string message = issue->message;
  if (issue->box_index >= 0) message += " (" + box_origin(issue->box_index) + ")";
  if (issue->moving_index >= 0) {
    const Origin& o =
        origins_[static_cast<size_t>(moving_origin_[static_cast<size_t>(issue->moving_index)])];
    message += " (from " + o.path + ", line " + std::to_string(o.line) + ")";
  }
  reader_.fail(at, message);
}

void Parser::fail_unreachable(const UnreachableGoal& blocked, int draws) const {
  const RobotLines& lines = robot_lines_[static_cast<size_t>(blocked.robot_index)];
  std::string message = blocked.message;
  if (draws > 1) {
    message += "; the random generators were drawn " + std::to_string(draws) +
               " times (docs/scenarios.md, Seeds) and every layout blocked a robot";
  }
  reader_.fail(lines.goal, message);
}

std::string Parser::box_origin(int index) const {
  const Origin& o = origins_[static_cast<size_t>(box_origin_[static_cast<size_t>(index)])];
  const BoxSpec& box = scenario_.boxes[static_cast<size_t>(index)];
  return "centre " + format_point(box.center_m.head<2>()) + ", half-extent " +
         format_number(box.half_extents_m.x()) + ", from " + o.path + " at line " +
         std::to_string(o.line);
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  return parse_scenario(yaml_text, source, std::nullopt);
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source,
                        std::optional<uint64_t> seed_override) {
  const FieldReader reader(source);
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(yaml_text);
    if (documents.empty() || (documents.size() == 1 && documents[0].IsNull())) {
      reader.fail(1, "", "the scenario is empty: it needs at least a 'robots' list");
    }
    if (documents.size() > 1) {
      reader.fail(
          documents[1].Mark().line + 1, "",
          "holds " + std::to_string(documents.size()) + " YAML documents; a scenario is one");
    }
    const Field root{documents[0], "", std::max(1, documents[0].Mark().line + 1)};
    if (!root.node.IsMap())
      reader.fail(root, "the top level must be a mapping (name:, robots:, ...)");
    // A layout that blocks a robot: drawn again while random static
    // generators can change it, then an error at that robot's goal.
    for (int draw = 0;; ++draw) {
      Parser parser(reader, seed_override, draw);
      Scenario scenario = parser.run(root);
      const std::optional<UnreachableGoal> blocked = find_unreachable_goal(scenario);
      if (!blocked) {
        scenario.layout_draw = draw;
        return scenario;
      }
      if (!parser.has_random_static_boxes()) parser.fail_unreachable(*blocked, 1);
      if (draw + 1 == kMaxLayoutDraws) parser.fail_unreachable(*blocked, kMaxLayoutDraws);
    }
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, std::max(1, e.mark.line + 1), "", "YAML syntax: " + e.msg);
  }
}

}  // namespace fleet::sim
