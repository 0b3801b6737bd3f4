// Reading an LCM event log (as written by lcm-logger) through LCM's own C
// reader, with an honest account of what could not be read.
//
// lcm 1.3.1's reader scans for the next event's magic number, refuses an event
// with an impossible header or one not followed by another magic number (or
// the end), and says why on stderr. LogReader checks each event the same way
// before handing it to LCM, so LCM only reads events it accepts: refused
// stretches are skipped quietly and counted, the scan resumes one byte after a
// refused magic number (a corrupt length cannot swallow the events after it),
// and bytes after the last good event make the log `truncated`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

struct _lcm_eventlog_t;

namespace fleet::log {

struct LogEvent {
  int64_t event_number{};
  int64_t timestamp_us{};
  std::string channel;
  std::vector<uint8_t> data;  // the message's own bytes: a signed one's trailer is removed
  bool had_auth_trailer{};    // it was signed (protocol/auth_trailer.h); its tag is not checked
};

struct ReadReport {
  int64_t events_read{};
  int64_t bytes_skipped{};  // garbage or bad headers stepped over between events
  bool truncated{};         // the log ends inside an event (e.g. the logger was killed)
  std::string problem;      // one line, empty when the log read cleanly
};

class LogReader {
 public:
  // Throws std::runtime_error("cannot open log 'x': No such file or directory").
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  // False at the end, or where the log is cut or cannot be read further.
  bool next(LogEvent& event);
  const ReadReport& report() const { return report_; }

 private:
  bool find_magic(int64_t& offset);
  bool acceptable_at(int64_t offset);
  void finish();
  void describe();

  std::string path_;
  _lcm_eventlog_t* log_{nullptr};
  int64_t file_size_{};
  bool done_{false};
  int64_t good_end_{};           // end of the last event read
  int64_t first_skip_offset_{};
  ReadReport report_;
};

// Decodes every message of type T on `channel` (T::decode); messages that fail
// to decode are counted in *undecodable (if not null) and skipped.
template <class T>
std::vector<T> read_channel(const std::string& path, const std::string& channel,
                            int64_t* undecodable = nullptr) {
  LogReader reader(path);
  std::vector<T> messages;
  int64_t bad = 0;
  LogEvent event;
  while (reader.next(event)) {
    if (event.channel != channel) continue;
    T message;
    const int size = static_cast<int>(event.data.size());
    if (message.decode(event.data.data(), 0, size) != size) {
      ++bad;
      continue;
    }
    messages.push_back(std::move(message));
  }
  if (undecodable != nullptr) *undecodable = bad;
  return messages;
}

}  // namespace fleet::log
