#include "tools/inspect/inspect_pcap.hpp"

#include <array>
#include <cmath>
#include <map>
#include <string_view>
#include <vector>

#include "drivers/capture/pcap_udp_reader.hpp"
#include "drivers/velodyne/packet_decoder.hpp"
#include "drivers/velodyne/scan_assembler.hpp"
#include "tools/inspect/progress.hpp"
#include "tools/inspect/summary.hpp"

namespace lrodom::tools {
namespace {

namespace vd = drivers::velodyne;
using core::LidarScan;
using core::TimeNs;

struct ScanRecord {
  std::size_t points;
  bool partial;
};

// Collects per-scan facts and, when asked, writes every point as a CSV row.
class ReportingSink : public vd::ScanSink {
 public:
  ReportingSink(std::size_t capacity, std::FILE* csv) : scan_(capacity), csv_(csv) {
    if (csv_ != nullptr) std::fputs("scan,time_ns,x,y,z,intensity,ring,azimuth_deg\n", csv_);
  }
  LidarScan* begin_scan() noexcept override { return &scan_; }
  void publish_scan() noexcept override {
    const auto pts = scan_.points();
    records.push_back({pts.size(), scan_.partial});
    if (csv_ == nullptr) return;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto& p = pts[i];
      std::fprintf(csv_, "%llu,%lld,%.4f,%.4f,%.4f,%.0f,%u,%.2f\n",
                   static_cast<unsigned long long>(scan_.sequence),
                   static_cast<long long>(scan_.point_time(i)), p.x, p.y, p.z, p.intensity,
                   static_cast<unsigned>(p.ring), p.azimuth_cdeg / 100.0);
    }
  }
  std::vector<ScanRecord> records;

