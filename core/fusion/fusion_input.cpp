#include "core/fusion/fusion_input.hpp"

namespace lrodom::core {

FusionInput::FusionInput(std::size_t point_capacity, std::size_t removed_capacity)
    : points_(std::make_unique<FusionPoint[]>(point_capacity)),
      removed_(std::make_unique<std::uint32_t[]>(removed_capacity)),
      capacity_(point_capacity),
      removed_capacity_(removed_capacity) {}

void FusionInput::clear() noexcept {
  size_ = 0;
  removed_size_ = 0;
  start_ns = end_ns = radar_time_ns = 0;
  sequence = 0;
  mode = FusionMode::kLidar;
  ego = EgoVelocity{};
  stats = FusionStats{};
}

}  // namespace lrodom::core
