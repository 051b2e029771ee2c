#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "core/common/lidar_model.hpp"
#include "core/common/lidar_point.hpp"
#include "core/common/time.hpp"

namespace lrodom::core {

// What happened while a scan was assembled. Counted, never logged per event.
struct LidarScanCounters {
  std::uint32_t packets = 0;          // data packets that contributed points
  std::uint32_t gaps = 0;             // places where packets went missing inside this scan
  std::uint32_t missing_packets = 0;  // packets estimated lost across those gaps
  std::uint32_t invalid_returns = 0;  // records with distance 0 (no echo)
  std::uint32_t overflow_points = 0;  // returns dropped because the scan was at capacity
};

// One revolution of a spinning LiDAR. Storage is allocated once, at construction; clear() and
// grow() never allocate, so a scan can live in a ring slot and be refilled forever. Neither
// copyable nor movable: a scan moves by copy_from() into storage of its own, never by handing
// over (and so freeing or allocating) its points on a real-time path.
class LidarScan {
 public:
  explicit LidarScan(std::size_t capacity);
  LidarScan(LidarScan&&) = delete;
  LidarScan& operator=(LidarScan&&) = delete;
  LidarScan(const LidarScan&) = delete;
  LidarScan& operator=(const LidarScan&) = delete;

  // Forgets points and metadata; capacity is kept.
  void clear() noexcept;

  // Appends up to n uninitialised points for the caller to fill; those beyond capacity are
  // counted as overflow. Returns the new points.
  std::span<LidarPoint> grow(std::size_t n) noexcept;

  // Copies points and metadata from another scan, up to this scan's capacity.
  void copy_from(const LidarScan& other) noexcept;

  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return capacity_; }
  bool empty() const noexcept { return size_ == 0; }
  std::span<const LidarPoint> points() const noexcept { return {points_.get(), size_}; }
  std::span<LidarPoint> points() noexcept { return {points_.get(), size_}; }

  // Absolute firing time of point i.
  TimeNs point_time(std::size_t i) const noexcept {
    return start_ns + static_cast<TimeNs>(points_[i].time_offset_ns);
  }

  std::uint64_t sequence = 0;  // scans since the assembler started, 0-based
  TimeNs start_ns = 0;         // firing time of the first point
  TimeNs end_ns = 0;           // firing time of the last point
  LidarModel model = LidarModel::kUnknown;
  ReturnMode return_mode = ReturnMode::kUnknown;
  // True when the scan is not a whole turn from cut to cut: the first revolution after start-up,
  // the one after a loss that hid the cut, or the last of a capture.
  bool partial = false;
  // Host CLOCK_REALTIME when the driver handed the finished scan on (0: not handed by a driver),
  // for the daemon's scan-to-output latency.
  TimeNs ready_host_ns = 0;
  LidarScanCounters counters;

 private:
  std::unique_ptr<LidarPoint[]> points_;
  std::size_t capacity_ = 0;
  std::size_t size_ = 0;
};

}  // namespace lrodom::core
