#include "daemon/runtime/replay_sources.hpp"

#include <array>
#include <cstdint>

#include "drivers/capture/candump_reader.hpp"
#include "drivers/capture/pcap_udp_reader.hpp"

namespace lrodom::daemon {

std::unique_ptr<drivers::io::LidarDatagramSource> pcap_replay_source(
    const std::string& path, const DriverSettings& d, double rate,
    std::shared_ptr<drivers::io::ReplayClock> clock) {
  const std::array<std::uint16_t, 2> ports = {d.lidar_data_port, d.lidar_position_port};
  std::string error;
  auto reader = drivers::capture::PcapUdpReader::open(path, ports, error);
  if (!reader) throw InputError(error);
  return std::make_unique<drivers::io::PcapLidarSource>(std::move(reader), d.lidar_data_port, rate,
                                                        std::move(clock));
}

std::unique_ptr<drivers::io::CanFrameSource> candump_replay_source(
    const std::string& path, const DriverSettings& d, double rate, bool stamp_on_delivery,
    std::shared_ptr<drivers::io::ReplayClock> clock) {
  std::string error;
  auto reader = drivers::capture::CandumpReader::open(path, candump_buses(d), error);
  if (!reader) throw InputError(error);
  return std::make_unique<drivers::io::CandumpFrameSource>(std::move(reader), rate,
                                                           stamp_on_delivery, std::move(clock));
}

}  // namespace lrodom::daemon
