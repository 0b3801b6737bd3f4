// The file side of scenarios: reading a file, resolving built-in names.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "sim/scenario/scenario_parser.h"

namespace fleet::sim {
namespace {

namespace fs = std::filesystem;

// Far above any real scenario (10000 robots and 100000 listed boxes are ~10 MiB).
constexpr std::uintmax_t kMaxFileBytes = 64ull * 1024 * 1024;

bool is_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

bool looks_like_path(const std::string& s) {
  const auto ends_with = [&](const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return s.find('/') != std::string::npos || ends_with(".yaml") || ends_with(".yml");
}

}  // namespace

Scenario load_scenario_file(const std::string& path) {
  return load_scenario_file(path, std::nullopt);
}

Scenario load_scenario_file(const std::string& path, std::optional<uint64_t> seed_override) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw ScenarioError(path, 0, "", "is a directory, not a scenario file");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) {
    throw ScenarioError(path, 0, "",
                        "is " + std::to_string(size / (1024 * 1024)) + " MiB, over the cap of " +
                            std::to_string(kMaxFileBytes / (1024 * 1024)) +
                            " MiB for a scenario file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ScenarioError(path, 0, "", "cannot open the scenario file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(path, 0, "", "cannot read the scenario file");
  return parse_scenario(text.str(), path, seed_override);
}

std::vector<std::string> builtin_scenario_names(const std::string& scenarios_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(scenarios_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    if (p.extension() == ".yaml" && is_file(p)) names.push_back(p.stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_scenario_path(const std::string& name_or_path,
                                  const std::string& scenarios_dir) {
  if (name_or_path.empty())
    throw ScenarioError("scenario", 0, "", "no scenario name or path given");
  if (!looks_like_path(name_or_path)) {
    const fs::path builtin = fs::path(scenarios_dir) / (name_or_path + ".yaml");
    if (is_file(builtin)) return builtin.string();
  }
  if (is_file(name_or_path)) return name_or_path;
  std::string names;
  for (const std::string& n : builtin_scenario_names(scenarios_dir))
    names += (names.empty() ? "" : ", ") + n;
  if (names.empty()) names = "none found in " + scenarios_dir;
  const std::string what =
      looks_like_path(name_or_path) ? "no such scenario file" : "unknown scenario";
  throw ScenarioError(name_or_path, 0, "", what + " (built-in: " + names + ")");
}

}  // namespace fleet::sim
