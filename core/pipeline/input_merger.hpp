#pragma once
// The watermark of DESIGN.md, in one place: which of the three input streams (IMU samples, radar
// cycles, LiDAR scans) the core hands to the pipeline next, so that the pipeline sees one order,
// a pure function of the inputs' times, however the driver threads were scheduled.
//
// Each stream is in key order by itself (the producer's StreamWatermark drops what is not) and
// publishes a watermark: every item with a key at or below it has been pushed. The merger looks
// at each stream's oldest unread item (its head) and watermark and releases the head with the
// smallest key once no stream can still deliver anything earlier: every stream without a head
// has a watermark at or past that key. Equal keys go IMU, then radar, then LiDAR. Nothing is
// stored here: the items stay in the caller's rings (the daemon) or queues (single-threaded
// replays) until released.
//
// Keys: an IMU sample's time, a radar cycle's measurement time, a LiDAR scan's end. A scan
// goes once the IMU has delivered every sample up to its end, and before the sample past it:
// the filter holds the last sample up to the end, as it would anyway, for it takes a sample
// only once it has reached the sample's time. Waiting for the sample past the end would add up
// to an IMU period to every scan's latency. Radar cycles are placed radar_lead_ns after their
// time: a scan uses the cycles measured radar_lead_ns or more before its end, and waits for
// those only. A cycle measured later comes after the scan: a radar's list is on the bus for
// tens of milliseconds after its measurement, and waiting for it would add that to every
// scan's latency. The pipeline puts the cycles back among the IMU samples by time (it feeds
// the filter well behind the IMU) and gives the filter a cycle that came after its scan as a
// measurement of the past (lio_filter.hpp).

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>

#include "core/common/stream_watermark.hpp"
#include "core/common/time.hpp"

namespace lrodom::core {

enum class InputStream : std::uint8_t { kImu, kRadar, kLidar };
inline constexpr std::size_t kInputStreams = 3;

struct StreamView {
  std::optional<TimeNs> head;  // the oldest unread item's key (a scan: its end), if any
  TimeNs watermark = std::numeric_limits<TimeNs>::min();
};

struct MergerStats {
  std::uint64_t released = 0;
  // Released with a key below one released before: a producer broke its watermark (it is still
  // handed on; the pipeline counts it as late and drops it).
  std::uint64_t out_of_order = 0;
};

class InputMerger {
 public:
  explicit InputMerger(TimeNs radar_lead_ns = 0) noexcept : radar_lead_ns_(radar_lead_ns) {}

  // The stream whose head goes next, or nullopt while the watermarks still hold it back (or
  // nothing is left: all_finished()). The caller then pops that head and hands it on.
  std::optional<InputStream> next(const std::array<StreamView, kInputStreams>& streams) noexcept;

  // Every stream finished and drained.
  static bool all_finished(const std::array<StreamView, kInputStreams>& streams) noexcept;

  const MergerStats& stats() const noexcept { return stats_; }

 private:
  TimeNs radar_lead_ns_;
  TimeNs last_key_ = std::numeric_limits<TimeNs>::min();
  MergerStats stats_;
};

}  // namespace lrodom::core
