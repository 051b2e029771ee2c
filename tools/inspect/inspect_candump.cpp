#include "tools/inspect/inspect_candump.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <tuple>

#include "drivers/capture/candump_line.hpp"
#include "drivers/capture/candump_reader.hpp"
#include "drivers/io/can_dispatcher.hpp"
#include "tools/inspect/progress.hpp"
#include "tools/inspect/summary.hpp"

namespace lrodom::tools {
namespace {

namespace io = drivers::io;
using core::TimeNs;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// What the report needs of one bus beyond the dispatcher's own counters.
struct BusReport {
  std::string name;
  std::optional<TimeNs> first;
  TimeNs last = 0;
  std::unique_ptr<io::CanDispatcher> dispatcher;
  std::map<std::tuple<bool, bool, std::uint32_t>, std::uint64_t> frames_by_id;  // error, ext, id
  std::vector<double> targets_per_cycle;
  std::vector<TimeNs> cycle_times;
  std::vector<TimeNs> imu_times;
};

class CsvFile {
 public:
  bool open(const std::string& path, const char* header) {
    if (path.empty()) return true;
    file_ = std::fopen(path.c_str(), "w");
    if (file_ != nullptr) std::fputs(header, file_);
    return file_ != nullptr;
  }
  ~CsvFile() {
    if (file_ != nullptr) std::fclose(file_);
  }
  std::FILE* get() const { return file_; }

