// The MCAP writer and the CDR encoder (export/src/McapWriter.hpp, Cdr.hpp)
// against the specification (mcap.dev/spec) read here record by record: an
// empty bag is whole, messages past a chunk's size open further chunks, each
// with its CRC (zlib's), its message indexes and its entry in the summary;
// CDR bytes are pinned. The reference reader reads whole bags in
// export.mcap_reference_reader.*.
#include "Cdr.hpp"
#include "McapWriter.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace itplan::exports {
namespace {

const std::string kMagic("\x89MCAP0\r\n", 8);

std::uint64_t u64_at(const std::string& s, std::size_t at) {
  std::uint64_t v = 0;
  std::memcpy(&v, s.data() + at, 8);
  return v;
}
std::uint32_t u32_at(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

struct Record {
  int op;
  std::size_t at;  // of the content
  std::string content;
};

// The records of s[from, to); fails the test where a length overruns it.
std::vector<Record> records_in(const std::string& s, std::size_t from, std::size_t to) {
  std::vector<Record> out;
  std::size_t at = from;
  while (at + 9 <= to) {
    const int op = static_cast<unsigned char>(s[at]);
    const std::uint64_t length = u64_at(s, at + 1);
    EXPECT_LE(at + 9 + length, to) << "record at " << at;
    if (at + 9 + length > to) break;
    out.push_back({op, at + 9, s.substr(at + 9, length)});
    at += 9 + length;
  }
  EXPECT_EQ(at, to) << "the records do not end where they should";
  return out;
}

// A whole file's records, between its two magics.
std::vector<Record> records(const std::string& file) {
  EXPECT_EQ(file.substr(0, 8), kMagic);
  EXPECT_EQ(file.substr(file.size() - 8), kMagic);
  return records_in(file, 8, file.size() - 8);
}

std::map<int, int> counts(const std::vector<Record>& rs) {
  std::map<int, int> c;
  for (const auto& r : rs) ++c[r.op];
  return c;
}

constexpr int kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06,
              kMessageIndex = 0x07, kChunkIndex = 0x08, kStatistics = 0x0B, kDataEnd = 0x0F;

TEST(McapWriter, AnEmptyBagIsAWholeFileWithNoChunk) {
  std::ostringstream out;
  mcap::Writer w(out, "ros2", "test");
  w.finish();
  const std::string file = out.str();
  const auto rs = records(file);
  ASSERT_GE(rs.size(), 3u);
  EXPECT_EQ(rs.front().op, kHeader);
  EXPECT_EQ(rs.back().op, kFooter);
  const auto c = counts(rs);
  EXPECT_EQ(c.count(kChunk), 0u);
  EXPECT_EQ(c.at(kDataEnd), 1);
  EXPECT_EQ(c.at(kStatistics), 1);
  // Statistics: message count 0 first.
  for (const auto& r : rs) {
    if (r.op != kStatistics) continue;
    EXPECT_EQ(u64_at(r.content, 0), 0u);
  }
  EXPECT_EQ(w.messages(), 0u);
  EXPECT_EQ(w.bytes_written(), file.size());
}

TEST(McapWriter, MessagesPastAChunksSizeOpenMoreChunksEachWithItsCrcIndexesAndSummaryEntry) {
  std::ostringstream out;
  mcap::Writer w(out, "ros2", "test");
  const std::uint16_t schema = w.add_schema("std_msgs/msg/String", "ros2msg", "string data");
  const std::uint16_t a = w.add_channel(schema, "/a", "cdr");
  const std::uint16_t b = w.add_channel(schema, "/b", "cdr");
  const std::string payload(4000, 'x');
  constexpr int kMessages = 700;  // about 2.8 MB: three chunks of at most 1 MiB of records
  for (int i = 0; i < kMessages; ++i) w.message(i % 2 ? b : a, 1000u * static_cast<std::uint64_t>(i), payload);
  w.finish();
  const std::string file = out.str();
  const auto rs = records(file);
  const auto c = counts(rs);
  ASSERT_EQ(c.at(kChunk), 3);
  EXPECT_EQ(c.at(kChunkIndex), 3);
  EXPECT_EQ(c.at(kMessageIndex), 6);  // one per channel and chunk
  EXPECT_EQ(c.at(kSchema), 2);        // in the data section and again in the summary
  EXPECT_EQ(c.at(kChannel), 4);
  EXPECT_EQ(c.count(kMessage), 0u);  // every message inside a chunk
  std::uint64_t messages = 0, previous_end = 0;
  for (const auto& r : rs) {
    if (r.op != kChunk) continue;
    const std::uint64_t start = u64_at(r.content, 0), end = u64_at(r.content, 8), size = u64_at(r.content, 16);
    const std::uint32_t crc = u32_at(r.content, 24);
    const std::uint32_t compression = u32_at(r.content, 28);
    ASSERT_EQ(compression, 0u);  // none
    const std::uint64_t length = u64_at(r.content, 32);
    ASSERT_EQ(length, size);
    const std::string inner = r.content.substr(40, length);
    EXPECT_EQ(crc, ::crc32(0, reinterpret_cast<const Bytef*>(inner.data()), static_cast<uInt>(inner.size())));
    EXPECT_LE(start, end);
    EXPECT_LE(previous_end, start);
    previous_end = end;
    for (const auto& m : records_in(inner, 0, inner.size())) messages += m.op == kMessage;
  }
  EXPECT_EQ(messages, static_cast<std::uint64_t>(kMessages));
  EXPECT_EQ(w.messages(), static_cast<std::uint64_t>(kMessages));
  // The statistics count every message, on both channels.
  for (const auto& r : rs) {
    if (r.op != kStatistics) continue;
    EXPECT_EQ(u64_at(r.content, 0), static_cast<std::uint64_t>(kMessages));
  }
}

TEST(Cdr, BytesArePinnedLittleEndianAlignedFromTheHeader) {
  cdr::Writer w;
  w.u8(1);
  w.f64(2.5);
  w.string("ab");
  w.boolean(true);
  w.sequence_size(2);
  w.f32(1.0f);
  const std::string expected(
      "\x00\x01\x00\x00"                  // CDR_LE
      "\x01"                              // u8
      "\x00\x00\x00\x00\x00\x00\x00"      // to 8 from the header's end
      "\x00\x00\x00\x00\x00\x00\x04\x40"  // 2.5
      "\x03\x00\x00\x00"
      "ab\x00"  // length with its NUL
      "\x01"    // bool
      "\x02\x00\x00\x00"
      "\x00\x00\x80\x3f",  // 1.0f
      4 + 1 + 7 + 8 + 4 + 3 + 1 + 4 + 4);
  EXPECT_EQ(w.bytes(), expected);
}

}  // namespace
}  // namespace itplan::exports