 private:
  LidarScan scan_;
  std::FILE* csv_;
};

struct PositionSummary {
  std::uint64_t packets = 0;
  std::uint64_t malformed = 0;
  std::array<std::uint64_t, 4> pps{};  // absent, synchronizing, locked, error
  std::string last_nmea;
};

void print_counters(std::FILE* out, const char* title,
                    const std::vector<std::pair<std::string_view, std::uint64_t>>& counters) {
  bool any = false;
  for (const auto& [name, value] : counters) {
    if (value == 0) continue;
    if (!any) std::fprintf(out, "  %s:", title);
    std::fprintf(out, " %.*s=%llu", static_cast<int>(name.size()), name.data(),
                 static_cast<unsigned long long>(value));
    any = true;
  }
  if (any) std::fputc('\n', out);
}

// Models whose packet period matches the observed cadence within 5 percent.
std::string models_matching(double period_us, core::ReturnMode mode) {
  std::string names;
  for (auto m : vd::kSupportedModels) {
    const double nominal = vd::packet_duration_us(*vd::find_model_spec(m), mode);
    if (std::abs(period_us - nominal) < 0.05 * nominal) {
      if (!names.empty()) names += ", ";
      names += std::string(core::to_string(m));
    }
  }
  return names.empty() ? "none of the supported models" : names;
}

void report_lidar(std::FILE* out, const vd::ScanAssembler& assembler,
                  const std::vector<ScanRecord>& scans, const std::vector<double>& intervals_us,
                  bool model_forced) {
  const vd::ScanAssemblerStats& s = assembler.stats();
  std::fprintf(out, "lidar data packets: %llu decoded\n",
               static_cast<unsigned long long>(s.data_packets));
  print_counters(out, "skipped",
                 {{"wrong_length", s.wrong_length},
                  {"bad_block_flag", s.bad_block_flag},
                  {"bad_azimuth", s.bad_azimuth},
                  {"unknown_product", s.unknown_product},
                  {"unknown_return_mode", s.unknown_return_mode},
                  {"out_of_order", s.out_of_order},
                  {"overlapping", s.overlapping}});
  print_counters(out, "timeline restarted", {{"time_jumps", s.time_jumps}});
  print_counters(out, "noted",
                 {{"product_mismatch", s.product_mismatch},
                  {"model_changes", s.model_changes},
                  {"bad_timestamp", s.bad_timestamp},
                  {"stalled_scans", s.stalled_scans},
                  {"overflow_points", s.overflow_points}});
  if (s.data_packets == 0) return;
  const auto model = assembler.model();
  std::fprintf(out, "  model: %s%s, return mode %s\n", std::string(core::to_string(model)).c_str(),
               model_forced ? " (from --model)" : " (from the product id)",
               std::string(core::to_string(assembler.return_mode())).c_str());
  const Spread interval = spread_of(intervals_us);
  if (!intervals_us.empty()) {
    const double nominal =
        vd::packet_duration_us(*vd::find_model_spec(model), assembler.return_mode());
    std::fprintf(out, "  packet interval (sensor clock): median %.1f us, %s sends every %.1f us\n",
                 interval.median, std::string(core::to_string(model)).c_str(), nominal);
    if (std::abs(interval.median - nominal) > 0.2 * nominal) {
      std::fprintf(out,
                   "  WARNING: the packets' cadence does not fit a %s; it fits %s. The product "
                   "id may be wrong: try --model.\n",
                   std::string(core::to_string(model)).c_str(),
                   models_matching(interval.median, assembler.return_mode()).c_str());
    }
  }
  std::size_t complete = 0;
  std::vector<double> sizes;
  std::vector<double> complete_sizes;
  for (const ScanRecord& r : scans) {
    sizes.push_back(static_cast<double>(r.points));
    if (!r.partial) {
      ++complete;
      complete_sizes.push_back(static_cast<double>(r.points));
    }
  }
  std::fprintf(out, "  rotations: %zu scans, %zu complete, %zu partial (first/last or after loss)\n",
               scans.size(), complete, scans.size() - complete);
  const Spread pts = spread_of(complete == 0 ? sizes : complete_sizes);
  std::fprintf(out, "  points per %s scan: min %.0f, median %.0f, max %.0f\n",
               complete > 0 ? "complete" : "partial", pts.min, pts.median, pts.max);
  if (const double hz = assembler.rotation_rate_hz(); hz > 0) {
    std::fprintf(out, "  rotation rate: %.2f Hz (%.0f rpm)\n", hz, hz * 60.0);
  }
  std::fprintf(out, "  gaps: %llu (%llu packets missing), invalid returns (no echo): %llu\n",
               static_cast<unsigned long long>(s.gaps),
               static_cast<unsigned long long>(s.missing_packets),
               static_cast<unsigned long long>(s.invalid_returns));
}

void report_position(std::FILE* out, const PositionSummary& p) {
  std::fprintf(out, "position packets: %llu", static_cast<unsigned long long>(p.packets));
  if (p.packets > 0) {
    std::fprintf(out, ", PPS absent %llu / synchronizing %llu / locked %llu / error %llu",
                 static_cast<unsigned long long>(p.pps[0]), static_cast<unsigned long long>(p.pps[1]),
                 static_cast<unsigned long long>(p.pps[2]),
                 static_cast<unsigned long long>(p.pps[3]));
  }
  std::fputc('\n', out);
  if (p.malformed > 0) {
    std::fprintf(out, "  skipped: wrong_length=%llu\n", static_cast<unsigned long long>(p.malformed));
  }
  if (p.packets > 0) {
    std::fprintf(out, "  last NMEA sentence: %s\n",
                 p.last_nmea.empty() ? "(none)" : p.last_nmea.c_str());
  }
}

}  // namespace

