#pragma once
// Cuts the stream of Velodyne data packets into revolutions (LidarScans) at a configurable
// azimuth, stamping every point with its own firing time on the host time base.

#include <cstdint>
#include <optional>

#include "core/common/lidar_model.hpp"
#include "core/common/lidar_scan.hpp"
#include "core/common/time.hpp"
#include "drivers/clock/clock_mapper.hpp"
#include "drivers/velodyne/packet_decoder.hpp"
#include "drivers/velodyne/velodyne_model.hpp"
#include "drivers/velodyne/velodyne_packet.hpp"

namespace lrodom::drivers::velodyne {

// Where completed scans go. The live driver hands out ring slots; tools and tests keep their own.
class ScanSink {
 public:
  virtual ~ScanSink() = default;
  // An empty scan to fill, or nullptr when the consumer is behind (that scan is then dropped
  // and counted). The assembler clears it before use.
  virtual core::LidarScan* begin_scan() noexcept = 0;
  // The scan returned by the last begin_scan() is complete.
  virtual void publish_scan() noexcept = 0;
};

enum class PacketTimeSource : std::uint8_t {
  // The packet's top-of-hour microseconds joined with the hour of the receive time: exact
  // firing times when the sensor is synchronised (PPS/GPS); a fixed offset of up to half an
  // hour otherwise.
  kSensorTopOfHour,
  // The receive time minus the packet's own duration: no synchronisation needed, but network
  // and kernel jitter land on the points.
  kReceive,
};

struct ScanAssemblerConfig {
  double cut_azimuth_deg = 0.0;               // a revolution starts when the head passes this
  std::optional<core::LidarModel> model;      // overrides the packet's product id when set
  PacketTimeSource time_source = PacketTimeSource::kSensorTopOfHour;
  std::size_t scan_capacity = 0;              // points; 0 = the model's worst case at 300 rpm
  // A revolution that has not closed after this long is closed anyway (the head stopped).
  core::TimeNs max_scan_duration_ns = core::kNsPerSec;
  // Set: the sensor's clock runs free (no PPS), and published scans are moved onto the host
  // base through this mapper, fed with each packet's last firing and its receive time
  // (docs/clock_mapping.md). Unset: the packet times are used as they are (a PPS-locked sensor,
  // or kReceive).
  std::optional<ClockMapperConfig> host_clock;
};

// The mapper's settings for a free-running Velodyne: its packet times in nanoseconds.
ClockMapperConfig free_running_lidar_clock() noexcept;

struct ScanAssemblerStats {
  std::uint64_t data_packets = 0;       // packets decoded into points
  std::uint64_t wrong_length = 0;       // payloads that are not 1206 bytes
  std::uint64_t bad_block_flag = 0;
  std::uint64_t bad_azimuth = 0;
  std::uint64_t unknown_product = 0;    // product id unknown and no model configured
  std::uint64_t unknown_return_mode = 0;
  std::uint64_t product_mismatch = 0;   // decoded as the configured model despite its product id
  std::uint64_t model_changes = 0;      // model or return mode changed mid-stream
  std::uint64_t bad_timestamp = 0;      // top-of-hour field >= one hour; receive time used
  std::uint64_t out_of_order = 0;       // not newer than their predecessor, dropped
  // Starting before the previous packet's last firing, dropped: wrong timestamps or a wrong
  // configured model (one whose packets last longer than the sensor's).
  std::uint64_t overlapping = 0;
  // The sensor clock stepped back (3 older packets in a row) or forward past
  // max_scan_duration_ns: the open scan closes, partial, and a new timeline starts.
  std::uint64_t time_jumps = 0;
  std::uint64_t gaps = 0;               // holes in the packet stream
  std::uint64_t missing_packets = 0;    // packets estimated lost in those holes
  std::uint64_t scans_published = 0;
  std::uint64_t scans_dropped = 0;      // completed while the sink had no room
  std::uint64_t partial_scans = 0;
  std::uint64_t stalled_scans = 0;      // closed by max_scan_duration_ns
  std::uint64_t invalid_returns = 0;
  std::uint64_t overflow_points = 0;
  ClockMapperStats host_clock;  // with a free-running clock: delayed packets, restarts
};

// Joins a top-of-hour timestamp with the hour of `reference`, choosing the hour that puts the
// result within half an hour of the reference.
core::TimeNs join_top_of_hour(std::uint32_t us_past_hour, core::TimeNs reference) noexcept;

class ScanAssembler {
 public:
  // Preallocates the scratch scan used while the sink is full. Throws std::invalid_argument for
  // a bad configuration (start-up only).
  ScanAssembler(const ScanAssemblerConfig& config, ScanSink& sink);

  // Feeds one UDP payload from the data port, received at `receive_time` (host clock).
  // Returns kOk or why the packet was skipped (also counted in stats()).
  PacketStatus add_packet(std::span<const std::uint8_t> payload, core::TimeNs receive_time) noexcept;

