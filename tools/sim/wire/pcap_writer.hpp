#pragma once
// Writes a classic pcap file (nanosecond timestamps, link type Ethernet) of UDP datagrams, each
// wrapped in the Ethernet II, IPv4 and UDP headers a sensor puts on the wire. Streaming: every
// record goes straight to the file through one fixed frame buffer, so memory does not grow with
// the capture. Deterministic: the bytes depend only on the calls (the file is little-endian
// whatever the host, IP ids count from 0).

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/common/time.hpp"
#include "tools/sim/wire/output_file.hpp"

namespace lrodom::sim {

using MacAddress = std::array<std::uint8_t, 6>;
using Ipv4Address = std::array<std::uint8_t, 4>;

struct UdpEndpoint {
  Ipv4Address ip{};
  std::uint16_t port = 0;
};

// IPv4 limits a datagram to 65535 bytes, headers included; the frame must also fit the file's
// snapshot length (65535), which the 14-byte Ethernet header makes the tighter bound.
inline constexpr std::size_t kEthernetHeaderSize = 14;
inline constexpr std::size_t kIpv4HeaderSize = 20;
inline constexpr std::size_t kUdpHeaderSize = 8;
inline constexpr std::size_t kPcapSnapLength = 65535;
inline constexpr std::size_t kMaxUdpPayload =
    kPcapSnapLength - kEthernetHeaderSize - kIpv4HeaderSize - kUdpHeaderSize;

// The one's-complement sum of 16-bit big-endian words, folded, not inverted: the IPv4 and UDP
// checksums are its complement. An odd last byte counts as a word padded with zero.
std::uint16_t ones_complement_sum(std::span<const std::uint8_t> bytes,
                                  std::uint32_t initial = 0) noexcept;

class PcapWriter {
 public:
  // Creates (truncates) `path` and writes the file header. On failure returns nullopt and sets
  // `error` to "<path>: <reason>".
  static std::optional<PcapWriter> open(const std::string& path, std::string& error);

  // Writes one frame from `src` (with MAC `src_mac`) to `dst`, captured at `capture_time` (ns
  // since the epoch). The destination MAC is the broadcast address: the sensors the simulator
  // models send to 255.255.255.255, and readers of the capture do not look at it. Each datagram
  // gets the next IP id, TTL 64 and Don't Fragment, and a correct UDP checksum. Returns false,
  // with error() saying why, for a time before the epoch or past 2106 (pcap's 32-bit seconds),
  // a payload above kMaxUdpPayload, or a failed write; the file is then not to be trusted.
  bool write_udp(core::TimeNs capture_time, const UdpEndpoint& src, const UdpEndpoint& dst,
                 const MacAddress& src_mac, std::span<const std::uint8_t> payload) noexcept;

  // Flushes and closes the file; false, with error(), when that fails (a full disk shows here).
  // The destructor closes without reporting, for paths that have already failed.
  bool close() noexcept;

  std::string_view error() const noexcept { return error_.data(); }
  std::uint64_t records_written() const noexcept { return records_; }

 private:
  PcapWriter(OutputFile file, std::string path);
  bool fail(std::string_view reason) noexcept;

  OutputFile file_;
  std::string path_;
  std::uint16_t next_ip_id_ = 0;
  std::uint64_t records_ = 0;
  // The record header and frame are built here, once per packet; on the heap so the writer
  // stays cheap to move.
  std::unique_ptr<std::array<std::uint8_t, 16 + kPcapSnapLength>> frame_;
  std::array<char, 512> error_{};
};

}  // namespace lrodom::sim
