// Feeds arbitrary bytes through the Velodyne parser, decoder and scan assembler. The input is a
// configuration byte followed by packets: each 1206 bytes (the last may be short), so mutations
// land on azimuths, distances, timestamps and factory bytes of otherwise well-formed packets.

#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/velodyne/scan_assembler.hpp"

namespace {

using lrodom::core::LidarScan;
namespace vd = lrodom::drivers::velodyne;

class CheckingSink : public vd::ScanSink {
 public:
  // Every third scan finds the sink full, so the assembler's scratch path is exercised too.
  LidarScan* begin_scan() noexcept override { return ++begun_ % 3 == 0 ? nullptr : &scan_; }
  void publish_scan() noexcept override {
    // Invariants every published scan keeps, whatever the input.
    for (std::size_t i = 1; i < scan_.size(); ++i) {
      if (scan_.points()[i].time_offset_ns < scan_.points()[i - 1].time_offset_ns) __builtin_trap();
    }
    if (scan_.size() > scan_.capacity()) __builtin_trap();
    if (!scan_.empty() && scan_.point_time(scan_.size() - 1) != scan_.end_ns) __builtin_trap();
  }

 private:
  LidarScan scan_{4096};
  unsigned begun_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t knobs = data[0];
  vd::ScanAssemblerConfig config;
  config.scan_capacity = 4096;  // small, so overflow is exercised too
  config.cut_azimuth_deg = (knobs & 0x07) * 45.0;
  if (knobs & 0x08) config.model = lrodom::core::LidarModel::kVlp32c;
  if (knobs & 0x10) config.time_source = vd::PacketTimeSource::kReceive;
  CheckingSink sink;
  vd::ScanAssembler assembler(config, sink);

  std::span<const std::uint8_t> rest(data + 1, size - 1);
  lrodom::core::TimeNs receive = 1'800'000'000LL * 1'000'000'000LL;
  while (!rest.empty()) {
    const std::size_t n = rest.size() < vd::kDataPacketSize ? rest.size() : vd::kDataPacketSize;
    const auto packet = rest.first(n);
    assembler.add_packet(packet, receive);
    vd::PositionPacket position;
    vd::parse_position_packet(
        packet.first(n < vd::kPositionPacketSize ? n : vd::kPositionPacketSize), position);
    // Receive times jump with the packet's last byte, so holes and reordering happen too.
    receive += 1'327'104 * (1 + (packet.back() & 0x03)) - (packet.back() & 0x80 ? 5'000'000 : 0);
    rest = rest.subspan(n);
  }
  assembler.flush();
  return 0;
}
