// Reading an --auth-key file (message_auth.h): a hex or raw secret of at least
// 32 bytes that only its owner may read. The I/O half; the rules are pure.
#pragma once

#include <string>

#include "protocol/message_auth.h"

namespace fleet::protocol {

// The file's secret. Throws std::invalid_argument with one line naming the
// file: missing or unreadable, readable by group or others, too short.
Bytes read_key_file(const std::string& path);

}  // namespace fleet::protocol
