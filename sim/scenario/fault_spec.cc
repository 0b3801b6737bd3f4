#include "sim/scenario/fault_spec.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace fleet::sim {
namespace {

constexpr int64_t kMaxTick = int64_t{1} << 40;
constexpr int64_t kMaxDelayTicks = 1000000;

[[noreturn]] void fail(const std::string& text, const std::string& what) {
  throw std::invalid_argument("fault '" + text + "': " + what);
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t end = text.find(sep, start);
    parts.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

bool parse_int(const std::string& s, int64_t* out) {
  if (s.empty() || s.size() > 18) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  *out = std::strtoll(s.c_str(), nullptr, 10);
  return true;
}

int64_t tick_value(const std::string& text, const std::string& s, const char* what) {
  int64_t value = 0;
  if (!parse_int(s, &value) || value > kMaxTick) {
    fail(text, std::string(what) + " must be a tick number (an integer >= 0), got '" + s + "'");
  }
  return value;
}

double percent_value(const std::string& text, const std::string& s) {
  if (s.size() < 2 || s.back() != '%') fail(text, "the fraction must be a percentage like 5%, got '" + s + "'");
  const std::string number = s.substr(0, s.size() - 1);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(number.c_str(), &end);
  if (end != number.c_str() + number.size() || errno != 0 || !std::isfinite(value) || number.find_first_of("xXnN") != std::string::npos) {
    fail(text, "the fraction must be a percentage like 5%, got '" + s + "'");
  }
  if (value <= 0.0 || value > 100.0) fail(text, "the percentage must be in (0, 100], got '" + s + "'");
  return value / 100.0;
}

std::string glob_value(const std::string& text, const std::string& s) {
  if (s.empty()) fail(text, "no channel given");
  for (char c : s) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '*' || c == '?';
    if (!ok) fail(text, "a channel is upper-case letters, digits, '_' and the wildcards '*' '?', got '" + s + "'");
  }
  if (!glob_matches(s, "FLEET_SENSORS_0") && !glob_matches(s, "FLEET_COMMAND_0") &&
      s.rfind("FLEET_SENSORS_", 0) != 0 && s.rfind("FLEET_COMMAND_", 0) != 0) {
    fail(text, "only FLEET_SENSORS_<id> and FLEET_COMMAND_<id> channels can be faulted, got '" + s + "'");
  }
  return s;
}

int robot_value(const std::string& text, const std::string& s) {
  int64_t value = 0;
  if (!parse_int(s, &value) || value > 1000000) fail(text, "the robot must be a robot id (an integer >= 0), got '" + s + "'");
  return static_cast<int>(value);
}

void expect_parts(const std::string& text, const std::vector<std::string>& parts, size_t n, const char* form) {
  if (parts.size() != n) fail(text, std::string("expected ") + form);
}

}  // namespace

bool glob_matches(const std::string& glob, const std::string& name) {
  size_t g = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (g < glob.size() && (glob[g] == '?' || glob[g] == name[n])) {
      ++g;
      ++n;
    } else if (g < glob.size() && glob[g] == '*') {
      star = g++;
      mark = n;
    } else if (star != std::string::npos) {
      g = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (g < glob.size() && glob[g] == '*') ++g;
  return g == glob.size();
}

const char* fault_kind_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::kDrop: return "drop";
    case FaultKind::kDelay: return "delay";
    case FaultKind::kDuplicate: return "duplicate";
    case FaultKind::kReorder: return "reorder";
    case FaultKind::kFreeze: return "freeze";
    case FaultKind::kKill: return "kill";
  }
  return "?";
}

