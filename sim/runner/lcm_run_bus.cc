#include "sim/runner/lcm_run_bus.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "protocol/lcm_connection.h"

namespace fleet::sim {

int command_channel_robot_id(const std::string& channel) {
  const std::string prefix = "FLEET_COMMAND_";
  if (channel.compare(0, prefix.size(), prefix) != 0) return -1;
  try {
    return std::stoi(channel.substr(prefix.size()));
  } catch (const std::exception&) {
    return -1;
  }
}

LcmRunBus::LcmRunBus(const std::string& base_url, const protocol::LaneLayout& layout, int robot_count,
                     protocol::MessageAuth auth)
    : auth_(std::move(auth)) {
  control_ = &lcm_.at(layout.control_url(base_url));
  world_lane_ = &lcm_.at(layout.world_url(base_url));
  auto hear_hellos = [this](protocol::Bus* lane) {
    hello_lanes_.push_back(std::make_unique<HelloLane>(HelloLane{this, lane}));
    lane->subscribeFunction(protocol::kHelloChannel, &LcmRunBus::on_hello_at, hello_lanes_.back().get());
  };
  hear_hellos(control_);
  std::vector<std::string> lane_urls;
  for (int id = 0; id < robot_count; ++id) {
    const std::string url = layout.robot_url(base_url, id);
    const bool new_lane = std::find(lane_urls.begin(), lane_urls.end(), url) == lane_urls.end();
    robot_lane_.push_back(&lcm_.at(url));
    if (new_lane) {
      lane_urls.push_back(url);
      robot_lane_.back()->subscribe("FLEET_COMMAND_[0-9]+", &LcmRunBus::on_command, this);
      robot_lane_.back()->subscribe("FLEET_COMMAND_BATCH_[0-9]+", &LcmRunBus::on_command_batch, this);
      if (robot_lane_.back() != control_) hear_hellos(robot_lane_.back());
    }
  }
  batch_of_.assign(static_cast<size_t>(robot_count), -1);
  pending_.resize(static_cast<size_t>(robot_count));
}

template <class Message>
void LcmRunBus::send(protocol::Bus* lane, const std::string& channel, const Message& msg) {
  if (!auth_.enabled()) {
    lane->publish(channel, &msg);
    return;
  }
  auth_.sign_message(channel, msg, signed_);
  lane->publish(channel, signed_.data(), static_cast<unsigned int>(signed_.size()));
}

void LcmRunBus::publish_sensors(const fleet::robot_sensors_t& msg) {
  const size_t id = static_cast<size_t>(msg.robot_id);
  const int first = batch_of_.at(id);
  if (first < 0) {
    send(robot_lane_.at(id), protocol::sensors_channel(msg.robot_id), msg);
    return;
  }
  fleet::sensors_batch_t& batch = pending_[static_cast<size_t>(first)];
  if (batch.sensors.empty()) {
    pending_batches_.push_back(first);
    batch.utime = msg.utime;
    batch.run_id = msg.run_id;
    batch.tick = msg.tick;
    batch.batch_first = first;
  }
  batch.sensors.push_back(msg);
}

// A batch goes when the coordinator starts waiting: after every sensor message of the tick (or re-send).
void LcmRunBus::flush_batches() {
  for (int first : pending_batches_) {
    fleet::sensors_batch_t& batch = pending_[static_cast<size_t>(first)];
    batch.num_sensors = static_cast<int32_t>(batch.sensors.size());
    send(robot_lane_[static_cast<size_t>(first)], protocol::sensors_batch_channel(first), batch);
    batch.sensors.clear();  // keeps its capacity
  }
  pending_batches_.clear();
}

void LcmRunBus::publish_world(const fleet::world_state_t& msg) { send(world_lane_, protocol::kWorldChannel, msg); }

void LcmRunBus::publish_scene(const fleet::scene_t& msg) { send(world_lane_, protocol::kSceneChannel, msg); }

void LcmRunBus::publish_event(const fleet::fleet_event_t& msg) { send(control_, protocol::kEventsChannel, msg); }

void LcmRunBus::publish_control(const fleet::run_control_t& msg) {
  const bool answer = msg.kind == fleet::run_control_t::WELCOME || msg.kind == fleet::run_control_t::REFUSE;
  send(answer && answer_lane_ != nullptr ? answer_lane_ : control_, protocol::kControlChannel, msg);
}

void LcmRunBus::wait(int timeout_ms, RunInbox& inbox) {
  flush_batches();
  inbox_ = &inbox;
  lcm_.handle_timeout(timeout_ms);
  inbox_ = nullptr;
}

int LcmRunBus::verified_size(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
  const int size = static_cast<int>(buffer->data_size);
  if (!auth_.enabled()) return size;
  const auto payload = auth_.verify(channel, static_cast<const uint8_t*>(buffer->data), buffer->data_size);
  if (!payload) {
    inbox_->on_bad_signature();
    return -1;
  }
  return static_cast<int>(*payload);
}

void LcmRunBus::on_hello_at(const lcm::ReceiveBuffer* buffer, const std::string& channel, HelloLane* at) {
  at->bus->on_hello(buffer, channel, at->lane);
}

void LcmRunBus::on_hello(const lcm::ReceiveBuffer* buffer, const std::string& channel, protocol::Bus* lane) {
  if (inbox_ == nullptr) return;
  const int size = verified_size(buffer, channel);
  if (size < 0) return;
  fleet::hello_t hello;
  if (hello.decode(buffer->data, 0, size) < 0) {
    inbox_->on_undecodable();
    return;
  }
  // A batched agent's robots get their sensors in one message (the batch must lie
  // inside the run; the coordinator judges the hello itself).
  const int n = static_cast<int>(batch_of_.size());
  if (hello.batch_count > 0 && hello.robot_id >= 0 && hello.robot_id < n && hello.batch_first >= 0 &&
      hello.batch_first <= hello.robot_id && hello.robot_id < hello.batch_first + hello.batch_count) {
    batch_of_[static_cast<size_t>(hello.robot_id)] = hello.batch_first;
  } else if (hello.robot_id >= 0 && hello.robot_id < n && hello.batch_count == 0) {
    batch_of_[static_cast<size_t>(hello.robot_id)] = -1;  // a rejoining single agent
  }
  answer_lane_ = lane;  // the coordinator answers within on_hello
  inbox_->on_hello(hello);
  answer_lane_ = nullptr;
}

void LcmRunBus::on_command_batch(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
  if (inbox_ == nullptr) return;
  const int size = verified_size(buffer, channel);
  if (size < 0) return;
  fleet::commands_batch_t batch;
  if (batch.decode(buffer->data, 0, size) < 0) {
    inbox_->on_undecodable();
    return;
  }
  for (const fleet::robot_command_t& command : batch.commands) inbox_->on_command(command, command.robot_id);
}

void LcmRunBus::on_command(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
  if (inbox_ == nullptr) return;
  const int size = verified_size(buffer, channel);
  if (size < 0) return;
  fleet::robot_command_t command;
  if (command.decode(buffer->data, 0, size) < 0) {
    inbox_->on_undecodable();
    return;
  }
  inbox_->on_command(command, command_channel_robot_id(channel));
}

}  // namespace fleet::sim
