// Fuzzes PcapUdpReader on whole files: libpcap's parsing of pcap / pcapng and everything the
// reader does with the records, fed from memory through fmemopen.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "drivers/capture/pcap_udp_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace capture = lrodom::drivers::capture;
  if (size == 0) return 0;  // fmemopen refuses an empty buffer
  // Read-only mode: fmemopen takes a non-const pointer but never writes through it here.
  std::FILE* file = fmemopen(const_cast<std::uint8_t*>(data), size, "rb");
  if (file == nullptr) return 0;
  std::string error;
  auto reader = capture::PcapUdpReader::open(
      file, "fuzz", {}, error, {.max_datagrams = 4, .timeout_ns = 10 * lrodom::core::kNsPerMs});
  if (reader == nullptr) return 0;

  capture::CapturedDatagram datagram;
  // Copying each payload whole lets ASan check that the span lies in memory we may read; a UDP
  // payload never exceeds 65535 - 8 bytes.
  static std::array<std::uint8_t, 65536> copy;
  while (reader->next(datagram) == capture::ReadStatus::kDatagram) {
    if (datagram.payload.size() > copy.size()) __builtin_trap();
    if (!datagram.payload.empty()) {
      std::memcpy(copy.data(), datagram.payload.data(), datagram.payload.size());
    }
  }
  if (reader->bytes_consumed() > reader->file_size()) __builtin_trap();
  return 0;
}
