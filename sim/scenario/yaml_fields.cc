#include "sim/scenario/yaml_fields.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

namespace fleet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

int line_of(const YAML::Node& node, int fallback) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : fallback;
}

std::string element_path(const std::string& path, size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

bool is_yaml_special_float(const std::string& s) {
  static const std::set<std::string> kSpecial = {".inf", "+.inf", "-.inf", ".Inf", "+.Inf", "-.Inf",
                                                 ".INF", "+.INF", "-.INF", ".nan", ".NaN",  ".NAN"};
  return kSpecial.count(s) != 0;
}

}  // namespace

void FieldReader::fail(const Field& field, const std::string& message) const {
  throw ScenarioError(source_, field.line, field.path, message);
}

void FieldReader::fail(int line, const std::string& path, const std::string& message) const {
  throw ScenarioError(source_, line, path, message);
}

std::string FieldReader::scalar(const Field& field, const char* expected) const {
  const YAML::Node& n = field.node;
  if (!n.IsDefined() || n.IsNull())
    fail(field, std::string("expected ") + expected + ", got nothing");
  if (n.IsSequence()) fail(field, std::string("expected ") + expected + ", got a list");
  if (n.IsMap()) fail(field, std::string("expected ") + expected + ", got a mapping");
  return n.Scalar();
}

double FieldReader::number(const Field& field) const {
  const std::string s = scalar(field, "a number");
  if (field.node.Tag() == "!")
    fail(field, "expected a number, got the quoted string \"" + s + "\"");
  if (is_yaml_special_float(s)) fail(field, "must be a finite number, got " + s);
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) fail(field, "expected a number, got '" + s + "'");
  if (!std::isfinite(value) || errno == ERANGE) fail(field, "must be a finite number, got " + s);
  return value;
}

double FieldReader::positive(const Field& field) const {
  const double value = number(field);
  if (!(value > 0.0)) fail(field, "must be > 0, got " + field.node.Scalar());
  return value;
}

double FieldReader::non_negative(const Field& field) const {
  const double value = number(field);
  if (value < 0.0) fail(field, "must be >= 0, got " + field.node.Scalar());
  return value;
}

double FieldReader::probability(const Field& field) const {
  const double value = number(field);
  if (value < 0.0 || value > 1.0) fail(field, "must be in [0, 1], got " + field.node.Scalar());
  return value;
}

int64_t FieldReader::integer(const Field& field, int64_t min, int64_t max,
                             const std::string& what) const {
  const std::string s = scalar(field, "an integer");
  if (field.node.Tag() == "!")
    fail(field, "expected an integer, got the quoted string \"" + s + "\"");
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size()) fail(field, "expected an integer, got '" + s + "'");
  const bool too_big = (errno == ERANGE && value > 0) || value > max;
  if (too_big) {
    fail(field,
         s + " exceeds the cap of " + std::to_string(max) + (what.empty() ? "" : " " + what));
  }
  if (errno == ERANGE || value < min)
    fail(field, "must be >= " + std::to_string(min) + ", got " + s);
  return value;
}

uint64_t FieldReader::seed(const Field& field) const {
  const std::string s = scalar(field, "a seed (an integer >= 0)");
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(s.c_str(), &end, 10);
  if (field.node.Tag() == "!" || s.empty() || s[0] == '-' || end != s.c_str() + s.size() ||
      errno == ERANGE) {
    fail(field, "expected a seed (an integer in [0, 2^64)), got '" + s + "'");
  }
  return value;
}

bool FieldReader::boolean(const Field& field) const {
  const std::string s = scalar(field, "true or false");
  bool value = false;
  if (field.node.Tag() == "!" || !YAML::convert<bool>::decode(field.node, value)) {
    fail(field, "expected true or false, got '" + s + "'");
  }
  return value;
}

std::string FieldReader::text(const Field& field) const {
  const std::string s = scalar(field, "a string");
  if (s.find_first_of("\n\r\t") != std::string::npos)
    fail(field, "must be a single line without tabs");
  return s;
}

std::string FieldReader::choice(const Field& field, const std::vector<std::string>& choices) const {
  const std::string s = scalar(field, ("one of " + join(choices)).c_str());
  for (const std::string& c : choices) {
    if (s == c) return s;
  }
  fail(field, "unknown value '" + s + "' (allowed: " + join(choices) + ")");
}