 private:
  std::FILE* file_ = nullptr;
};

void write_radar_rows(std::FILE* csv, const core::RadarScan& s) {
  for (std::size_t i = 0; i < s.count; ++i) {
    const core::RadarPoint& p = s.points[i];
    std::fprintf(csv, "%u,%lld,%.2f,%.2f,%.2f,%.2f,%.1f,%.1f,%.3f,%.3f,%.3f\n", s.cycle_count,
                 static_cast<long long>(s.time_ns), p.range_m, p.azimuth_rad * kRadToDeg,
                 p.elevation_rad * kRadToDeg, p.radial_speed_mps, p.rcs_dbsm, p.snr_db, p.x, p.y,
                 p.z);
  }
}

void write_imu_row(std::FILE* csv, const core::ImuSample& m) {
  std::fprintf(csv, "%lld,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f\n", static_cast<long long>(m.time_ns),
               m.gyro_radps[0], m.gyro_radps[1], m.gyro_radps[2], m.accel_mps2[0],
               m.accel_mps2[1], m.accel_mps2[2]);
}

// Median interval of a time series and the intervals longer than 1.5 times it.
struct Cadence {
  double rate_hz = 0;
  std::size_t gaps = 0;
  double longest_s = 0;
};
Cadence cadence_of(const std::vector<TimeNs>& times) {
  Cadence c;
  if (times.size() < 2) return c;
  std::vector<double> dt;
  for (std::size_t i = 1; i < times.size(); ++i) dt.push_back(core::to_seconds(times[i] - times[i - 1]));
  const Spread s = spread_of(dt);
  if (s.median <= 0) return c;
  c.rate_hz = 1.0 / s.median;
  c.longest_s = s.max;
  for (double d : dt) c.gaps += d > 1.5 * s.median ? 1 : 0;
  return c;
}

void print_nonzero(std::FILE* out, const char* title,
                   std::initializer_list<std::pair<const char*, std::uint64_t>> counters) {
  bool any = false;
  for (const auto& [name, n] : counters) {
    if (n == 0) continue;
    std::fprintf(out, "%s %s=%llu", any ? "" : title, name, static_cast<unsigned long long>(n));
    any = true;
  }
  if (any) std::fputc('\n', out);
}

// The interfaces a log names, in order of appearance, for a report per bus. Nullopt (with a
// message) when there are more than a reader can map.
std::optional<std::vector<std::string>> interfaces_in(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> names;
  std::string line;
  drivers::capture::CandumpLine parsed;
  while (std::getline(in, line)) {
    if (drivers::capture::parse_candump_line(line, parsed) !=
        drivers::capture::CandumpLineStatus::kFrame) {
      continue;
    }
    if (std::find(names.begin(), names.end(), parsed.interface) != names.end()) continue;
    if (names.size() == drivers::can::kMaxBuses) {
      std::fprintf(stderr, "lrodom-inspect: %s names more than %zu interfaces; choose with "
                   "--interface\n", path.c_str(), drivers::can::kMaxBuses);
      return std::nullopt;
    }
    names.emplace_back(parsed.interface);
  }
  return names;
}

void print_bus(std::FILE* out, const BusReport& b) {
  const io::CanDispatchStats& s = b.dispatcher->stats();
  std::fprintf(out, "bus %s: %llu frames", b.name.c_str(),
               static_cast<unsigned long long>(s.frames));
  if (b.first) {
    std::fprintf(out, ", %s .. %s (%.6f s)", format_utc(*b.first).c_str(),
                 format_utc(b.last).c_str(), core::to_seconds(b.last - *b.first));
  }
  std::fputc('\n', out);
  std::fprintf(out, "  frames by id:");
  int column = 0;
  for (const auto& [key, count] : b.frames_by_id) {
    const auto& [error, extended, id] = key;
    if (column++ % 6 == 0) std::fprintf(out, "\n   ");
    if (error) {
      std::fprintf(out, " error:%llu", static_cast<unsigned long long>(count));
    } else {
      std::fprintf(out, extended ? " %08X:%llu" : " %03X:%llu", id,
                   static_cast<unsigned long long>(count));
    }
  }
  std::fputc('\n', out);
  if (const auto* radar = b.dispatcher->radar()) {
    const auto& r = radar->stats();
    const Spread t = spread_of(b.targets_per_cycle);
    const Cadence c = cadence_of(b.cycle_times);
    std::fprintf(out,
                 "  radar (base 0x%03X): %llu cycles complete, %llu dropped; targets per cycle "
                 "min %.0f, median %.0f, max %.0f; %.2f cycles/s\n",
                 radar->config().base_id, static_cast<unsigned long long>(r.cycles_complete),
                 static_cast<unsigned long long>(r.dropped.total()), t.min, t.median, t.max,
                 c.rate_hz);
    const auto& d = r.dropped;
    print_nonzero(out, "    cycles dropped by reason:",
                  {{"header_out_of_order", d.header_out_of_order},
                   {"target_beyond_count", d.target_beyond_count},
                   {"target_repeated", d.target_repeated},
                   {"target_missing", d.target_missing},
                   {"new_header_before_completion", d.new_header_before_completion},
                   {"wrong_dlc", d.wrong_dlc}});
    print_nonzero(out, "    frames not assembled:",
                  {{"skipped_no_cycle_open", r.frames_skipped},
                   {"wrong_dlc", r.wrong_dlc_frames},
                   {"remote", r.remote_frames},
                   {"fd", r.fd_frames}});
  }
  if (const auto* imu = b.dispatcher->imu()) {
    const auto& m = imu->stats();
    const Cadence c = cadence_of(b.imu_times);
    std::fprintf(out,
                 "  imu: %llu samples, %.1f Hz, %zu gaps (longest %.3f s); dropped: incomplete "
                 "%llu, out of range %llu, no sample time %llu; clock restarts %llu, delayed "
                 "frames %llu\n",
                 static_cast<unsigned long long>(m.samples), c.rate_hz, c.gaps, c.longest_s,
                 static_cast<unsigned long long>(m.incomplete_dropped),
                 static_cast<unsigned long long>(m.out_of_range),
                 static_cast<unsigned long long>(m.no_sample_time),
                 static_cast<unsigned long long>(m.clock.restarts()),
                 static_cast<unsigned long long>(m.clock.delayed));
    print_nonzero(out, "    frames dropped:",
                  {{"wrong_dlc", m.wrong_dlc},
                   {"not_classic", m.not_classic},
                   {"no_group", m.no_group},
                   {"after_complete", m.after_complete},
                   {"time_not_increasing", m.time_not_increasing},
                   {"sensor_error_reports", m.sensor_errors}});
  }
  std::fprintf(out, "  unclaimed ids: %llu frames", static_cast<unsigned long long>(s.unclaimed_frames));
  std::fputc('\n', out);
  bool any = false;
  s.errors.for_each_counter([&](const char* name, std::uint64_t n) {
    if (n == 0) return;
    std::fprintf(out, "%s %s=%llu", any ? "" : "  error frames:", name,
                 static_cast<unsigned long long>(n));
    any = true;
  });
  if (any) std::fputc('\n', out);
}

}  // namespace

int inspect_candump(const CandumpInspectOptions& options, std::FILE* out) {
  std::vector<std::string> interfaces = options.interfaces;
  if (interfaces.empty()) {
    auto found = interfaces_in(options.path);
    if (!found) return 1;
    interfaces = std::move(*found);
  }
  std::vector<BusReport> buses;
  std::vector<drivers::capture::CandumpBus> table;
  // A log with no frame at all still gets a (silent) bus, so the report says so.
  const std::size_t bus_count = std::max<std::size_t>(interfaces.size(), 1);
  for (std::size_t i = 0; i < bus_count; ++i) {
    io::CanBusConfig config;
    config.bus = static_cast<std::uint8_t>(i);
    if (options.radar) {
      config.radar = drivers::smartmicro::RadarCycleConfig{};
      config.radar->base_id = options.radar_base_id;
      config.radar->layout = options.radar_layout;
    }
    if (options.imu) config.imu = drivers::xsens::ImuSampleAssemblerConfig{};
    BusReport report;
    report.name = interfaces.empty() ? "(none)" : interfaces[i];
    try {
      report.dispatcher = std::make_unique<io::CanDispatcher>(config);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "lrodom-inspect: %s\n", e.what());
      return 1;
    }
    buses.push_back(std::move(report));
  }
  for (std::size_t i = 0; i < interfaces.size(); ++i) {
    table.push_back({interfaces[i], static_cast<std::uint8_t>(i)});
  }
  std::string error;
  auto reader = drivers::capture::CandumpReader::open(options.path, table, error);
  if (!reader) {
    std::fprintf(stderr, "lrodom-inspect: %s\n", error.c_str());
    return 1;
  }
  CsvFile radar_csv;
  CsvFile imu_csv;
  if (!radar_csv.open(options.radar_csv_path,
                      "cycle,time_ns,range,azimuth_deg,elevation_deg,radial_speed,rcs,snr,x,y,z\n") ||
      !imu_csv.open(options.imu_csv_path, "time_ns,gx,gy,gz,ax,ay,az\n")) {
    std::fprintf(stderr, "lrodom-inspect: cannot open a CSV file for writing\n");
    return 1;
  }

