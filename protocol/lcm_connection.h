// Opening LCM with an actionable error, and the default URL convention.
#pragma once

#include <memory>
#include <string>

#include <lcm/lcm-cpp.hpp>

namespace fleet::protocol {

// udpm on the host-local multicast group, ttl=0: traffic never leaves the host.
inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

// Opens LCM on `url`; throws std::runtime_error naming the URL when it fails.
std::unique_ptr<lcm::LCM> open_lcm(const std::string& url);

// The robot-suffixed channel names (docs/architecture.md, "Lockstep protocol").
std::string sensors_channel(int robot_id);
std::string command_channel(int robot_id);
// A batched agent's channels (hello_t.batch_first), on the lane of that robot.
std::string sensors_batch_channel(int batch_first);
std::string command_batch_channel(int batch_first);
inline constexpr const char* kWorldChannel = "FLEET_WORLD";
inline constexpr const char* kSceneChannel = "FLEET_SCENE";  // on the FLEET_WORLD lane
inline constexpr const char* kEventsChannel = "FLEET_EVENTS";
inline constexpr const char* kHelloChannel = "FLEET_HELLO";
inline constexpr const char* kControlChannel = "FLEET_CONTROL";

}  // namespace fleet::protocol
