#include "tools/log/log_reader.h"

#include <filesystem>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fleet/world_state_t.hpp>

#include "tests/render/test_log.h"

namespace fleet::log {
namespace {

using ::testing::HasSubstr;
using test::RawEvent;

class LogReaderTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("log-reader"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  // Ten events of growing size on two channels.
  static std::vector<RawEvent> ten_events() {
    std::vector<RawEvent> events;
    for (int i = 0; i < 10; ++i) {
      RawEvent event{1000 + i, i % 2 == 0 ? "EVEN" : "ODD", {}};
      for (int b = 0; b <= i * 3; ++b) event.data.push_back(static_cast<uint8_t>(b + i));
      events.push_back(event);
    }
    return events;
  }

  static std::vector<LogEvent> read_all(LogReader& reader) {
    std::vector<LogEvent> events;
    LogEvent event;
    while (reader.next(event)) events.push_back(event);
    return events;
  }

  std::string dir_;
};

TEST_F(LogReaderTest, ReadsEveryEventBackInOrder) {
  const auto written = ten_events();
  test::write_log(path("ok.lcmlog"), written);
  LogReader reader(path("ok.lcmlog"));
  const auto events = read_all(reader);
  ASSERT_EQ(events.size(), written.size());
  for (size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].event_number, static_cast<int64_t>(i));
    EXPECT_EQ(events[i].timestamp_us, written[i].timestamp_us);
    EXPECT_EQ(events[i].channel, written[i].channel);
    EXPECT_EQ(events[i].data, written[i].data);
  }
  EXPECT_EQ(reader.report().events_read, 10);
  EXPECT_EQ(reader.report().bytes_skipped, 0);
  EXPECT_FALSE(reader.report().truncated);
  EXPECT_EQ(reader.report().problem, "");
  LogEvent extra;
  EXPECT_FALSE(reader.next(extra)) << "stays at the end";
}

TEST_F(LogReaderTest, MissingFileThrowsWithPathAndReason) {
  try {
    LogReader reader(path("absent.lcmlog"));
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()),
              "cannot open log '" + path("absent.lcmlog") + "': No such file or directory");
  }
}

TEST_F(LogReaderTest, DirectoryIsNotALog) {
  EXPECT_THROW(LogReader reader(dir_), std::runtime_error);
}

TEST_F(LogReaderTest, EmptyFileHasNoEventsAndNoProblem) {
  test::write_bytes(path("empty.lcmlog"), {});
  LogReader reader(path("empty.lcmlog"));
  EXPECT_TRUE(read_all(reader).empty());
  EXPECT_EQ(reader.report().events_read, 0);
  EXPECT_FALSE(reader.report().truncated);
  EXPECT_EQ(reader.report().problem, "");
}

TEST_F(LogReaderTest, CutInsideTheLastEventKeepsThePrefixAndSaysTruncated) {
  test::write_log(path("full.lcmlog"), ten_events());
  auto bytes = test::read_bytes(path("full.lcmlog"));
  bytes.resize(bytes.size() - 5);  // the last event loses the end of its payload
  test::write_bytes(path("cut.lcmlog"), bytes);

  LogReader reader(path("cut.lcmlog"));
  EXPECT_EQ(read_all(reader).size(), 9u);
  EXPECT_TRUE(reader.report().truncated);
  EXPECT_EQ(reader.report().bytes_skipped, 0);
  EXPECT_THAT(reader.report().problem, HasSubstr("incomplete event"));
}

TEST_F(LogReaderTest, CutInsideAHeaderIsTruncatedToo) {
  test::write_log(path("full.lcmlog"), ten_events());
  const auto full = test::read_bytes(path("full.lcmlog"));
  const auto written = ten_events();
  test::write_log(path("nine.lcmlog"), {written.begin(), written.begin() + 9});
  auto bytes = test::read_bytes(path("nine.lcmlog"));
  const size_t nine_size = bytes.size();
  bytes.insert(bytes.end(), full.begin() + static_cast<long>(nine_size),
               full.begin() + static_cast<long>(nine_size) + 10);  // magic + 6 header bytes
  test::write_bytes(path("cut.lcmlog"), bytes);

  LogReader reader(path("cut.lcmlog"));
  EXPECT_EQ(read_all(reader).size(), 9u);
  EXPECT_TRUE(reader.report().truncated);
}