FaultSpec parse_fault_spec(const std::string& text) {
  FaultSpec spec;
  spec.text = text;
  const std::vector<std::string> parts = split(text, ':');
  const std::string& kind = parts[0];
  if (kind == "drop" || kind == "duplicate" || kind == "reorder") {
    expect_parts(text, parts, 3, (kind + ":CHANNEL:P%").c_str());
    spec.kind = kind == "drop" ? FaultKind::kDrop : kind == "duplicate" ? FaultKind::kDuplicate : FaultKind::kReorder;
    spec.channel_glob = glob_value(text, parts[1]);
    spec.probability = percent_value(text, parts[2]);
  } else if (kind == "delay") {
    expect_parts(text, parts, 4, "delay:CHANNEL:TICKS:P%");
    spec.kind = FaultKind::kDelay;
    spec.channel_glob = glob_value(text, parts[1]);
    int64_t ticks = 0;
    if (!parse_int(parts[2], &ticks) || ticks < 1 || ticks > kMaxDelayTicks) {
      fail(text, "the delay must be a whole number of ticks >= 1, got '" + parts[2] + "'");
    }
    spec.delay_ticks = ticks;
    spec.probability = percent_value(text, parts[3]);
  } else if (kind == "freeze") {
    expect_parts(text, parts, 3, "freeze:ROBOT:A-B");
    spec.kind = FaultKind::kFreeze;
    spec.robot_id = robot_value(text, parts[1]);
    const std::vector<std::string> range = split(parts[2], '-');
    if (range.size() != 2) fail(text, "the ticks must be A-B, got '" + parts[2] + "'");
    spec.from_tick = tick_value(text, range[0], "A");
    spec.to_tick = tick_value(text, range[1], "B");
    if (spec.to_tick <= spec.from_tick) fail(text, "B must come after A, got " + parts[2]);
  } else if (kind == "kill") {
    if (parts.size() != 3 && parts.size() != 4) fail(text, "expected kill:ROBOT:A or kill:ROBOT:A:restart=B");
    spec.kind = FaultKind::kKill;
    spec.robot_id = robot_value(text, parts[1]);
    spec.from_tick = tick_value(text, parts[2], "A");
    if (parts.size() == 4) {
      const std::string key = "restart=";
      if (parts[3].rfind(key, 0) != 0) fail(text, "expected restart=B after the tick, got '" + parts[3] + "'");
      spec.to_tick = tick_value(text, parts[3].substr(key.size()), "the restart tick");
      if (spec.to_tick <= spec.from_tick) fail(text, "the restart tick must come after the kill tick");
    }
  } else {
    fail(text, "unknown kind '" + kind + "' (drop, delay, duplicate, reorder, freeze, kill)");
  }
  return spec;
}

void check_faults_for_run(const std::vector<FaultSpec>& faults, int robot_count) {
  for (size_t i = 0; i < faults.size(); ++i) {
    const FaultSpec& f = faults[i];
    if (f.is_message_fault()) {
      bool any = false;
      for (int id = 0; id < robot_count && !any; ++id) {
        any = glob_matches(f.channel_glob, "FLEET_SENSORS_" + std::to_string(id)) ||
              glob_matches(f.channel_glob, "FLEET_COMMAND_" + std::to_string(id));
      }
      if (!any) {
        fail(f.text, "no channel of this run matches " + f.channel_glob + " (robots 0.." +
                         std::to_string(robot_count - 1) + ")");
      }
      continue;
    }
    if (f.robot_id >= robot_count) {
      fail(f.text, "no robot " + std::to_string(f.robot_id) + " in this run (robots 0.." +
                       std::to_string(robot_count - 1) + ")");
    }
    for (size_t j = 0; j < i; ++j) {
      const FaultSpec& g = faults[j];
      if (g.is_message_fault() || g.robot_id != f.robot_id) continue;
      // A kill without restart takes the robot for good; with one, until B.
      const auto end = [](const FaultSpec& s) { return s.to_tick < 0 ? kMaxTick + 1 : s.to_tick; };
      if (f.from_tick < end(g) && g.from_tick < end(f)) {
        fail(f.text, "overlaps '" + g.text + "' on robot " + std::to_string(f.robot_id));
      }
    }
  }
}

}  // namespace fleet::sim
