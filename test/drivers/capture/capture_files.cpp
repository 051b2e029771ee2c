#include "capture_files.hpp"

namespace lrodom::drivers::capture::test {

Bytes classic_pcap(bool big_endian, bool nanoseconds, std::uint32_t link_type,
                   const std::vector<PcapRecord>& records, std::uint32_t snaplen) {
  ByteWriter w(big_endian);
  w.u32(nanoseconds ? 0xA1B23C4D : 0xA1B2C3D4).u16(2).u16(4);  // magic, version 2.4
  w.u32(0).u32(0).u32(snaplen).u32(link_type);  // thiszone, sigfigs, snaplen, network
  for (const PcapRecord& r : records) {
    const auto original =
        static_cast<std::uint32_t>(r.original_length >= 0 ? r.original_length : r.frame.size());
    w.u32(r.seconds).u32(r.fraction).u32(static_cast<std::uint32_t>(r.frame.size()));
    w.u32(original).bytes(r.frame);
  }
  return w.data();
}

std::size_t PcapngWriter::begin_block(std::uint32_t type) {
  const std::size_t start = w_.size();
  w_.u32(type).u32(0);  // total length patched by end_block
  return start;
}

void PcapngWriter::end_block(std::size_t start) {
  w_.pad_to(4);
  const auto total = static_cast<std::uint32_t>(w_.size() - start + 4);
  w_.u32(total);
  w_.patch_u32(start + 4, total);
}

PcapngWriter& PcapngWriter::section() {
  const std::size_t start = begin_block(0x0A0D0D0A);
  w_.u32(0x1A2B3C4D).u16(1).u16(0).u64(0xFFFFFFFFFFFFFFFF);
  end_block(start);
  return *this;
}

PcapngWriter& PcapngWriter::interface(std::uint16_t link_type, int tsresol, std::uint32_t snaplen) {
  const std::size_t start = begin_block(0x00000001);
  w_.u16(link_type).u16(0).u32(snaplen);
  if (tsresol >= 0) {
    w_.u16(9).u16(1).u8(static_cast<std::uint8_t>(tsresol)).pad_to(4);  // if_tsresol
    w_.u16(0).u16(0);                                                   // opt_endofopt
  }
  end_block(start);
  return *this;
}

PcapngWriter& PcapngWriter::packet(std::uint32_t interface_id, std::uint64_t timestamp,
                                   const Bytes& frame, int original_length) {
  const std::size_t start = begin_block(0x00000006);
  const auto original =
      static_cast<std::uint32_t>(original_length >= 0 ? original_length : frame.size());
  w_.u32(interface_id).u32(static_cast<std::uint32_t>(timestamp >> 32));
  w_.u32(static_cast<std::uint32_t>(timestamp)).u32(static_cast<std::uint32_t>(frame.size()));
  w_.u32(original).bytes(frame);
  end_block(start);
  return *this;
}

PcapngWriter& PcapngWriter::name_resolution() {
  const std::size_t start = begin_block(0x00000004);
  w_.u16(0).u16(0);  // nrb_record_end
  end_block(start);
  return *this;
}

}  // namespace lrodom::drivers::capture::test
