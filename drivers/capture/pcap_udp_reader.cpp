#include "drivers/capture/pcap_udp_reader.hpp"

#include <pcap/pcap.h>
#include <sys/types.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>
#include <utility>

namespace lrodom::drivers::capture {
namespace {

// pcap_datalink() answers in DLT_* values; the decoder speaks LINKTYPE_* (see link_layer.hpp).
std::optional<LinkType> from_dlt(int dlt) {
  switch (dlt) {
    case DLT_EN10MB:
      return LinkType::kEthernet;
    case DLT_RAW:
      return LinkType::kRaw;
    case DLT_LINUX_SLL:
      return LinkType::kLinuxSll;
    case DLT_IPV4:
      return LinkType::kIpv4;
    case DLT_IPV6:
      return LinkType::kIpv6;
    case DLT_LINUX_SLL2:
      return LinkType::kLinuxSll2;
    default:
      return std::nullopt;
  }
}

std::string supported_link_types() {
  std::string names;
  for (LinkType t : kSupportedLinkTypes) {
    if (!names.empty()) names += ", ";
    names += to_string(t);
  }
  return names;
}

// With PCAP_TSTAMP_PRECISION_NANO, tv_usec holds nanoseconds. A pcapng timestamp is 64 bits in
// units of its interface's resolution, so tv_sec can exceed what int64 nanoseconds can hold.
bool to_time_ns(const timeval& ts, core::TimeNs& out) {
  core::TimeNs seconds_ns = 0;
  if (__builtin_mul_overflow(static_cast<core::TimeNs>(ts.tv_sec), core::kNsPerSec, &seconds_ns)) {
    return false;
  }
  return !__builtin_add_overflow(seconds_ns, static_cast<core::TimeNs>(ts.tv_usec), &out);
}

// Size of a seekable stream, left at its start; nullopt for a pipe.
std::optional<std::uint64_t> stream_size(std::FILE* file) {
  if (fseeko(file, 0, SEEK_END) != 0) return std::nullopt;
  const off_t end = ftello(file);
  if (end < 0 || fseeko(file, 0, SEEK_SET) != 0) return std::nullopt;
  return static_cast<std::uint64_t>(end);
}

}  // namespace

std::unique_ptr<PcapUdpReader> PcapUdpReader::open(const std::string& path,
                                                   std::span<const std::uint16_t> ports,
                                                   std::string& error,
                                                   const ReassemblerConfig& reassembly) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    error = path + ": " + std::strerror(errno);
    return nullptr;
  }
  return open(file, path, ports, error, reassembly);
}

std::unique_ptr<PcapUdpReader> PcapUdpReader::open(std::FILE* file, std::string_view name,
                                                   std::span<const std::uint16_t> ports,
                                                   std::string& error,
                                                   const ReassemblerConfig& reassembly) {
  auto fail = [&](std::string_view why) -> std::unique_ptr<PcapUdpReader> {
    if (file != nullptr) std::fclose(file);
    error = std::string(name) + ": " + std::string(why);
    return nullptr;
  };
  if (file == nullptr) return fail("no stream to read");
  if (ports.size() > kMaxPorts) {
    return fail("at most " + std::to_string(kMaxPorts) + " UDP ports can be selected, got " +
                std::to_string(ports.size()));
  }
  const std::optional<std::uint64_t> size = stream_size(file);
  if (size == 0) return fail("empty file, not a pcap or pcapng capture");

  char pcap_error[PCAP_ERRBUF_SIZE] = {};
  pcap_t* handle =
      pcap_fopen_offline_with_tstamp_precision(file, PCAP_TSTAMP_PRECISION_NANO, pcap_error);
  if (handle == nullptr) {
    if (std::strcmp(pcap_error, "unknown file format") == 0) {
      return fail("not a pcap or pcapng file (unknown file format)");
    }
    return fail(pcap_error);
  }
  const int dlt = pcap_datalink(handle);
  const std::optional<LinkType> link_type = from_dlt(dlt);
  if (!link_type) {
    const char* dlt_name = pcap_datalink_val_to_name(dlt);
    pcap_close(handle);  // closes the stream too
    file = nullptr;
    return fail("link type " + std::to_string(dlt) + " (" + (dlt_name ? dlt_name : "unknown") +
                ") is not supported; supported: " + supported_link_types());
  }
  return std::unique_ptr<PcapUdpReader>(new PcapUdpReader(handle, std::string(name), *link_type,
                                                          ports, size.value_or(0), reassembly));
}

