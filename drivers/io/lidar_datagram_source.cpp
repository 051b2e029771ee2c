#include "drivers/io/lidar_datagram_source.hpp"

#include <poll.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace lrodom::drivers::io {

LidarSourceRead UdpLidarSource::read(std::span<ReceivedDatagram> out, std::span<LidarPort> ports,
                                     int timeout_ms) noexcept {
  std::array<pollfd, 2> fds{};
  fds[0] = {data_.fd(), POLLIN, 0};
  const nfds_t count = position_ ? 2 : 1;
  if (position_) fds[1] = {position_->fd(), POLLIN, 0};
  const int ready = ::poll(fds.data(), count, timeout_ms);
  bool ok = ready >= 0 || errno == EINTR;
  int n = 0;
  if (ready > 0) {
    const auto take = [&](UdpSocketSource& socket, LidarPort port) {
      const ReceiveResult r = socket.receive_batch(out.subspan(static_cast<std::size_t>(n)), 0);
      if (r.status == ReceiveStatus::kError) ok = false;
      if (r.status != ReceiveStatus::kOk) return;
      std::fill_n(ports.begin() + n, r.count, port);
      n += r.count;
    };
    if (fds[0].revents != 0) take(data_, LidarPort::kData);
    if (count == 2 && fds[1].revents != 0 && static_cast<std::size_t>(n) < out.size()) {
      take(*position_, LidarPort::kPosition);
    }
  }
  if (!ok) {
    // A failing poll or socket returns at once, every time: without a wait the caller would
    // spin a core. One timeout keeps its stop flag seen as promptly as ever.
    ++wait_errors_;
    if (timeout_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
  }
  if (n == 0) return {LidarSourceStatus::kIdle, 0};
  return {LidarSourceStatus::kDatagrams, n};
}

void UdpLidarSource::copy_counters(LidarSourceCounters& out) const noexcept {
  out.data_socket = data_.counters();
  if (position_) out.position_socket = position_->counters();
  out.wait_errors = wait_errors_;
}

PcapLidarSource::PcapLidarSource(std::unique_ptr<capture::PcapUdpReader> reader,
                                 std::uint16_t data_port, double speed,
                                 std::shared_ptr<ReplayClock> clock)
    : reader_(std::move(reader)),
      data_port_(data_port),
      pacer_(speed, "replay.rate", std::move(clock)) {
  if (!reader_) throw std::invalid_argument("replay: no pcap reader");
}

LidarSourceRead PcapLidarSource::read(std::span<ReceivedDatagram> out, std::span<LidarPort> ports,
                                      int timeout_ms) noexcept {
  if (ended_) return {LidarSourceStatus::kEnd, 0};
  const int count = pacer_.hand_over(
      held_, std::min(out.size(), ports.size()), timeout_ms,
      [&](capture::CapturedDatagram& d) {
        const capture::ReadStatus s = reader_->next(d);
        ended_ = s != capture::ReadStatus::kDatagram;
        failed_ = s == capture::ReadStatus::kError;
        return !ended_;
      },
      [](const capture::CapturedDatagram& d) { return d.capture_time_ns; },
      [&](const capture::CapturedDatagram& d, std::size_t i) {
        ReceivedDatagram& r = out[i];
        const std::size_t length = std::min(d.payload.size(), r.payload.size());
        std::memcpy(r.payload.data(), d.payload.data(), length);
        r.length = static_cast<std::uint16_t>(length);
        r.truncated = length < d.payload.size();
        r.receive_time_ns = d.capture_time_ns;
        r.kernel_timestamp = true;  // the capture's time is the kernel's receive time
        r.source_address = 0;       // a pcap record's address is not kept by the reader
        r.source_port = d.src_port;
        ports[i] = d.dst_port == data_port_ ? LidarPort::kData : LidarPort::kPosition;
      });
  if (count < 0) return {LidarSourceStatus::kIdle, 0};
  if (count == 0 && ended_) return {LidarSourceStatus::kEnd, 0};
  return {LidarSourceStatus::kDatagrams, count};
}

void PcapLidarSource::copy_counters(LidarSourceCounters& out) const noexcept {
  out.replay = reader_->stats();
  out.replay_failed = failed_;
}

}  // namespace lrodom::drivers::io
