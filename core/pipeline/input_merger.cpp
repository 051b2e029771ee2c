#include "core/pipeline/input_merger.hpp"

namespace lrodom::core {

std::optional<InputStream> InputMerger::next(
    const std::array<StreamView, kInputStreams>& streams) noexcept {
  std::optional<std::size_t> first;
  for (std::size_t i = 0; i < kInputStreams; ++i) {
    // Strictly smaller: on equal keys the earlier stream (IMU, radar, LiDAR) wins.
    if (streams[i].head && (!first || *streams[i].head < *streams[*first].head)) first = i;
  }
  if (!first) return std::nullopt;
  const TimeNs key = *streams[*first].head;
  for (const StreamView& s : streams) {
    if (!s.head && s.watermark < key) return std::nullopt;  // it may still deliver earlier
  }
  stats_.out_of_order += key < last_key_;
  last_key_ = key > last_key_ ? key : last_key_;
  ++stats_.released;
  return static_cast<InputStream>(*first);
}

bool InputMerger::all_finished(const std::array<StreamView, kInputStreams>& streams) noexcept {
  for (const StreamView& s : streams) {
    if (s.head || s.watermark != kStreamFinished) return false;
  }
  return true;
}

}  // namespace lrodom::core
