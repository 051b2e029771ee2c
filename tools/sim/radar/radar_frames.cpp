#include "tools/sim/radar/radar_frames.hpp"

namespace lrodom::sim {

void encode_radar_cycle(SmartmicroHeader header, std::span<const RadarTargetTruth> targets,
                        std::uint32_t base_id, core::TimeNs ready_ns,
                        std::vector<drivers::can::CanFrame>& frames) {
  frames.clear();
  header.target_count = static_cast<std::uint8_t>(targets.size());
  frames.push_back(encode_smartmicro_header(header, base_id));
  frames.push_back(encode_smartmicro_raw_header(1, 0, base_id));
  frames.push_back(encode_smartmicro_raw_header(2, 0, base_id));
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const auto index = static_cast<std::uint8_t>(i);
    frames.push_back(encode_smartmicro_target_a(index, targets[i].measured, base_id));
    frames.push_back(encode_smartmicro_target_b(index, targets[i].measured, base_id));
  }
  for (auto& frame : frames) frame.time_ns = ready_ns;
}

}  // namespace lrodom::sim
