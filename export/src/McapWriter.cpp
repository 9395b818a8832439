#include "McapWriter.hpp"

#include <zlib.h>

#include <stdexcept>

namespace itplan::exports::mcap {
namespace {

constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::size_t kChunkBytes = 1u << 20;  // a chunk's records, before the next opens

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Little-endian fields, as the specification's records hold them.
struct Fields {
  std::string bytes;
  template <class T>
  Fields& le(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i)
      bytes.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFF));
    return *this;
  }
  Fields& u8(std::uint8_t v) { return le(v); }
  Fields& u16(std::uint16_t v) { return le(v); }
  Fields& u32(std::uint32_t v) { return le(v); }
  Fields& u64(std::uint64_t v) { return le(v); }
  Fields& str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes += s;
    return *this;
  }
  Fields& raw(const std::string& s) {
    bytes += s;
    return *this;
  }
};

std::string record(Opcode op, const Fields& content) {
  Fields r;
  r.u8(op).u64(content.bytes.size()).raw(content.bytes);
  return r.bytes;
}

std::uint32_t crc(std::uint32_t running, const std::string& bytes) {
  return static_cast<std::uint32_t>(
      crc32_z(running, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<z_size_t>(bytes.size())));
}

}  // namespace

Writer::Writer(std::ostream& out, const std::string& profile, const std::string& library) : out_(out) {
  write(std::string(kMagic, 8));
  write(record(kHeader, Fields().str(profile).str(library)));
}

void Writer::write(const std::string& bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw std::runtime_error("the stream refused a write");
  if (in_data_) data_crc_ = crc(data_crc_, bytes);
  offset_ += bytes.size();
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);  // 0 means no schema
  schema_records_.push_back(record(kSchema, Fields().u16(id).str(name).str(encoding).str(data)));
  write(schema_records_.back());
  return id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema, const std::string& topic, const std::string& message_encoding) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  channel_records_.push_back(
      record(kChannel, Fields().u16(id).u16(schema).str(topic).str(message_encoding).u32(0)));  // no metadata
  write(channel_records_.back());
  channel_counts_[id] = 0;
  return id;
}

void Writer::message(std::uint16_t channel, std::uint64_t log_time, const std::string& data) {
  if (message_count_ > 0 && log_time < last_time_) throw std::logic_error("MCAP messages must come in time order");
  if (chunk_.empty()) chunk_start_ = log_time;
  chunk_end_ = log_time;
  chunk_index_[channel].push_back({log_time, chunk_.size()});
  chunk_ += record(kMessage, Fields().u16(channel).u32(sequence_[channel]++).u64(log_time).u64(log_time).raw(data));
  if (message_count_ == 0) first_time_ = log_time;
  last_time_ = log_time;
  ++message_count_;
  ++channel_counts_[channel];
  if (chunk_.size() >= kChunkBytes) flush_chunk();
}

void Writer::flush_chunk() {
  if (chunk_.empty()) return;
  ChunkIndex index{chunk_start_, chunk_end_, offset_, 0, 0, chunk_.size(), {}};
  const std::string chunk = record(kChunk, Fields()
                                               .u64(chunk_start_)
                                               .u64(chunk_end_)
                                               .u64(chunk_.size())
                                               .u32(crc(0, chunk_))
                                               .str("")  // no compression
                                               .u64(chunk_.size())
                                               .raw(chunk_));
  write(chunk);
  index.length = chunk.size();
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    Fields list;
    for (const auto& [time, at] : entries) list.u64(time).u64(at);
    index.index_offsets[channel] = offset_;
    write(record(kMessageIndex,
                 Fields().u16(channel).u32(static_cast<std::uint32_t>(list.bytes.size())).raw(list.bytes)));
  }
  index.index_length = offset_ - indexes_start;
  chunks_.push_back(std::move(index));
  chunk_.clear();
  chunk_index_.clear();
}

void Writer::finish() {
  flush_chunk();
  write(record(kDataEnd, Fields().u32(data_crc_)));
  in_data_ = false;

  // The summary, grouped by opcode, each group's place in a summary offset.
  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  struct Group {
    Opcode op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  const auto group = [&](Opcode op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const auto& r : records) {
      write(r);
      summary_crc = crc(summary_crc, r);
    }
    groups.push_back({op, start, offset_ - start});
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  Fields counts;
  for (const auto& [channel, n] : channel_counts_) counts.u16(channel).u64(n);
  group(kStatistics, {record(kStatistics, Fields()
                                              .u64(message_count_)
                                              .u16(static_cast<std::uint16_t>(schema_records_.size()))
                                              .u32(static_cast<std::uint32_t>(channel_records_.size()))
                                              .u32(0)  // attachments
                                              .u32(0)  // metadata
                                              .u32(static_cast<std::uint32_t>(chunks_.size()))
                                              .u64(first_time_)
                                              .u64(last_time_)
                                              .u32(static_cast<std::uint32_t>(counts.bytes.size()))
                                              .raw(counts.bytes))});
  std::vector<std::string> chunk_indexes;
  for (const auto& c : chunks_) {
    Fields offsets;
    for (const auto& [channel, at] : c.index_offsets) offsets.u16(channel).u64(at);
    chunk_indexes.push_back(record(kChunkIndex, Fields()
                                                    .u64(c.start_time)
                                                    .u64(c.end_time)
                                                    .u64(c.offset)
                                                    .u64(c.length)
                                                    .u32(static_cast<std::uint32_t>(offsets.bytes.size()))
                                                    .raw(offsets.bytes)
                                                    .u64(c.index_length)
                                                    .str("")
                                                    .u64(c.size)
                                                    .u64(c.size)));
  }
  group(kChunkIndex, chunk_indexes);
  const std::uint64_t summary_offset_start = offset_;
  for (const auto& g : groups) {
    const std::string r = record(kSummaryOffset, Fields().u8(g.op).u64(g.start).u64(g.length));
    write(r);
    summary_crc = crc(summary_crc, r);
  }
  // The footer's CRC covers the summary through the footer's fields before it.
  Fields footer;
  footer.u8(kFooter).u64(8 + 8 + 4).u64(summary_start).u64(summary_offset_start);
  summary_crc = crc(summary_crc, footer.bytes);
  footer.u32(summary_crc);
  write(footer.bytes);
  write(std::string(kMagic, 8));
}

}  // namespace itplan::exports::mcap
