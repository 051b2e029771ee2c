// lrodom-inspect: what a sensor capture holds, decoded with lrodom's own drivers.

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "drivers/can/can_frame.hpp"
#include "drivers/velodyne/velodyne_model.hpp"
#include "tools/inspect/inspect_candump.hpp"
#include "tools/inspect/inspect_pcap.hpp"

namespace {

constexpr const char* kUsage =
    "usage: lrodom-inspect pcap FILE [--port N] [--position-port N] [--model NAME]\n"
    "                           [--cut-azimuth DEG] [--csv OUT]\n"
    "  FILE     a pcap or pcapng capture of Velodyne UDP traffic\n"
    "  --port   UDP destination port of data packets (default 2368)\n"
    "  --position-port  port of position packets (default 8308)\n"
    "  --model  vlp16 | puck-hires | hdl32e | vlp32c: decode as this model whatever the\n"
    "           packets' product id says\n"
    "  --cut-azimuth  azimuth in degrees where a revolution starts (default 0)\n"
    "  --csv    write one row per point: scan,time_ns,x,y,z,intensity,ring,azimuth_deg\n"
    "\n"
    "usage: lrodom-inspect candump FILE [--interface NAME]... [--radar-base ID]\n"
    "                              [--radar-layout v5|v8] [--no-radar] [--no-imu]\n"
    "                              [--radar-csv OUT] [--imu-csv OUT]\n"
    "  FILE     a candump -l log with smartmicro radar target lists and Xsens MTi output\n"
    "  --interface  report only this interface, as a bus of its own (repeatable); default:\n"
    "           every interface the log names\n"
    "  --radar-base  CAN id of the radar's header frames (default 0x400)\n"
    "  --radar-layout  radial speed layout of the target frames (default v5)\n"
    "  --radar-csv  one row per target:\n"
    "           cycle,time_ns,range,azimuth_deg,elevation_deg,radial_speed,rcs,snr,x,y,z\n"
    "  --imu-csv    one row per sample: time_ns,gx,gy,gz,ax,ay,az\n";

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "lrodom-inspect: %s\n%s", message.c_str(), kUsage);
  std::exit(2);
}

std::uint16_t parse_port(std::string_view flag, const char* value) {
  char* end = nullptr;
  const long v = std::strtol(value, &end, 10);
  if (end == value || *end != '\0' || v < 1 || v > 65535) {
    fail(std::string(flag) + ": " + value + " is not a UDP port (1..65535)");
  }
  return static_cast<std::uint16_t>(v);
}

int run_pcap(int argc, char** argv) {
  lrodom::tools::PcapInspectOptions options;
  for (int i = 2; i < argc; ++i) {
    const std::string_view arg = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) fail(std::string(arg) + " needs a value");
      return argv[++i];
    };
    if (arg == "--port") {
      options.data_port = parse_port(arg, value());
    } else if (arg == "--position-port") {
      options.position_port = parse_port(arg, value());
    } else if (arg == "--model") {
      const char* name = value();
      options.model = lrodom::drivers::velodyne::parse_model_name(name);
      if (!options.model) fail(std::string("--model: ") + name + " is not a supported model");
    } else if (arg == "--cut-azimuth") {
      const char* text = value();
      char* end = nullptr;
      options.cut_azimuth_deg = std::strtod(text, &end);
      if (end == text || *end != '\0' ||
          !(options.cut_azimuth_deg >= 0 && options.cut_azimuth_deg < 360)) {  // NaN fails too
        fail(std::string("--cut-azimuth: ") + text + " is not an azimuth in [0, 360)");
      }
    } else if (arg == "--csv") {
      options.csv_path = value();
    } else if (!arg.empty() && arg[0] == '-') {
      fail("unknown option " + std::string(arg));
    } else if (options.path.empty()) {
      options.path = arg;
    } else {
      fail("more than one capture file given");
    }
  }
  if (options.path.empty()) fail("pcap needs a capture file");
  if (options.data_port == options.position_port) fail("--port and --position-port are the same");
  return lrodom::tools::inspect_pcap(options, stdout);
}

int run_candump(int argc, char** argv) {
  lrodom::tools::CandumpInspectOptions options;
  for (int i = 2; i < argc; ++i) {
    const std::string_view arg = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) fail(std::string(arg) + " needs a value");
      return argv[++i];
    };
    if (arg == "--interface") {
      const std::string name = value();
      if (name.empty() || name.size() > 15) fail("--interface: '" + name + "' is not an interface name");
      options.interfaces.push_back(name);
    } else if (arg == "--radar-base") {
      const char* text = value();
      char* end = nullptr;
      const unsigned long id = std::strtoul(text, &end, 0);
      if (end == text || *end != '\0' || id > 0x700) {
        fail(std::string("--radar-base: ") + text + " is not an 11-bit CAN id up to 0x700");
      }
      options.radar_base_id = static_cast<std::uint32_t>(id);
    } else if (arg == "--radar-layout") {
      const std::string_view layout = value();
      if (layout == "v5") {
        options.radar_layout = lrodom::drivers::smartmicro::TargetLayout::kV5;
      } else if (layout == "v8") {
        options.radar_layout = lrodom::drivers::smartmicro::TargetLayout::kV8;
      } else {
        fail("--radar-layout: " + std::string(layout) + " is not v5 or v8");
      }
    } else if (arg == "--no-radar") {
      options.radar = false;
    } else if (arg == "--no-imu") {
      options.imu = false;
    } else if (arg == "--radar-csv") {
      options.radar_csv_path = value();
    } else if (arg == "--imu-csv") {
      options.imu_csv_path = value();
    } else if (!arg.empty() && arg[0] == '-') {
      fail("unknown option " + std::string(arg));
    } else if (options.path.empty()) {
      options.path = arg;
    } else {
      fail("more than one log file given");
    }
  }
  if (options.path.empty()) fail("candump needs a log file");
  if (options.interfaces.size() > lrodom::drivers::can::kMaxBuses) {
    fail("at most " + std::to_string(lrodom::drivers::can::kMaxBuses) + " --interface options");
  }
  return lrodom::tools::inspect_candump(options, stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) fail("no command given");
  const std::string_view command = argv[1];
  if (command == "--help" || command == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (command == "pcap") return run_pcap(argc, argv);
  if (command == "candump") return run_candump(argc, argv);
  fail("unknown command " + std::string(command));
}
