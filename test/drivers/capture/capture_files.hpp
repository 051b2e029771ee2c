#pragma once
// Capture files written byte by byte from the formats' specifications: classic pcap
// (wiki.wireshark.org/Development/LibpcapFileFormat) and pcapng (IETF draft-ietf-opsawg-pcapng).

#include <cstdint>
#include <vector>

#include "test_bytes.hpp"

namespace lrodom::drivers::capture::test {

struct PcapRecord {
  std::uint32_t seconds = 0;
  std::uint32_t fraction = 0;  // microseconds or nanoseconds, as the magic says
  Bytes frame;
  int original_length = -1;  // default: frame.size()
};

// Magic 0xA1B2C3D4 (microseconds) or 0xA1B23C4D (nanoseconds), written in the file's byte order.
Bytes classic_pcap(bool big_endian, bool nanoseconds, std::uint32_t link_type,
                   const std::vector<PcapRecord>& records, std::uint32_t snaplen = 65535);

class PcapngWriter {
 public:
  explicit PcapngWriter(bool big_endian = false) : w_(big_endian) {}

  // Section Header Block, version 1.0, section length unspecified.
  PcapngWriter& section();
  // Interface Description Block; if_tsresol option only when tsresol >= 0.
  PcapngWriter& interface(std::uint16_t link_type, int tsresol = -1, std::uint32_t snaplen = 0);
  // Enhanced Packet Block; timestamp in the interface's units.
  PcapngWriter& packet(std::uint32_t interface_id, std::uint64_t timestamp, const Bytes& frame,
                       int original_length = -1);
  // A block of a type readers must skip (here a Name Resolution Block with no records).
  PcapngWriter& name_resolution();

  const Bytes& bytes() const { return w_.data(); }

 private:
  std::size_t begin_block(std::uint32_t type);
  void end_block(std::size_t start);

  ByteWriter w_;
};

}  // namespace lrodom::drivers::capture::test
