#pragma once
// Drains a PcapUdpReader into plain values the tests can compare.

#include <cstdint>
#include <string>
#include <vector>

#include "drivers/capture/pcap_udp_reader.hpp"
#include "test_bytes.hpp"

namespace lrodom::drivers::capture::test {

struct Delivered {
  core::TimeNs time = 0;
  std::uint16_t src_port = 0;
  std::uint16_t dst_port = 0;
  Bytes payload;
  std::uint64_t record_index = 0;
};

struct ReadAll {
  std::vector<Delivered> datagrams;
  ReadStatus last = ReadStatus::kEnd;
  std::string error;
  CaptureStats stats;
};

inline ReadAll read_all(PcapUdpReader& reader) {
  ReadAll result;
  CapturedDatagram d;
  for (;;) {
    result.last = reader.next(d);
    if (result.last != ReadStatus::kDatagram) break;
    result.datagrams.push_back({d.capture_time_ns, d.src_port, d.dst_port,
                                Bytes(d.payload.begin(), d.payload.end()), d.record_index});
  }
  result.error = std::string(reader.error());
  result.stats = reader.stats();
  return result;
}

}  // namespace lrodom::drivers::capture::test
