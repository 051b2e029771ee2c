#pragma once
// Byte-level helpers for the capture tests: every frame and file is spelled out field by field
// here, from the wire formats' specifications, never produced by the code under test.

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace lrodom::drivers::capture::test {

using Bytes = std::vector<std::uint8_t>;

// Appends integers in a chosen byte order (pcap files come in both; network headers are big).
class ByteWriter {
 public:
  explicit ByteWriter(bool big_endian = false) : big_endian_(big_endian) {}

  ByteWriter& u8(std::uint8_t v);
  ByteWriter& u16(std::uint16_t v);
  ByteWriter& u32(std::uint32_t v);
  ByteWriter& u64(std::uint64_t v);
  ByteWriter& be16(std::uint16_t v);
  ByteWriter& bytes(std::span<const std::uint8_t> b);
  ByteWriter& bytes(std::initializer_list<std::uint8_t> b);
  ByteWriter& zeros(std::size_t n);
  ByteWriter& pad_to(std::size_t multiple);

  std::size_t size() const { return out_.size(); }
  const Bytes& data() const { return out_; }
  // Overwrites a 32-bit value already written at `at` (block lengths known only at the end).
  void patch_u32(std::size_t at, std::uint32_t v);

 private:
  bool big_endian_;
  Bytes out_;
};

Bytes concat(std::initializer_list<std::span<const std::uint8_t>> parts);

// --- network headers (big-endian, RFC layouts) -------------------------------------------------

// A UDP datagram: ports, length (default: 8 + payload), zero checksum (never verified).
Bytes udp(std::uint16_t src_port, std::uint16_t dst_port, std::span<const std::uint8_t> payload,
          int length_field = -1);

struct Ipv4Fields {
  std::uint8_t version = 4;
  std::uint8_t ihl = 5;   // 32-bit words; options are filled with NOP (1) bytes
  int total_length = -1;  // default: header + payload
  std::uint16_t id = 0x1234;
  std::uint16_t flags_offset = 0x4000;  // DF set, as sensors send it
  std::uint8_t protocol = 17;
  std::uint8_t src[4] = {192, 168, 1, 201};
  std::uint8_t dst[4] = {255, 255, 255, 255};
};
Bytes ipv4(const Ipv4Fields& f, std::span<const std::uint8_t> payload);

// IPv6 fixed header with the given first next-header; payload_length default: payload size.
Bytes ipv6(std::uint8_t next_header, std::span<const std::uint8_t> payload,
           int payload_length = -1);

// Ethernet II: fixed MACs, then each tag (TPID, TCI 0x0064) and the EtherType.
Bytes ethernet(std::uint16_t ether_type, std::span<const std::uint8_t> packet,
               std::initializer_list<std::uint16_t> tag_tpids = {});

// --- files ------------------------------------------------------------------------------------

// A directory under the system temp dir, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string write(const std::string& name, std::span<const std::uint8_t> contents) const;

 private:
  std::filesystem::path path_;
};

}  // namespace lrodom::drivers::capture::test
