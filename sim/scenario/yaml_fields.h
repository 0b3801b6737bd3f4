// Typed, checked reads of YAML nodes for the scenario parser. Every read knows
// its field path and line, so a bad value becomes a one-line ScenarioError.
// Internal to fleet_scenario (the public API is scenario_parser.h).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario_error.h"

namespace fleet::sim {

// A node, its path ("robots[1].goal_m") and its 1-based line.
struct Field {
  YAML::Node node;
  std::string path;
  int line{1};
};

class FieldReader {
 public:
  explicit FieldReader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  [[noreturn]] void fail(const Field& field, const std::string& message) const;
  [[noreturn]] void fail(int line, const std::string& path, const std::string& message) const;

  double number(const Field& field) const;  // finite
  double positive(const Field& field) const;
  double non_negative(const Field& field) const;
  double probability(const Field& field) const;  // in [0, 1]
  // An integer in [min, max]; `what` names the counted thing in the cap error.
  int64_t integer(const Field& field, int64_t min, int64_t max, const std::string& what) const;
  uint64_t seed(const Field& field) const;
  bool boolean(const Field& field) const;
  std::string text(const Field& field) const;  // a single-line string
  // One of `choices`; the error lists them.
  std::string choice(const Field& field, const std::vector<std::string>& choices) const;
  Eigen::Vector2d vec2(const Field& field) const;  // [x, y]
  // [x, y] or [x, y, z]; the bool says whether z was given.
  std::pair<Eigen::Vector3d, bool> vec2_or_3(const Field& field) const;
  // A positive number (all three equal) or [x, y, z] of positive numbers.
  Eigen::Vector3d half_extents(const Field& field) const;
  // A positive number (min = max) or [min, max] with 0 < min <= max.
  std::pair<double, double> positive_range(const Field& field) const;
  // The elements of a sequence (at most `max_items`, `what` names them in the cap error).
  std::vector<Field> sequence(const Field& field, size_t max_items, const std::string& what) const;

 private:
  std::string scalar(const Field& field, const char* expected) const;

  std::string source_;
};

// A mapping whose keys were checked on construction: each one allowed and
// seen once. Children report the line of their key.
class MapFields {
 public:
  MapFields(const FieldReader& reader, const Field& field, const std::vector<std::string>& allowed);

  const Field& field() const { return field_; }
  bool has(const std::string& key) const;
  std::optional<Field> get(const std::string& key) const;
  Field require(const std::string& key) const;
  // Reads `<base>_deg` or `<base>_rad` (not both) as radians.
  std::optional<double> angle_rad(const std::string& base) const;

 private:
  struct Entry {
    std::string key;
    Field value;
  };
  const FieldReader& reader_;
  Field field_;
  std::vector<Entry> entries_;
};

}  // namespace fleet::sim