PcapUdpReader::PcapUdpReader(pcap* handle, std::string name, LinkType link_type,
                             std::span<const std::uint16_t> ports, std::uint64_t file_size,
                             const ReassemblerConfig& reassembly)
    : handle_(handle),
      name_(std::move(name)),
      link_type_(link_type),
      port_count_(ports.size()),
      file_size_(file_size),
      reassembler_(reassembly) {
  std::copy(ports.begin(), ports.end(), ports_.begin());
}

PcapUdpReader::~PcapUdpReader() { pcap_close(handle_); }

ReadStatus PcapUdpReader::next(CapturedDatagram& out) noexcept {
  while (!finished_) {
    pcap_pkthdr* header = nullptr;
    const u_char* data = nullptr;
    const int rc = pcap_next_ex(handle_, &header, &data);
    if (rc == 1) {
      if (take_record(*header, data, out)) return ReadStatus::kDatagram;
      continue;
    }
    if (rc == PCAP_ERROR_BREAK) return finish(ReadStatus::kEnd);  // end of file
    // libpcap reads records with fread, so a record cut short by the end of the file leaves
    // the stream at EOF; any other failure (a corrupt block, a rule of pcapng libpcap enforces)
    // happens with data still unread.
    if (std::feof(pcap_file(handle_)) != 0) {
      ++stats_.truncated_final_record;
      return finish(ReadStatus::kEnd);
    }
    std::snprintf(error_.data(), error_.size(), "%s: record %llu: %s", name_.c_str(),
                  static_cast<unsigned long long>(stats_.records), pcap_geterr(handle_));
    return finish(ReadStatus::kError);
  }
  return final_status_;
}

bool PcapUdpReader::take_record(const ::pcap_pkthdr& header, const std::uint8_t* data,
                                CapturedDatagram& out) noexcept {
  const std::uint64_t index = stats_.records++;
  core::TimeNs time = 0;
  if (!to_time_ns(header.ts, time)) {
    ++stats_.timestamp_out_of_range;
    return false;
  }
  reassembler_.expire(time);
  DecodedFrame frame;
  FrameStatus status = decode_frame(link_type_, {data, header.caplen}, header.len, frame);
  UdpDatagram udp = frame.udp;
  if (status == FrameStatus::kIpv4Fragment) {
    std::span<const std::uint8_t> whole;
    if (!reassembler_.add(frame, time, whole)) return false;
    status = decode_udp(whole, udp);
  }
  if (status != FrameStatus::kUdp) {
    count_rejected(stats_, status);
    return false;
  }
  if (frame.ip_length_exceeds_frame) ++stats_.ip_total_length_exceeds_frame;
  if (!wants_port(udp.dst_port)) {
    ++stats_.filtered_by_port;
    return false;
  }
  out.capture_time_ns = time;
  out.src_port = udp.src_port;
  out.dst_port = udp.dst_port;
  out.payload = udp.payload;
  out.record_index = index;
  ++stats_.datagrams;
  return true;
}

bool PcapUdpReader::wants_port(std::uint16_t port) const noexcept {
  if (port_count_ == 0) return true;
  const auto end = ports_.begin() + static_cast<std::ptrdiff_t>(port_count_);
  return std::find(ports_.begin(), end, port) != end;
}

ReadStatus PcapUdpReader::finish(ReadStatus status) noexcept {
  reassembler_.flush();
  finished_ = true;
  final_status_ = status;
  return status;
}

CaptureStats PcapUdpReader::stats() const noexcept {
  CaptureStats stats = stats_;
  stats.reassembly = reassembler_.stats();
  return stats;
}

std::uint64_t PcapUdpReader::bytes_consumed() const noexcept {
  const off_t position = ftello(pcap_file(handle_));
  return position < 0 ? 0 : static_cast<std::uint64_t>(position);
}

}  // namespace lrodom::drivers::capture
