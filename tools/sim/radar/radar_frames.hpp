#pragma once
// One radar cycle as the sensor puts it on the bus: the three header frames (mux 0 with the
// cycle's duration, counter and target count; mux 1 and 2, whose content the model does not
// know, as zero words) and then part A and part B of each target in list order.

#include <cstdint>
#include <span>
#include <vector>

#include "core/common/time.hpp"
#include "drivers/can/can_frame.hpp"
#include "tools/sim/radar/radar_target.hpp"
#include "tools/sim/wire/smartmicro_encoder.hpp"

namespace lrodom::sim {

// Replaces `frames` with the cycle's 3 + 2 n frames, every one with time_ns = ready_ns.
// header.target_count is set from targets.size(), which must be at most 255.
void encode_radar_cycle(SmartmicroHeader header, std::span<const RadarTargetTruth> targets,
                        std::uint32_t base_id, core::TimeNs ready_ns,
                        std::vector<drivers::can::CanFrame>& frames);

}  // namespace lrodom::sim
