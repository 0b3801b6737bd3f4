#include "protocol/key_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fleet::protocol {

Bytes read_key_file(const std::string& path) {
  const std::string what = "--auth-key " + path + ": ";
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw std::invalid_argument(what + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) throw std::invalid_argument(what + "not a regular file");
  const std::string mode = key_mode_problem(static_cast<unsigned>(info.st_mode));
  if (!mode.empty()) throw std::invalid_argument(what + mode);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::invalid_argument(what + "cannot read it");
  try {
    return parse_secret(text.str());
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(what + error.what());
  }
}

}  // namespace fleet::protocol
