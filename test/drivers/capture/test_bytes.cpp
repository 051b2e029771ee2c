#include "test_bytes.hpp"

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace lrodom::drivers::capture::test {

ByteWriter& ByteWriter::u8(std::uint8_t v) {
  out_.push_back(v);
  return *this;
}

ByteWriter& ByteWriter::u16(std::uint16_t v) {
  if (big_endian_) return be16(v);
  out_.push_back(static_cast<std::uint8_t>(v));
  out_.push_back(static_cast<std::uint8_t>(v >> 8));
  return *this;
}

ByteWriter& ByteWriter::u32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) {
    const int shift = big_endian_ ? 24 - 8 * i : 8 * i;
    out_.push_back(static_cast<std::uint8_t>(v >> shift));
  }
  return *this;
}

ByteWriter& ByteWriter::u64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) {
    const int shift = big_endian_ ? 56 - 8 * i : 8 * i;
    out_.push_back(static_cast<std::uint8_t>(v >> shift));
  }
  return *this;
}

ByteWriter& ByteWriter::be16(std::uint16_t v) {
  out_.push_back(static_cast<std::uint8_t>(v >> 8));
  out_.push_back(static_cast<std::uint8_t>(v));
  return *this;
}

ByteWriter& ByteWriter::bytes(std::span<const std::uint8_t> b) {
  out_.insert(out_.end(), b.begin(), b.end());
  return *this;
}

ByteWriter& ByteWriter::bytes(std::initializer_list<std::uint8_t> b) {
  out_.insert(out_.end(), b.begin(), b.end());
  return *this;
}

ByteWriter& ByteWriter::zeros(std::size_t n) {
  out_.insert(out_.end(), n, 0);
  return *this;
}

ByteWriter& ByteWriter::pad_to(std::size_t multiple) {
  while (out_.size() % multiple != 0) out_.push_back(0);
  return *this;
}

void ByteWriter::patch_u32(std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) {
    const int shift = big_endian_ ? 24 - 8 * i : 8 * i;
    out_.at(at + static_cast<std::size_t>(i)) = static_cast<std::uint8_t>(v >> shift);
  }
}

Bytes concat(std::initializer_list<std::span<const std::uint8_t>> parts) {
  Bytes out;
  for (auto p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Bytes udp(std::uint16_t src_port, std::uint16_t dst_port, std::span<const std::uint8_t> payload,
          int length_field) {
  const auto length =
      static_cast<std::uint16_t>(length_field >= 0 ? length_field : 8 + payload.size());
  ByteWriter w(true);
  w.be16(src_port).be16(dst_port).be16(length).be16(0).bytes(payload);
  return w.data();
}

Bytes ipv4(const Ipv4Fields& f, std::span<const std::uint8_t> payload) {
  const std::size_t header = std::size_t{f.ihl} * 4;
  const auto total =
      static_cast<std::uint16_t>(f.total_length >= 0 ? f.total_length : header + payload.size());
  ByteWriter w(true);
  w.u8(static_cast<std::uint8_t>((f.version << 4) | f.ihl)).u8(0).be16(total);
  w.be16(f.id).be16(f.flags_offset).u8(64).u8(f.protocol).be16(0);
  w.bytes(f.src).bytes(f.dst);
  while (w.size() < header) w.u8(1);  // NOP options
  w.bytes(payload);
  return w.data();
}

Bytes ipv6(std::uint8_t next_header, std::span<const std::uint8_t> payload, int payload_length) {
  const auto length =
      static_cast<std::uint16_t>(payload_length >= 0 ? payload_length : payload.size());
  ByteWriter w(true);
  w.bytes({0x60, 0x00, 0x00, 0x00}).be16(length).u8(next_header).u8(64);
  w.bytes({0xFD, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x01});  // fd00::1
  w.bytes({0xFD, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x02});  // fd00::2
  w.bytes(payload);
  return w.data();
}

Bytes ethernet(std::uint16_t ether_type, std::span<const std::uint8_t> packet,
               std::initializer_list<std::uint16_t> tag_tpids) {
  ByteWriter w(true);
  w.bytes({0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF});  // broadcast, as Velodyne sends
  w.bytes({0x60, 0x76, 0x88, 0x00, 0x00, 0x01});
  for (std::uint16_t tpid : tag_tpids) w.be16(tpid).be16(0x0064);
  w.be16(ether_type).bytes(packet);
  return w.data();
}

TempDir::TempDir() {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "lrodom_capture_test_XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::write(const std::string& name, std::span<const std::uint8_t> contents) const {
  const std::filesystem::path file = path_ / name;
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(contents.data()),
            static_cast<std::streamsize>(contents.size()));
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return file.string();
}

}  // namespace lrodom::drivers::capture::test