  Progress progress(reader->file_size());
  std::optional<TimeNs> first;
  TimeNs last = 0;
  drivers::can::CanFrame frame;
  drivers::capture::CandumpReadStatus status;
  while ((status = reader->next(frame)) == drivers::capture::CandumpReadStatus::kFrame) {
    if (!first) first = frame.time_ns;
    last = frame.time_ns;
    BusReport& b = buses[frame.bus];
    if (!b.first) b.first = frame.time_ns;
    b.last = frame.time_ns;
    ++b.frames_by_id[{frame.error(), frame.extended(), frame.error() ? 0u : frame.id}];
    switch (b.dispatcher->dispatch(frame)) {
      case io::DispatchOutcome::kRadarScan: {
        const core::RadarScan& s = b.dispatcher->radar_scan();
        b.targets_per_cycle.push_back(s.count);
        b.cycle_times.push_back(s.time_ns);
        if (radar_csv.get() != nullptr) write_radar_rows(radar_csv.get(), s);
        break;
      }
      case io::DispatchOutcome::kImuSample:
        b.imu_times.push_back(b.dispatcher->imu_sample().time_ns);
        if (imu_csv.get() != nullptr) write_imu_row(imu_csv.get(), b.dispatcher->imu_sample());
        break;
      case io::DispatchOutcome::kNothing:
        break;
    }
    progress.update(reader->bytes_consumed());
  }
  progress.finish();

  std::fprintf(out, "candump: %s, %s\n", options.path.c_str(),
               drivers::capture::to_string(reader->stats()).c_str());
  if (first) {
    std::fprintf(out, "  time span: %s .. %s (%.6f s)\n", format_utc(*first).c_str(),
                 format_utc(last).c_str(), core::to_seconds(last - *first));
  }
  for (const BusReport& b : buses) print_bus(out, b);
  if (status == drivers::capture::CandumpReadStatus::kError) {
    std::fprintf(stderr, "lrodom-inspect: %.*s\n", static_cast<int>(reader->error().size()),
                 reader->error().data());
    return 1;
  }
  return 0;
}

}  // namespace lrodom::tools
