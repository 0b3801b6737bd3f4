#include "protocol/lanes.h"

#include <stdexcept>

#include "protocol/lcm_connection.h"

namespace fleet::protocol {

std::string lane_url(const std::string& base_url, int offset) {
  if (offset == 0) return base_url;
  const std::optional<UdpmUrlParts> parts = split_udpm_url(base_url);
  if (!parts) return base_url;
  if (parts->port + offset > 65535) throw std::invalid_argument("LCM URL '" + base_url + "' has no room for its lanes");
  return "udpm://" + parts->host + ":" + std::to_string(parts->port + offset) +
         (parts->query.empty() ? "" : "?" + parts->query);
}

int max_lanes() { return lcm_provider_forced() ? kMaxLanesLcmProvider : kMaxLanes; }

int fds_per_url() { return lcm_provider_forced() ? kFdsPerUdpmInstance : kFdsPerDirectUdpm; }

int busiest_process_fds(int lanes) { return kFdsReserved + fds_per_url() * (lanes > 0 ? lanes + 2 : 1); }

std::vector<std::string> LaneLayout::all_urls(const std::string& base) const {
  std::vector<std::string> urls{control_url(base)};
  if (lanes > 0) {
    urls.push_back(world_url(base));
    for (int lane = 0; lane < lanes; ++lane) urls.push_back(lane_url(base, 2 + lane));
  }
  return urls;
}

Bus& LcmGroup::at(const std::string& url) {
  for (size_t i = 0; i < urls_.size(); ++i) {
    if (urls_[i] == url) return *instances_[i];
  }
  instances_.push_back(std::make_unique<Bus>(url));
  urls_.push_back(url);
  fds_.push_back({instances_.back()->getFileno(), POLLIN, 0});
  return *instances_.back();
}

int LcmGroup::wait(int timeout_ms) { return poll(fds_.data(), fds_.size(), timeout_ms); }

int LcmGroup::handle_timeout(int timeout_ms) {
  const int ready = wait(timeout_ms);
  if (ready <= 0) return ready;
  int handled = 0;
  for (size_t i = 0; i < fds_.size(); ++i) {
    if ((fds_[i].revents & POLLIN) != 0 && instances_[i]->handle() == 0) ++handled;
  }
  return handled;
}

}  // namespace fleet::protocol