std::vector<Field> FieldReader::sequence(const Field& field, size_t max_items,
                                         const std::string& what) const {
  const YAML::Node& n = field.node;
  if (!n.IsDefined() || n.IsNull()) return {};
  if (!n.IsSequence()) fail(field, "expected a list");
  if (n.size() > max_items) {
    fail(field,
         std::to_string(n.size()) + " " + what + " exceed the cap of " + std::to_string(max_items));
  }
  std::vector<Field> items;
  items.reserve(n.size());
  for (size_t i = 0; i < n.size(); ++i) {
    items.push_back({n[i], element_path(field.path, i), line_of(n[i], field.line)});
  }
  return items;
}

Eigen::Vector2d FieldReader::vec2(const Field& field) const {
  if (!field.node.IsSequence() || field.node.size() != 2) fail(field, "expected [x, y]");
  const std::vector<Field> items = sequence(field, 2, "values");
  return {number(items[0]), number(items[1])};
}

std::pair<Eigen::Vector3d, bool> FieldReader::vec2_or_3(const Field& field) const {
  const YAML::Node& n = field.node;
  if (!n.IsSequence() || (n.size() != 2 && n.size() != 3))
    fail(field, "expected [x, y] or [x, y, z]");
  const std::vector<Field> items = sequence(field, 3, "values");
  const double z = items.size() == 3 ? number(items[2]) : 0.0;
  return {{number(items[0]), number(items[1]), z}, items.size() == 3};
}

Eigen::Vector3d FieldReader::half_extents(const Field& field) const {
  if (!field.node.IsSequence()) return Eigen::Vector3d::Constant(positive(field));
  if (field.node.size() != 3) fail(field, "expected a number or [x, y, z]");
  const std::vector<Field> items = sequence(field, 3, "values");
  return {positive(items[0]), positive(items[1]), positive(items[2])};
}

std::pair<double, double> FieldReader::positive_range(const Field& field) const {
  if (!field.node.IsSequence()) {
    const double value = positive(field);
    return {value, value};
  }
  if (field.node.size() != 2) fail(field, "expected a number or [min, max]");
  const std::vector<Field> items = sequence(field, 2, "values");
  const double lo = positive(items[0]);
  const double hi = positive(items[1]);
  if (hi < lo)
    fail(field,
         "needs min <= max, got [" + items[0].node.Scalar() + ", " + items[1].node.Scalar() + "]");
  return {lo, hi};
}

MapFields::MapFields(const FieldReader& reader, const Field& field,
                     const std::vector<std::string>& allowed)
    : reader_(reader), field_(field) {
  const YAML::Node& n = field.node;
  if (!n.IsDefined() || n.IsNull()) return;  // an empty section: all defaults
  if (!n.IsMap()) reader.fail(field, "expected a mapping (key: value lines)");
  std::set<std::string> allowed_set(allowed.begin(), allowed.end());
  for (auto it = n.begin(); it != n.end(); ++it) {
    const int line = line_of(it->first, field.line);
    if (!it->first.IsScalar()) reader.fail(line, field.path, "keys must be plain names");
    const std::string key = it->first.Scalar();
    const std::string path = field.path.empty() ? key : field.path + "." + key;
    for (const Entry& e : entries_) {
      if (e.key == key) {
        reader.fail(line, path,
                    "duplicate key (first given at line " + std::to_string(e.value.line) + ")");
      }
    }
    if (allowed_set.count(key) == 0) {
      reader.fail(line, path, "unknown key '" + key + "' (allowed: " + join(allowed) + ")");
    }
    entries_.push_back({key, {it->second, path, line}});
  }
}

bool MapFields::has(const std::string& key) const { return get(key).has_value(); }

std::optional<Field> MapFields::get(const std::string& key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return e.value;
  }
  return std::nullopt;
}

Field MapFields::require(const std::string& key) const {
  if (auto f = get(key)) return *f;
  reader_.fail(field_, "missing required key '" + key + "'");
}

std::optional<double> MapFields::angle_rad(const std::string& base) const {
  const auto deg = get(base + "_deg");
  const auto rad = get(base + "_rad");
  if (deg && rad) reader_.fail(*rad, "give " + base + "_deg or " + base + "_rad, not both");
  if (deg) return reader_.number(*deg) * kPi / 180.0;
  if (rad) return reader_.number(*rad);
  return std::nullopt;
}

}  // namespace fleet::sim
