// Signed messages with real processes (docs/reliability.md, "Signed
// messages"): a keyed run reaches its goals; forged, wrongly signed and
// replayed commands change nothing and are counted; an agent with another key
// or none cannot join; a bad key file is one line and exit 2.
#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <thread>

#include <fleet/robot_command_t.hpp>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "protocol/message_auth.h"
#include "tests/integration/fleet_run.h"

namespace fleet::testing {
namespace {

std::string write_key(const std::string& dir, const std::string& name, const std::string& text, unsigned mode) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  ::chmod(path.c_str(), mode);
  return path;
}

const std::string kKeyText = "00112233445566778899aabbccddeeff00112233445566778899aabbccddeeff\n";
const std::string kOtherKeyText = "ffeeddccbbaa99887766554433221100ffeeddccbbaa99887766554433221100\n";

protocol::Bytes secret_of(const std::string& text) { return protocol::parse_secret(text); }

// Every FLEET_COMMAND_0 message of `run` that carries the run's signature, as sent.
class CommandTap {
 public:
  CommandTap(const std::string& url, const std::string& run_id) : lcm_(url), auth_(secret_of(kKeyText), run_id) {
    lcm_.subscribe("FLEET_COMMAND_0", &CommandTap::on_command, this);
  }
  lcm::LCM& lcm() { return lcm_; }
  std::vector<protocol::Bytes> taken() {
    std::lock_guard<std::mutex> lock(mutex_);
    return taken_;
  }

 private:
  void on_command(const lcm::ReceiveBuffer* buffer, const std::string& channel) {
    const auto* data = static_cast<const uint8_t*>(buffer->data);
    if (!auth_.verify(channel, data, buffer->data_size)) return;  // the forger's own
    std::lock_guard<std::mutex> lock(mutex_);
    taken_.emplace_back(data, data + buffer->data_size);
  }
  lcm::LCM lcm_;
  protocol::MessageAuth auth_;
  std::mutex mutex_;
  std::vector<protocol::Bytes> taken_;
};

TEST(Auth, ForgedWronglySignedAndOtherRunsCommandsChangeNothingAndAreCounted) {
  const std::string keys = fresh_dir("auth_keys");
  const std::string key = write_key(keys, "fleet.key", kKeyText, 0600);
  RunSpec spec{"empty"};
  spec.sim_args = {"--auth-key", key};
  spec.agent_args = {"--auth-key", key};

  FleetRun clean("auth_clean", spec);
  CommandTap clean_tap(clean.url(), clean.run_id());
  std::atomic<bool> stop{false};
  std::thread listen([&] {
    while (!stop) clean_tap.lcm().handleTimeout(5);
  });
  clean.start();
  const int clean_code = clean.finish();
  stop = true;
  listen.join();
  ASSERT_EQ(clean_code, 0);
  const auto clean_summary = clean.summary();
  EXPECT_EQ(clean_summary["outcome"], "all_reached") << clean_summary.dump(2);
  EXPECT_EQ(clean_summary["rejected_messages"]["bad_signature"], 0) << clean_summary.dump(2);
  const std::vector<protocol::Bytes> other_run = clean_tap.taken();
  ASSERT_GT(other_run.size(), 10u);

  FleetRun attacked("auth_attacked", spec);
  CommandTap tap(attacked.url(), attacked.run_id());
  const protocol::MessageAuth wrong_key(secret_of(kOtherKeyText), attacked.run_id());
  stop = false;
  std::thread attack([&] {
    protocol::Bytes forged_bytes;
    size_t round = 0;
    while (!stop) {
      while (tap.lcm().handleTimeout(1) > 0) {
      }
      const std::vector<protocol::Bytes> seen = tap.taken();
      int64_t next_tick = 0;
      if (!seen.empty()) {
        fleet::robot_command_t last;
        last.decode(seen.back().data(), 0, static_cast<int>(seen.back().size()));
        next_tick = last.tick + 1;
      }
      // What an unkeyed world would apply: this run, this robot, the tick it waits for.
      fleet::robot_command_t forged;
      forged.run_id = attacked.run_id();
      forged.robot_id = 0;
      forged.tick = next_tick;
      forged.forward_force_n = -400.0;
      forged.turn_force_n = 400.0;
      forged.behavior = fleet::robot_command_t::BEHAVIOR_STOP;
      tap.lcm().publish("FLEET_COMMAND_0", &forged);                       // unsigned
      wrong_key.sign_message("FLEET_COMMAND_0", forged, forged_bytes);     // signed with another key
      tap.lcm().publish("FLEET_COMMAND_0", forged_bytes.data(), static_cast<unsigned>(forged_bytes.size()));
      const protocol::Bytes& old = other_run[round % other_run.size()];     // another run's, signed
      tap.lcm().publish("FLEET_COMMAND_0", old.data(), static_cast<unsigned>(old.size()));
      ++round;  // no pause: a lockstep tick of this scene takes about 0.1 ms
    }
  });
  attacked.start();
  const int attacked_code = attacked.finish();
  stop = true;
  attack.join();
  ASSERT_EQ(attacked_code, 0);
  const auto summary = attacked.summary();
  EXPECT_EQ(summary["outcome"], "all_reached") << summary.dump(2);
  const auto& rejected = summary["rejected_messages"];
  EXPECT_GT(rejected["bad_signature"].get<int>(), 0) << rejected.dump();
  EXPECT_EQ(rejected["foreign_run"], 0) << "another run's commands fail the signature first: " << rejected.dump();

  const auto a = world_frames_without_run_id(clean.log_path());
  const auto b = world_frames_without_run_id(attacked.log_path());
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "tick " << i;

  // Signing changes no frame: the same run without a key.
  FleetRun keyless("auth_keyless", RunSpec{"empty"});
  keyless.start();
  ASSERT_EQ(keyless.finish(), 0);
  const auto c = world_frames_without_run_id(keyless.log_path());
  ASSERT_EQ(a.size(), c.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], c[i]) << "tick " << i;
  EXPECT_TRUE(attacked.leftovers().empty());
}

