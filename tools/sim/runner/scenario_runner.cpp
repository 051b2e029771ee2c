#include "tools/sim/runner/scenario_runner.hpp"

#include <exception>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "tools/sim/runner/sensor_config_writer.hpp"
#include "tools/sim/runner/text_output.hpp"

namespace lrodom::sim {

RunSummary run_scenario(const Scenario& scenario, const std::string& out_dir) {
  const std::string labels = out_dir + "/labels";
  std::error_code ec;
  std::filesystem::create_directories(labels, ec);
  if (ec) throw std::runtime_error(labels + ": " + ec.message());

  RunSummary summary;
  std::exception_ptr lidar_error;
  std::thread lidar_thread([&] {
    try {
      summary.lidar = write_lidar_capture(scenario, out_dir + "/lidar.pcap", labels);
    } catch (...) {
      lidar_error = std::current_exception();
    }
  });
  std::exception_ptr can_error;
  try {
    summary.can = write_can_log(scenario, out_dir + "/can.log", labels);
    summary.truth = write_truth(scenario, out_dir + "/groundtruth.tum", labels);
  } catch (...) {
    can_error = std::current_exception();
  }
  lidar_thread.join();
  if (lidar_error) std::rethrow_exception(lidar_error);
  if (can_error) std::rethrow_exception(can_error);

  write_sensor_config(scenario, out_dir + "/lrodomd.yaml");
  TextOutput resolved(out_dir + "/scenario.yaml");
  resolved.print("%s", scenario.resolved_yaml.c_str());
  resolved.close();
  return summary;
}

}  // namespace lrodom::sim
