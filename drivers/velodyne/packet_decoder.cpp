#include "drivers/velodyne/packet_decoder.hpp"

#include <cmath>
#include <numbers>

#include "drivers/velodyne/azimuth.hpp"

namespace lrodom::drivers::velodyne {
namespace {

using core::EchoKind;
using core::ReturnMode;

// Between two blocks the head turns 0.17 deg (HDL-32E at 10 Hz) to 0.8 deg (VLP-16 at 20 Hz);
// a larger step means a corrupt or reordered azimuth, so interpolation is skipped for it.
constexpr int kMaxBlockAdvanceCdeg = 300;

// cos/sin of every azimuth in 0.01 deg steps: the azimuths are integers on the wire and after
// rounding, so a table is exact and about 5x cheaper than sincosf per return.
struct AzimuthTable {
  std::array<float, kCdegPerTurn> cos_az;
  std::array<float, kCdegPerTurn> sin_az;
};

const AzimuthTable& azimuth_table() {
  static const AzimuthTable table = [] {
    AzimuthTable t{};
    for (int i = 0; i < kCdegPerTurn; ++i) {
      const double rad = static_cast<double>(i) * (std::numbers::pi / 18000.0);
      t.cos_az[static_cast<std::size_t>(i)] = static_cast<float>(std::cos(rad));
      t.sin_az[static_cast<std::size_t>(i)] = static_cast<float>(std::sin(rad));
    }
    return t;
  }();
  return table;
}

// Azimuth advance from block `from` to block `to` of the same packet, if plausible.
int block_advance(const DataPacket& p, std::size_t from, std::size_t to) {
  const int d = wrap_once(p.blocks[to].azimuth_cdeg - p.blocks[from].azimuth_cdeg);
  return d <= kMaxBlockAdvanceCdeg ? d : 0;
}

struct Emitter {
  const ModelSpec& spec;
  const AzimuthTable& table;
  DecodedPacket& out;

  void emit(const RawBlock& block, std::size_t k, int advance_cdeg, std::uint32_t block_start_ns,
            EchoKind echo) {
    const std::uint16_t raw = block.distance[k];
    if (raw == 0) {
      ++out.invalid_returns;
      return;
    }
    const std::uint8_t laser = spec.laser_of_record(k);
    // Round half up, as the manuals' interpolation does; advance and fraction are >= 0.
    const int step = static_cast<int>(static_cast<float>(advance_cdeg) * spec.record_fraction[k] +
                                      0.5f);
    const int firing = wrap_once(block.azimuth_cdeg + step);
    const int beam = wrap_once(firing + spec.azimuth_offset_cdeg[laser]);
    const float d = static_cast<float>(raw) * spec.distance_unit_m;
    const float xy = d * spec.cos_elevation[laser];
    DecodedReturn& r = out.returns[out.count++];
    r.x = xy * table.cos_az[static_cast<std::size_t>(beam)];
    // Velodyne azimuth grows clockwise seen from above, so y (left) is minus the sine.
    r.y = -xy * table.sin_az[static_cast<std::size_t>(beam)];
    r.z = d * spec.sin_elevation[laser];
    r.time_offset_ns = block_start_ns + spec.record_time_ns[k];
    r.azimuth_cdeg = static_cast<std::uint16_t>(beam);
    r.firing_azimuth_cdeg = static_cast<std::uint16_t>(firing);
    r.reflectivity = block.reflectivity[k];
    r.ring = spec.ring_of_laser[laser];
    r.echo = echo;
  }
};

}  // namespace

ReturnMode return_mode_from_byte(std::uint8_t byte) noexcept {
  switch (byte) {
    case kReturnStrongest: return ReturnMode::kStrongest;
    case kReturnLast: return ReturnMode::kLast;
    case kReturnDual: return ReturnMode::kDual;
    default: return ReturnMode::kUnknown;
  }
}

double packet_duration_us(const ModelSpec& spec, ReturnMode mode) noexcept {
  const double blocks_in_time = mode == ReturnMode::kDual ? kBlocksPerPacket / 2 : kBlocksPerPacket;
  return blocks_in_time * spec.block_duration_ns * 1e-3;
}

void decode_returns(const DataPacket& packet, const ModelSpec& spec, ReturnMode mode,
                    DecodedPacket& out) noexcept {
  out.count = 0;
  out.invalid_returns = 0;
  if (mode == ReturnMode::kUnknown) return;
  Emitter emitter{spec, azimuth_table(), out};
  // Blocks fired at distinct times: every block, or the first of each dual pair.
  const std::size_t step = mode == ReturnMode::kDual ? 2 : 1;
  int advance = 0;
  for (std::size_t b = 0; b < kBlocksPerPacket; b += step) {
    // The last firing group has no successor in this packet: keep the previous advance.
    if (b + step < kBlocksPerPacket) advance = block_advance(packet, b, b + step);
    const auto block_start_ns = static_cast<std::uint32_t>(b / step) * spec.block_duration_ns;
    const RawBlock& first = packet.blocks[b];
    if (mode != ReturnMode::kDual) {
      const EchoKind echo = mode == ReturnMode::kLast ? EchoKind::kLast : EchoKind::kStrongest;
      for (std::size_t k = 0; k < kRecordsPerBlock; ++k) {
        emitter.emit(first, k, advance, block_start_ns, echo);
      }
      continue;
    }
    // Interleave the pair record by record so returns stay in firing-time order.
    const RawBlock& second = packet.blocks[b + 1];
    for (std::size_t k = 0; k < kRecordsPerBlock; ++k) {
      const bool same = first.distance[k] == second.distance[k] &&
                        first.reflectivity[k] == second.reflectivity[k];
      if (same) {
        emitter.emit(first, k, advance, block_start_ns, EchoKind::kStrongestAndLast);
        // The duplicate is not a missing echo: count nothing for it.
        continue;
      }
      emitter.emit(first, k, advance, block_start_ns, EchoKind::kLast);
      emitter.emit(second, k, advance, block_start_ns, EchoKind::kStrongest);
    }
  }
}

}  // namespace lrodom::drivers::velodyne
