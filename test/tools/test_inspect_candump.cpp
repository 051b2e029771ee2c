// lrodom-inspect candump on a log written here from a bus of known content.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test/drivers/io/can_test_streams.hpp"
#include "tools/inspect/inspect_candump.hpp"

namespace lrodom::tools {
namespace {

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() /
          (std::string(name) + "-" + std::to_string(::getpid())))
      .string();
}

std::string run(const CandumpInspectOptions& options, int& code) {
  std::FILE* out = std::tmpfile();
  code = inspect_candump(options, out);
  std::rewind(out);
  std::string text;
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, out)) text.append(buf, n);
  std::fclose(out);
  return text;
}

std::size_t lines_of(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

TEST(InspectCandump, ReportsCyclesSamplesStrangersErrorsAndBadLines) {
  const std::string log = temp_path("lrodom-inspect.log");
  {
    std::ofstream out(log);
    for (const auto& f : test::mixed_bus(40).frames) out << test::candump_line(f);
    out << "(1800000002.000000) can0 20000040#0000000000000000\n";  // bus-off
    out << "(1800000002.000100) can0 4X0#00\n";
    out << "(1800000002.000200) vcan9 123#00\n";
  }
  CandumpInspectOptions options;
  options.path = log;
  options.interfaces = {"can0"};
  options.radar_csv_path = temp_path("lrodom-radar.csv");
  options.imu_csv_path = temp_path("lrodom-imu.csv");
  int code = -1;
  const std::string report = run(options, code);
  EXPECT_EQ(code, 0);
  // 40 cycles of 5 targets every 50 ms, 10 IMU groups per cycle every 5 ms, 1 stranger each.
  EXPECT_NE(report.find("bus can0: 2161 frames"), std::string::npos) << report;
  EXPECT_NE(report.find("40 cycles complete, 0 dropped; targets per cycle min 5, median 5, max 5; "
                        "20.00 cycles/s"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("imu: 400 samples, 200.0 Hz, 0 gaps"), std::string::npos) << report;
  EXPECT_NE(report.find("123:40"), std::string::npos) << report;
  EXPECT_NE(report.find("error_frames=1 bus_off=1"), std::string::npos) << report;
  EXPECT_NE(report.find("line 2162: bad hex digit in CAN id"), std::string::npos) << report;
  EXPECT_NE(report.find("unknown_interface=1"), std::string::npos) << report;
  EXPECT_EQ(lines_of(options.radar_csv_path), 1u + 40 * 5);
  EXPECT_EQ(lines_of(options.imu_csv_path), 1u + 400);
  for (const auto& p : {log, options.radar_csv_path, options.imu_csv_path}) {
    std::filesystem::remove(p);
  }
}

TEST(InspectCandump, AMissingLogIsAClearError) {
  CandumpInspectOptions options;
  options.path = "/nonexistent/lrodom.log";
  int code = -1;
  run(options, code);
  EXPECT_EQ(code, 1);
}

}  // namespace
}  // namespace lrodom::tools
