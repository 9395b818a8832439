// ROS 2's wire format: CDR, little endian (XCDR1, as Fast DDS writes it): a
// four-byte encapsulation header, then each field aligned to its own size
// from the end of the header; strings as a length that counts their
// terminating NUL, sequences as a count then their elements. Internal to export.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

namespace itplan::exports::cdr {

class Writer {
 public:
  Writer() : out_("\x00\x01\x00\x00", 4) {}  // CDR_LE, no options

  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void i32(std::int32_t v) { scalar(v); }
  void u32(std::uint32_t v) { scalar(v); }
  void f32(float v) { scalar(v); }
  void f64(double v) { scalar(v); }
  void string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    out_ += s;
    out_.push_back('\0');
  }
  void sequence_size(std::size_t n) { u32(static_cast<std::uint32_t>(n)); }
  const std::string& bytes() const { return out_; }

 private:
  template <class T>
  void scalar(T v) {
    static_assert(sizeof(T) <= 8);
    while ((out_.size() - 4) % sizeof(T) != 0) out_.push_back('\0');
    char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));  // the machine is little endian (checked where messages are made)
    out_.append(raw, sizeof(T));
  }
  std::string out_;
};

}  // namespace itplan::exports::cdr