int inspect_pcap(const PcapInspectOptions& options, std::FILE* out) {
  const std::array<std::uint16_t, 2> ports = {options.data_port, options.position_port};
  std::string error;
  auto reader = drivers::capture::PcapUdpReader::open(options.path, ports, error);
  if (!reader) {
    std::fprintf(stderr, "lrodom-inspect: %s\n", error.c_str());
    return 1;
  }
  std::FILE* csv = nullptr;
  if (!options.csv_path.empty()) {
    csv = std::fopen(options.csv_path.c_str(), "w");
    if (csv == nullptr) {
      std::fprintf(stderr, "lrodom-inspect: %s: cannot open for writing\n", options.csv_path.c_str());
      return 1;
    }
  }
  vd::ScanAssemblerConfig config;
  config.model = options.model;
  config.cut_azimuth_deg = options.cut_azimuth_deg;
  ReportingSink sink(vd::ScanAssembler::worst_case_points(
                         options.model.value_or(core::LidarModel::kUnknown)),
                     csv);
  vd::ScanAssembler assembler(config, sink);
  PositionSummary position;
  std::vector<double> intervals_us;
  std::optional<TimeNs> first_time;
  std::optional<TimeNs> clock_offset;  // sensor time minus capture time, first data packet
  TimeNs last_time = 0;
  std::map<std::uint16_t, std::uint64_t> per_port;
  Progress progress(reader->file_size());

  drivers::capture::CapturedDatagram d;
  drivers::capture::ReadStatus status;
  while ((status = reader->next(d)) == drivers::capture::ReadStatus::kDatagram) {
    if (!first_time) first_time = d.capture_time_ns;
    last_time = d.capture_time_ns;
    ++per_port[d.dst_port];
    if (d.dst_port == options.data_port) {
      const auto before = assembler.last_packet_time();
      assembler.add_packet(d.payload, d.capture_time_ns);
      const auto after = assembler.last_packet_time();
      if (before && after && *after != *before) {
        intervals_us.push_back(static_cast<double>(*after - *before) * 1e-3);
      }
      if (!clock_offset && after) clock_offset = *after - d.capture_time_ns;
    } else {
      vd::PositionPacket p{};
      if (vd::parse_position_packet(d.payload, p) != vd::PacketStatus::kOk) {
        ++position.malformed;
      } else {
        ++position.packets;
        ++position.pps[static_cast<std::size_t>(p.pps())];
        if (p.nmea_length > 0) position.last_nmea = std::string(p.nmea_sentence());
      }
    }
    progress.update(reader->bytes_consumed());
  }
  progress.finish();
  assembler.flush();
  if (csv != nullptr) std::fclose(csv);

  const auto cs = reader->stats();
  std::fprintf(out, "capture: %s, %llu records, %llu bytes\n", options.path.c_str(),
               static_cast<unsigned long long>(cs.records),
               static_cast<unsigned long long>(reader->file_size()));
  if (first_time) {
    std::fprintf(out, "  time span: %s .. %s (%.6f s)\n", format_utc(*first_time).c_str(),
                 format_utc(last_time).c_str(), core::to_seconds(last_time - *first_time));
  }
  std::fprintf(out, "  udp datagrams:");
  for (const auto& [port, count] : per_port) {
    std::fprintf(out, " port %u: %llu", static_cast<unsigned>(port),
                 static_cast<unsigned long long>(count));
  }
  std::fputc('\n', out);
  std::vector<std::pair<std::string_view, std::uint64_t>> skipped;
  drivers::capture::for_each_counter(cs, [&](std::string_view name, std::uint64_t value) {
    if (name != "records" && name != "datagrams") skipped.emplace_back(name, value);
  });
  print_counters(out, "capture skipped/noted", skipped);
  report_lidar(out, assembler, sink.records, intervals_us, options.model.has_value());
  if (clock_offset) {
    std::fprintf(out, "  sensor clock minus capture clock: %+.6f s (top-of-hour time joined with "
                 "the capture's hour)\n", core::to_seconds(*clock_offset));
  }
  report_position(out, position);
  if (csv != nullptr) std::fprintf(out, "points written to %s\n", options.csv_path.c_str());
  if (status == drivers::capture::ReadStatus::kError) {
    std::fprintf(stderr, "lrodom-inspect: %.*s\n", static_cast<int>(reader->error().size()),
                 reader->error().data());
    return 1;
  }
  return 0;
}

}  // namespace lrodom::tools