// lcm 1.3.1 checks that the next event's magic follows each event and refuses
// the event when it does not, so garbage costs the event before it as well.
TEST_F(LogReaderTest, GarbageBetweenEventsIsSkippedAndCounted) {
  const auto written = ten_events();
  test::write_log(path("a.lcmlog"), {written.begin(), written.begin() + 4});
  test::write_log(path("b.lcmlog"), {written.begin() + 4, written.end()});
  auto bytes = test::read_bytes(path("a.lcmlog"));
  const std::vector<uint8_t> garbage(37, 0x5a);
  bytes.insert(bytes.end(), garbage.begin(), garbage.end());
  const auto tail = test::read_bytes(path("b.lcmlog"));
  bytes.insert(bytes.end(), tail.begin(), tail.end());
  test::write_bytes(path("garbage.lcmlog"), bytes);

  LogReader reader(path("garbage.lcmlog"));
  const auto events = read_all(reader);
  ASSERT_EQ(events.size(), 9u);
  EXPECT_EQ(events[2].data, written[2].data);
  EXPECT_EQ(events[3].data, written[4].data) << "event 3 is refused by lcm, 4 follows";
  EXPECT_EQ(events[8].data, written[9].data);
  const int64_t event3_bytes = 28 + 3 + static_cast<int64_t>(written[3].data.size());
  EXPECT_EQ(reader.report().bytes_skipped, 37 + event3_bytes);
  EXPECT_FALSE(reader.report().truncated);
  EXPECT_THAT(reader.report().problem,
              HasSubstr("skipped " + std::to_string(37 + event3_bytes) + " unreadable bytes"));
}

TEST_F(LogReaderTest, HeaderWithImpossibleChannelLengthIsSkippedAndReadingGoesOn) {
  test::write_log(path("ok.lcmlog"), ten_events());
  auto bytes = test::read_bytes(path("ok.lcmlog"));
  // Event 0 starts at 0: magic(4) eventnum(8) timestamp(8) channellen(4). Zero its channel length.
  for (int i = 20; i < 24; ++i) bytes[static_cast<size_t>(i)] = 0;
  test::write_bytes(path("bad-header.lcmlog"), bytes);

  LogReader reader(path("bad-header.lcmlog"));
  const auto events = read_all(reader);
  ASSERT_EQ(events.size(), 9u);
  EXPECT_EQ(events.front().channel, "ODD");
  EXPECT_GT(reader.report().bytes_skipped, 0);
  EXPECT_FALSE(reader.report().truncated);
}

TEST_F(LogReaderTest, ACorruptDataLengthDoesNotSwallowTheEventsAfterIt) {
  test::write_log(path("ok.lcmlog"), ten_events());
  auto bytes = test::read_bytes(path("ok.lcmlog"));
  // Event 0 is 28 + 4 ("EVEN") + 1 bytes; event 1 starts at 33, its data length at 33 + 24.
  const size_t length_at = 33 + 24;
  bytes[length_at] = 0x00;
  bytes[length_at + 1] = 0x00;
  bytes[length_at + 2] = 0x01;  // 256 more bytes than it has: reaches into events 2..4
  test::write_bytes(path("bad-length.lcmlog"), bytes);

  testing::internal::CaptureStderr();
  LogReader reader(path("bad-length.lcmlog"));
  const auto events = read_all(reader);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "LCM is never handed a bad event";
  ASSERT_EQ(events.size(), 9u);
  EXPECT_EQ(events[1].data, ten_events()[2].data);
  EXPECT_FALSE(reader.report().truncated);
}

TEST_F(LogReaderTest, JunkAfterTheLastEventCountsAsACut) {
  test::write_log(path("ok.lcmlog"), ten_events());
  auto bytes = test::read_bytes(path("ok.lcmlog"));
  const size_t good = bytes.size();
  bytes.insert(bytes.end(), {1, 2, 3, 4, 5, 6, 7, 8, 9});
  test::write_bytes(path("junk.lcmlog"), bytes);
  LogReader reader(path("junk.lcmlog"));
  EXPECT_EQ(read_all(reader).size(), 9u) << "lcm refuses an event followed by junk";
  EXPECT_TRUE(reader.report().truncated);
  EXPECT_THAT(reader.report().problem, HasSubstr("bytes are an incomplete event"));
  EXPECT_LT(reader.report().events_read, 10);
  EXPECT_GT(bytes.size(), good);
}

TEST_F(LogReaderTest, ReadChannelDecodesAndCountsUndecodable) {
  auto events = test::synthetic_run(5, 2);
  int corrupted = 0;
  for (RawEvent& event : events) {
    if (event.channel == "FLEET_WORLD" && corrupted == 0) {
      event.data.resize(event.data.size() / 2);  // an undecodable message, but a whole event
      ++corrupted;
    }
  }
  test::write_log(path("world.lcmlog"), events);
  int64_t undecodable = -1;
  const auto frames =
      read_channel<fleet::world_state_t>(path("world.lcmlog"), "FLEET_WORLD", &undecodable);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(undecodable, 1);
  EXPECT_EQ(frames.front().tick, 1);
  EXPECT_EQ(frames.back().robots.size(), 2u);
  EXPECT_EQ(read_channel<fleet::world_state_t>(path("world.lcmlog"), "NOPE").size(), 0u);
}

}  // namespace
}  // namespace fleet::log
