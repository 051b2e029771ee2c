#pragma once
// The captures a replay reads, opened as the driver threads' sources: one way to open them for
// lrodomd's threaded replay, the single-threaded replay of the bench and tests, and a candump
// log played as a live bus.

#include <memory>
#include <stdexcept>
#include <string>

#include "daemon/config/driver_settings.hpp"
#include "drivers/io/can_frame_source.hpp"
#include "drivers/io/lidar_datagram_source.hpp"

namespace lrodom::daemon {

// A capture that cannot be read: the daemon's exit codes tell it apart from a socket or device
// that cannot be opened (std::runtime_error).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// rate 0: as fast as it is read; R: R times the recorded pace, against `clock` (the run's, one
// for both captures, so they stay in their recorded step; null: its own). Both throw InputError
// naming the file and what is wrong with it.
std::unique_ptr<drivers::io::LidarDatagramSource> pcap_replay_source(
    const std::string& path, const DriverSettings& d, double rate,
    std::shared_ptr<drivers::io::ReplayClock> clock = nullptr);
// stamp_on_delivery: each frame gets the host time it is handed over (a log played as a live
// bus); otherwise it keeps the log's time.
std::unique_ptr<drivers::io::CanFrameSource> candump_replay_source(
    const std::string& path, const DriverSettings& d, double rate, bool stamp_on_delivery = false,
    std::shared_ptr<drivers::io::ReplayClock> clock = nullptr);

}  // namespace lrodom::daemon
