// An MCAP file (mcap.dev/spec, major version 0) written as it goes to a
// stream: the header, schemas and channels, then the messages in chunks
// (uncompressed, each with its CRC-32 and followed by its message indexes),
// the data end with the data section's CRC, and a summary (schemas,
// channels, statistics, chunk indexes; summary offsets; the footer with the
// summary's CRC) so that players can seek. Messages come in time order.
// Internal to export.
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace itplan::exports::mcap {

class Writer {
 public:
  // Writes the magic and the header (`profile`: "ros2").
  Writer(std::ostream& out, const std::string& profile, const std::string& library);

  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema, const std::string& topic, const std::string& message_encoding);
  // `log_time` in nanoseconds, not before the previous message's.
  void message(std::uint16_t channel, std::uint64_t log_time, const std::string& data);
  // The last chunk, the data end, the summary and the footer.
  void finish();

  std::uint64_t bytes_written() const { return offset_; }
  std::uint64_t messages() const { return message_count_; }

 private:
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };

  void write(const std::string& bytes);  // counted and in the data section's CRC until the data end
  void flush_chunk();

  std::ostream& out_;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  bool in_data_ = true;
  std::vector<std::string> schema_records_, channel_records_;
  std::string chunk_;  // the open chunk's records
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>>
      chunk_index_;  // channel -> (time, offset)
  std::vector<ChunkIndex> chunks_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::uint64_t message_count_ = 0, first_time_ = 0, last_time_ = 0;
};

}  // namespace itplan::exports::mcap