// Realtime, so the run lasts long enough for many replays: a command copied off
// the wire verifies, but its tick has been applied.
TEST(Auth, ReplayedCommandsOfEarlierTicksAreRejectedAsStale) {
  const std::string keys = fresh_dir("auth_replay_keys");
  const std::string key = write_key(keys, "fleet.key", kKeyText, 0600);
  RunSpec spec{"empty"};
  spec.sim_args = {"--auth-key", key, "--mode", "realtime", "--max-time", "2"};
  spec.agent_args = {"--auth-key", key};
  FleetRun run("auth_replay", spec);
  CommandTap tap(run.url(), run.run_id());
  std::atomic<bool> stop{false};
  std::thread replay([&] {
    size_t round = 0;
    while (!stop) {
      while (tap.lcm().handleTimeout(1) > 0) {
      }
      const std::vector<protocol::Bytes> seen = tap.taken();
      if (seen.size() > 3) {
        const protocol::Bytes& old = seen[round++ % (seen.size() - 3)];
        tap.lcm().publish("FLEET_COMMAND_0", old.data(), static_cast<unsigned>(old.size()));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  run.start();
  const int code = run.finish();
  stop = true;
  replay.join();
  ASSERT_EQ(code, 0);
  const auto summary = run.summary();
  EXPECT_EQ(summary["outcome"], "timeout") << summary.dump(2);
  EXPECT_GT(summary["robots"][0]["path_length_m"].get<double>(), 0.0);
  EXPECT_GT(summary["rejected_messages"]["stale_tick"].get<int>(), 20) << summary["rejected_messages"].dump();
  EXPECT_TRUE(run.leftovers().empty());
}

// fleet-agent --ids: the batched sensor and command messages are signed too.
TEST(Auth, ABatchedAgentSignsAndVerifiesItsBatches) {
  const std::string keys = fresh_dir("auth_batched_keys");
  const std::string key = write_key(keys, "fleet.key", kKeyText, 0600);
  RunSpec spec{"swap_2", 2, {"--auth-key", key, "--max-time", "10"}};
  spec.skip_agents = {0, 1};
  FleetRun run("auth_batched", spec);
  run.start();
  std::vector<std::string> argv = run.agent_command(0);
  const auto id = std::find(argv.begin(), argv.end(), "--id");
  ASSERT_NE(id, argv.end());
  *id = "--ids";
  *(id + 1) = "0-1";
  argv.insert(argv.end(), {"--auth-key", key});
  Child agent(argv, run.dir() + "/logs/agent-0-1.log");
  ASSERT_EQ(run.finish(), 0);
  EXPECT_EQ(agent.wait_for(10.0).value_or(-1), 0) << read_file(run.dir() + "/logs/agent-0-1.log");
  const auto summary = run.summary();
  EXPECT_EQ(summary["rejected_messages"]["bad_signature"], 0) << summary.dump(2);
  EXPECT_GT(summary["robots"][0]["path_length_m"].get<double>(), 1.0) << summary.dump(2);
  EXPECT_GT(summary["robots"][1]["path_length_m"].get<double>(), 1.0) << summary.dump(2);
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Auth, AnAgentWithAnotherKeyCannotJoinAndSaysWhyAfterItsWait) {
  const std::string keys = fresh_dir("auth_wrong_key_files");
  RunSpec spec{"empty"};
  spec.sim_args = {"--auth-key", write_key(keys, "world.key", kKeyText, 0600), "--hello-timeout", "3"};
  spec.agent_args = {"--auth-key", write_key(keys, "agent.key", kOtherKeyText, 0600), "--wait-timeout", "3"};
  FleetRun run("auth_wrong_key", spec);
  run.start();
  EXPECT_NE(run.finish(), 0) << "no agent joined";
  EXPECT_EQ(run.agent_exit_codes().at(0), 1);
  const std::string log = read_file(run.dir() + "/logs/agent-0.log");
  EXPECT_NE(log.find("no world answered within 3 s"), std::string::npos) << log;
  EXPECT_NE(log.find("had a bad signature: is --auth-key the world's key file?"), std::string::npos) << log;
  EXPECT_GT(run.summary()["rejected_messages"]["bad_signature"].get<int>(), 0) << "its hellos";
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Auth, AnAgentWithoutAKeyIsToldTheRunSignsItsMessages) {
  const std::string keys = fresh_dir("auth_no_key_files");
  RunSpec spec{"empty"};
  spec.sim_args = {"--auth-key", write_key(keys, "world.key", kKeyText, 0600), "--hello-timeout", "3"};
  FleetRun run("auth_no_key", spec);
  run.start();
  EXPECT_NE(run.finish(), 0) << "no agent joined";
  EXPECT_EQ(run.agent_exit_codes().at(0), 2);
  const std::string log = read_file(run.dir() + "/logs/agent-0.log");
  EXPECT_NE(log.find("signs its messages: start the agent with --auth-key FILE"), std::string::npos) << log;
  EXPECT_TRUE(run.leftovers().empty());
}

TEST(Auth, ABadKeyFileIsOneLineAndExit2FromEachExecutable) {
  const std::string dir = fresh_dir("auth_bad_files");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir + "/missing.key", "No such file or directory"},
      {write_key(dir, "short.key", "00112233\n", 0600), "the secret has 4 bytes, at least 32 needed"},
      {write_key(dir, "open.key", kKeyText, 0644), "mode 0644 lets group or others read it"},
  };
  for (const auto& [path, problem] : cases) {
    const std::vector<std::vector<std::string>> commands = {
        {sim_binary(), "--scenario", scenario_file("empty"), "--auth-key", path},
        {agent_binary(), "--id", "0", "--auth-key", path},
    };
    for (const auto& argv : commands) {
      const std::string log = dir + "/out.log";
      Child child(argv, log);
      EXPECT_EQ(child.wait_for(10.0).value_or(-1), 2) << argv[0] << " " << path;
      const std::string out = read_file(log);
      EXPECT_NE(out.find(": --auth-key " + path + ": " + problem), std::string::npos) << out;
      EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    }
  }
}

}  // namespace
}  // namespace fleet::testing
