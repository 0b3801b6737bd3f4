#include "tools/log/log_reader.h"

#include <lcm/eventlog.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>

#include "protocol/auth_trailer.h"

namespace fleet::log {
namespace {

// Bytes of an event before its channel: magic, event number, timestamp, two lengths.
constexpr int kHeaderBytes = 4 + 8 + 8 + 4 + 4;
constexpr uint32_t kMagic = 0xEDA1DA01u;  // big-endian, first in every event

}  // namespace

LogReader::LogReader(const std::string& path) : path_(path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    throw std::runtime_error("cannot open log '" + path + "': " + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode)) {
    throw std::runtime_error("cannot open log '" + path + "': Is a directory");
  }
  log_ = lcm_eventlog_create(path.c_str(), "r");
  if (log_ == nullptr) {
    throw std::runtime_error("cannot open log '" + path + "': " + std::strerror(errno));
  }
  file_size_ = static_cast<int64_t>(info.st_size);
}

LogReader::~LogReader() {
  if (log_ != nullptr) lcm_eventlog_destroy(log_);
}

bool LogReader::next(LogEvent& event) {
  while (!done_) {
    int64_t magic_at = 0;
    if (!find_magic(magic_at)) break;
    if (!acceptable_at(magic_at)) {
      fseeko(log_->f, magic_at + 1, SEEK_SET);
      continue;
    }
    fseeko(log_->f, magic_at, SEEK_SET);
    lcm_eventlog_event_t* raw = lcm_eventlog_read_next_event(log_);
    if (raw == nullptr) {  // refused after all (the file changed under us): skip it like the rest
      fseeko(log_->f, magic_at + 1, SEEK_SET);
      continue;
    }
    if (magic_at > good_end_) {
      if (report_.bytes_skipped == 0) first_skip_offset_ = good_end_;
      report_.bytes_skipped += magic_at - good_end_;
      describe();
    }
    good_end_ = ftello(log_->f);
    event.event_number = raw->eventnum;
    event.timestamp_us = raw->timestamp;
    event.channel.assign(raw->channel, static_cast<size_t>(raw->channellen));
    const auto* bytes = static_cast<const uint8_t*>(raw->data);
    const size_t size = static_cast<size_t>(raw->datalen);
    event.had_auth_trailer = protocol::has_auth_trailer(bytes, size);
    event.data.assign(bytes, bytes + protocol::payload_size(bytes, size));
    lcm_eventlog_free_event(raw);
    ++report_.events_read;
    return true;
  }
  finish();
  return false;
}

bool LogReader::find_magic(int64_t& offset) {
  uint32_t window = 0;
  int64_t position = ftello(log_->f);
  int64_t seen = 0;
  for (int c = getc(log_->f); c != EOF; c = getc(log_->f)) {
    window = (window << 8) | static_cast<uint32_t>(c);
    ++seen;
    if (seen >= 4 && window == kMagic) {
      offset = position + seen - 4;
      return true;
    }
  }
  return false;
}

// LCM 1.3.1's rules: 0 < channel length < 1000, data length >= 0, the whole
// event present, and the next 4 bytes (when there are 4) another magic number.
bool LogReader::acceptable_at(int64_t offset) {
  uint8_t header[kHeaderBytes];
  fseeko(log_->f, offset, SEEK_SET);
  if (std::fread(header, 1, sizeof header, log_->f) != sizeof header) return false;
  auto be32 = [&header](int at) {
    return static_cast<int32_t>((uint32_t{header[at]} << 24) | (uint32_t{header[at + 1]} << 16) |
                                (uint32_t{header[at + 2]} << 8) | uint32_t{header[at + 3]});
  };
  const int32_t channel_bytes = be32(20);
  const int32_t data_bytes = be32(24);
  if (channel_bytes <= 0 || channel_bytes >= 1000 || data_bytes < 0) return false;
  const int64_t end = offset + kHeaderBytes + channel_bytes + data_bytes;
  if (end > file_size_) return false;
  if (file_size_ - end < 4) return true;
  uint8_t next[4];
  fseeko(log_->f, end, SEEK_SET);
  if (std::fread(next, 1, 4, log_->f) != 4) return false;
  const uint32_t magic = (uint32_t{next[0]} << 24) | (uint32_t{next[1]} << 16) |
                         (uint32_t{next[2]} << 8) | uint32_t{next[3]};
  return magic == kMagic;
}

void LogReader::finish() {
  if (done_) return;
  done_ = true;
  // Whatever follows the last good event is a cut event (the logger was killed) or junk.
  if (good_end_ < file_size_) {
    report_.truncated = true;
    describe();
  }
}

void LogReader::describe() {
  std::string text = "log '" + path_ + "':";
  if (report_.bytes_skipped > 0) {
    text += " skipped " + std::to_string(report_.bytes_skipped) +
            " unreadable bytes (first at offset " + std::to_string(first_skip_offset_) + ")";
  }
  if (report_.truncated) {
    if (report_.bytes_skipped > 0) text += ";";
    text += " cut at offset " + std::to_string(good_end_) + " (last " +
            std::to_string(file_size_ - good_end_) + " bytes are an incomplete event)";
  }
  report_.problem = text;
}

}  // namespace fleet::log