  // Publishes the revolution in progress, if any, flagged partial (end of a capture).
  void flush() noexcept;

  const ScanAssemblerStats& stats() const noexcept { return stats_; }
  // The model and return mode of the last decoded packet.
  core::LidarModel model() const noexcept { return spec_ ? spec_->model : core::LidarModel::kUnknown; }
  core::ReturnMode return_mode() const noexcept { return mode_; }
  // The head's speed measured from consecutive packets, in revolutions per second (0 until two
  // consecutive packets have been seen).
  double rotation_rate_hz() const noexcept { return rate_cdeg_per_ns_ * 1e9 / 36000.0; }
  // Firing time of the last accepted packet's first block, if any.
  std::optional<core::TimeNs> last_packet_time() const noexcept { return last_packet_time_; }
  // The earliest end a scan not yet published can have: the end so far of the scan being filled
  // (its later points only move it on), else the last accepted packet's first firing; nullopt
  // before the first packet. Not the last packet's time alone: a scan's last packets may hold
  // no returns at all (smoke, sky), and its end is then its last point's, packets earlier.
  // On the host base, as the scans are published: the open scan is moved by the offset it
  // opened with, so its bound holds however the mapping moves meanwhile.
  std::optional<core::TimeNs> unpublished_end_bound() const noexcept {
    if (scan_ != nullptr) return scan_->end_ns + scan_offset_ns_;
    if (last_packet_time_) return *last_packet_time_ + host_offset_ns_;
    return std::nullopt;
  }
  // A revolution is being filled (flush() would publish it).
  bool has_open_scan() const noexcept { return scan_ != nullptr; }
  // Host minus sensor time, as the last packet mapped it; 0 with the packet times used as is.
  core::TimeNs host_offset_ns() const noexcept { return host_offset_ns_; }
  // The points-per-scan capacity in use.
  std::size_t scan_capacity() const noexcept { return scratch_.capacity(); }

  // Worst-case points in one revolution of `model` at 300 rpm, the slowest supported speed.
  static std::size_t worst_case_points(core::LidarModel model) noexcept;

 private:
  PacketStatus select_model(const DataPacket& packet) noexcept;
  core::TimeNs period_ns() const noexcept;  // nominal packet period of the current model/mode
  core::TimeNs packet_time(const DataPacket& packet, core::TimeNs receive_time) noexcept;
  void restart_timeline() noexcept;
  void note_gap(core::TimeNs packet_start) noexcept;
  // Distributes the decoded returns of the current packet over scans.
  void append_returns(core::TimeNs packet_start) noexcept;
  // Appends decoded_.returns[begin, end) to the open scan.
  void copy_run(std::size_t begin, std::size_t end, core::TimeNs packet_start) noexcept;
  void count_packet_in_scan() noexcept;
  void attribute_gap() noexcept;
  // Azimuth travelled from the cut to `firing_cdeg`, 0..35999.
  int past_cut(std::uint16_t firing_cdeg) const noexcept;
  bool crosses_cut(int past_cut_cdeg, core::TimeNs t) const noexcept;
  void open_scan(int first_past_cut_cdeg, core::TimeNs t) noexcept;
  void close_scan() noexcept;

  // Maps the accepted packet at t (its first firing) with a free-running clock.
  void map_to_host(core::TimeNs t, core::TimeNs receive_time) noexcept;

  ScanAssemblerConfig config_;
  ScanSink& sink_;
  std::optional<ClockMapper> host_clock_;
  core::TimeNs host_offset_ns_ = 0;
  // The open scan's: one offset per revolution (a clock's drift moves it by microseconds in one).
  core::TimeNs scan_offset_ns_ = 0;
  int cut_cdeg_;
  core::LidarScan scratch_;        // receives a scan the sink had no room for
  core::LidarScan* scan_ = nullptr;  // the revolution being filled, if any
  bool scan_from_sink_ = false;

  const ModelSpec* spec_ = nullptr;
  core::ReturnMode mode_ = core::ReturnMode::kUnknown;
  std::uint64_t next_sequence_ = 0;

  DataPacket packet_{};
  DecodedPacket decoded_{};
  std::optional<core::TimeNs> last_packet_time_;
  int last_past_cut_cdeg_ = 0;          // past_cut() of the last point appended
  core::TimeNs last_point_time_ = 0;
  std::uint64_t scan_packet_mark_ = 0;  // data_packets value last counted in the open scan
  std::uint32_t packets_behind_ = 0;     // consecutive packets older than the timeline
  bool pending_gap_ = false;            // a hole was seen just before the current packet
  std::uint32_t pending_missing_ = 0;
  double rate_cdeg_per_ns_ = 0.0;       // head speed, smoothed; 0 = not yet measured
  std::uint16_t last_packet_first_cdeg_ = 0;

  ScanAssemblerStats stats_;
};

}  // namespace lrodom::drivers::velodyne
