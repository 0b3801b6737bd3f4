#include "protocol/lcm_connection.h"

#include <stdexcept>

namespace fleet::protocol {

std::unique_ptr<lcm::LCM> open_lcm(const std::string& url) {
  auto lcm = std::make_unique<lcm::LCM>(url);
  if (!lcm->good()) {
    throw std::runtime_error("cannot open LCM on '" + url +
                             "' (is multicast available? try udpm://239.255.76.67:PORT?ttl=0)");
  }
  return lcm;
}

std::string sensors_channel(int robot_id) { return "FLEET_SENSORS_" + std::to_string(robot_id); }

std::string command_channel(int robot_id) { return "FLEET_COMMAND_" + std::to_string(robot_id); }

std::string sensors_batch_channel(int batch_first) { return "FLEET_SENSORS_BATCH_" + std::to_string(batch_first); }

std::string command_batch_channel(int batch_first) { return "FLEET_COMMAND_BATCH_" + std::to_string(batch_first); }

}  // namespace fleet::protocol
