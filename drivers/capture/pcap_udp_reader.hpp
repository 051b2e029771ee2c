#pragma once
// Reads UDP payloads out of a capture file (pcap or pcapng, via libpcap) with their capture
// times, filtered by destination port. Opening is start-up work and may allocate; next() does
// not, except inside libpcap, which grows its buffers for a pcapng block larger than any before
// it or for another interface description.
//
// What libpcap 1.10 does with pcapng, pinned by test/drivers/capture/test_pcap_udp_reader_pcapng:
// - Timestamps come at nanosecond precision whatever each interface's if_tsresol says (6, 9 or
//   a power of two such as 0x8A = 2^-10 s, whose fraction libpcap scales with integer division,
//   so 1/1024 s reads as 976562 ns).
// - Several sections are read one after another; each section numbers its interfaces from 0
//   again. A section in the other byte order ends the read with an error (libpcap reads the
//   new block's length in the old byte order and reports an oversized block).
// - Every interface, in every section, must have the first interface's link type and snapshot
//   length; libpcap reports one that differs as an error when it reaches its description
//   block, so next() delivers what came before and then returns kError with libpcap's message.
//   libpcap compares the first interface's DLT_ value with later interfaces' LINKTYPE_ values,
//   so even a second LINKTYPE_RAW (101, DLT_RAW 12) interface is refused that way.
// A file cut inside its last record (a capture killed mid-write) ends with kEnd, counted as
// truncated_final_record.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "core/common/time.hpp"
#include "drivers/capture/capture_stats.hpp"
#include "drivers/capture/ip_decoder.hpp"
#include "drivers/capture/ipv4_reassembler.hpp"
#include "drivers/capture/link_layer.hpp"

// libpcap's types, kept out of this header so users need not include pcap.h.
struct pcap;
struct pcap_pkthdr;

namespace lrodom::drivers::capture {

struct CapturedDatagram {
  core::TimeNs capture_time_ns = 0;  // ns since the epoch; a reassembled datagram's last fragment
  std::uint16_t src_port = 0;
  std::uint16_t dst_port = 0;
  std::span<const std::uint8_t> payload;  // valid until the next call to next()
  std::uint64_t record_index = 0;         // 0-based packet record; the last fragment's if several
};

enum class ReadStatus : std::uint8_t {
  kDatagram,  // `out` holds one
  kEnd,       // no more records (a truncated final record is counted, not an error)
  kError,     // libpcap failed mid-file; error() says why. Later calls return kError again.
};

class PcapUdpReader {
 public:
  static constexpr std::size_t kMaxPorts = 8;

  // Opens a capture file. `ports` are the UDP destination ports to deliver (at most kMaxPorts;
  // empty delivers every port). On failure returns nullptr and sets `error` to a message that
  // starts with the path, e.g. "x.pcap: not a pcap or pcapng file (unknown file format)".
  static std::unique_ptr<PcapUdpReader> open(const std::string& path,
                                             std::span<const std::uint16_t> ports,
                                             std::string& error,
                                             const ReassemblerConfig& reassembly = {});

  // The same over an open stream (fmemopen for the fuzzer, stdin), named `name` in messages.
  // Takes ownership of `file` in every case: the reader closes it, or open closes it on failure.
  static std::unique_ptr<PcapUdpReader> open(std::FILE* file, std::string_view name,
                                             std::span<const std::uint16_t> ports,
                                             std::string& error,
                                             const ReassemblerConfig& reassembly = {});

  ~PcapUdpReader();
  PcapUdpReader(const PcapUdpReader&) = delete;
  PcapUdpReader& operator=(const PcapUdpReader&) = delete;

  ReadStatus next(CapturedDatagram& out) noexcept;

  // After kError: "<name>: record <n>: <libpcap's message>", n the 0-based index of the record
  // libpcap was reading. Empty otherwise.
  std::string_view error() const noexcept { return error_.data(); }

  CaptureStats stats() const noexcept;
  LinkType link_type() const noexcept { return link_type_; }
  // Position in the file and its size, for progress reports; file_size() is 0 when the stream
  // cannot seek.
  std::uint64_t bytes_consumed() const noexcept;
  std::uint64_t file_size() const noexcept { return file_size_; }

 private:
  PcapUdpReader(pcap* handle, std::string name, LinkType link_type,
                std::span<const std::uint16_t> ports, std::uint64_t file_size,
                const ReassemblerConfig& reassembly);

  // Decodes one record; true when it produced a datagram to deliver.
  bool take_record(const ::pcap_pkthdr& header, const std::uint8_t* data,
                   CapturedDatagram& out) noexcept;
  bool wants_port(std::uint16_t port) const noexcept;
  ReadStatus finish(ReadStatus status) noexcept;

  pcap* handle_;
  std::string name_;
  LinkType link_type_;
  std::array<std::uint16_t, kMaxPorts> ports_{};
  std::size_t port_count_ = 0;
  std::uint64_t file_size_ = 0;
  Ipv4Reassembler reassembler_;
  CaptureStats stats_;
  bool finished_ = false;
  ReadStatus final_status_ = ReadStatus::kEnd;
  std::array<char, 512> error_{};
};

}  // namespace lrodom::drivers::capture
