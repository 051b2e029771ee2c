#include "core/pipeline/input_merger.hpp"

namespace lrodom::core {

namespace {

constexpr std::size_t kRadar = static_cast<std::size_t>(InputStream::kRadar);

// A time shifted by `by`, kept at the ends of the range (an unstarted or finished stream).
TimeNs shifted(TimeNs t, TimeNs by) noexcept {
  if (t == kStreamFinished || t == std::numeric_limits<TimeNs>::min()) return t;
  return t > kStreamFinished - by ? kStreamFinished - 1 : t + by;
}

}  // namespace

std::optional<InputStream> InputMerger::next(
    const std::array<StreamView, kInputStreams>& streams) noexcept {
  // The streams on one time line: radar cycles' keys and their stream's watermark moved by the
  // lead.
  std::array<StreamView, kInputStreams> placed = streams;
  StreamView& radar = placed[kRadar];
  if (radar.head) radar.head = shifted(*radar.head, radar_lead_ns_);
  radar.watermark = shifted(radar.watermark, radar_lead_ns_);

  std::optional<std::size_t> first;
  for (std::size_t i = 0; i < kInputStreams; ++i) {
    // Strictly smaller: on equal keys the earlier stream (IMU, radar, LiDAR) wins.
    if (placed[i].head && (!first || *placed[i].head < *placed[*first].head)) first = i;
  }
  if (!first) return std::nullopt;
  const TimeNs key = *placed[*first].head;
  for (const StreamView& s : placed) {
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
