#include "sim/runner/summary_file.h"

#include <cerrno>
#include <cstring>

#include <nlohmann/json.hpp>

namespace fleet::sim {

std::string write_summary_file(const std::string& path, const std::string& json) {
  const std::string tmp = path + ".tmp";
  const auto failed = [&tmp](const std::string& file, int error) {
    std::remove(tmp.c_str());
    return file + ": " + std::strerror(error != 0 ? error : EIO);
  };
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) return failed(tmp, errno);
  const bool written = std::fwrite(json.data(), 1, json.size(), f) == json.size() && std::fflush(f) == 0;
  const int write_error = errno;
  if (std::fclose(f) != 0 || !written) return failed(tmp, written ? errno : write_error);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return failed(path, errno);
  return "";
}

std::string summary_line(const std::string& json) { return "summary " + nlohmann::json::parse(json).dump() + "\n"; }

bool save_summary(const std::string& path, const std::string& json, std::FILE* out, std::FILE* errors) {
  const std::string error = write_summary_file(path, json);
  if (error.empty()) return true;
  std::fprintf(errors, "fleet-sim: cannot write the summary: %s\n", error.c_str());
  std::fputs(summary_line(json).c_str(), out);
  std::fflush(out);
  return false;
}

}  // namespace fleet::sim
