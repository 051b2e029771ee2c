#include "tools/sim/wire/pcap_writer.hpp"

#include <cerrno>
#include <cstring>

#include "tools/sim/wire/byte_store.hpp"

namespace lrodom::sim {
namespace {

// pcap file format (draft-ietf-opsawg-pcap): magic, version 2.4, thiszone 0, sigfigs 0,
// snaplen, link type. This magic declares nanosecond timestamp fractions.
constexpr std::uint32_t kNanosecondMagic = 0xA1B23C4D;
constexpr std::uint32_t kLinkTypeEthernet = 1;
constexpr std::size_t kFileHeaderSize = 24;
constexpr std::size_t kRecordHeaderSize = 16;

constexpr std::uint16_t kEtherTypeIpv4 = 0x0800;
constexpr std::uint8_t kIpv4VersionIhl = 0x45;  // version 4, 5 words of header
constexpr std::uint16_t kDontFragment = 0x4000;
constexpr std::uint8_t kTtl = 64;
constexpr std::uint8_t kProtocolUdp = 17;
constexpr std::uint32_t kMaxPcapSeconds = 0xFFFFFFFF;

}  // namespace

std::uint16_t ones_complement_sum(std::span<const std::uint8_t> bytes,
                                  std::uint32_t initial) noexcept {
  std::uint64_t sum = initial;
  std::size_t i = 0;
  for (; i + 1 < bytes.size(); i += 2) sum += (std::uint32_t{bytes[i]} << 8) | bytes[i + 1];
  if (i < bytes.size()) sum += std::uint32_t{bytes[i]} << 8;
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  return static_cast<std::uint16_t>(sum);
}

std::optional<PcapWriter> PcapWriter::open(const std::string& path, std::string& error) {
  OutputFile file(std::fopen(path.c_str(), "wb"));
  if (!file) {
    error = path + ": cannot create (" + std::strerror(errno) + ")";
    return std::nullopt;
  }
  std::array<std::uint8_t, kFileHeaderSize> header{};
  store_le32(header, 0, kNanosecondMagic);
  store_le16(header, 4, 2);
  store_le16(header, 6, 4);
  store_le32(header, 16, kPcapSnapLength);
  store_le32(header, 20, kLinkTypeEthernet);
  if (std::fwrite(header.data(), 1, header.size(), file.get()) != header.size()) {
    error = path + ": cannot write the file header (" + std::strerror(errno) + ")";
    return std::nullopt;
  }
  return PcapWriter(std::move(file), path);
}

PcapWriter::PcapWriter(OutputFile file, std::string path)
    : file_(std::move(file)),
      path_(std::move(path)),
      frame_(std::make_unique<std::array<std::uint8_t, kRecordHeaderSize + kPcapSnapLength>>()) {}

bool PcapWriter::fail(std::string_view reason) noexcept {
  std::snprintf(error_.data(), error_.size(), "%s: %.*s", path_.c_str(),
                static_cast<int>(reason.size()), reason.data());
  return false;
}

bool PcapWriter::write_udp(core::TimeNs capture_time, const UdpEndpoint& src,
                           const UdpEndpoint& dst, const MacAddress& src_mac,
                           std::span<const std::uint8_t> payload) noexcept {
  if (!file_) return fail("write after close");
  if (capture_time < 0 || capture_time / core::kNsPerSec > core::TimeNs{kMaxPcapSeconds}) {
    return fail("capture time outside pcap's range (1970..2106)");
  }
  if (payload.size() > kMaxUdpPayload) return fail("UDP payload larger than a frame can carry");

  const std::size_t udp_length = kUdpHeaderSize + payload.size();
  const std::size_t ip_length = kIpv4HeaderSize + udp_length;
  const std::size_t frame_length = kEthernetHeaderSize + ip_length;
  const std::span<std::uint8_t> record(frame_->data(), kRecordHeaderSize + frame_length);

  store_le32(record, 0, static_cast<std::uint32_t>(capture_time / core::kNsPerSec));
  store_le32(record, 4, static_cast<std::uint32_t>(capture_time % core::kNsPerSec));
  store_le32(record, 8, static_cast<std::uint32_t>(frame_length));
  store_le32(record, 12, static_cast<std::uint32_t>(frame_length));

  const std::span<std::uint8_t> eth = record.subspan(kRecordHeaderSize);
  for (std::size_t i = 0; i < 6; ++i) {
    eth[i] = 0xFF;
    eth[6 + i] = src_mac[i];
  }
  store_be16(eth, 12, kEtherTypeIpv4);

  const std::span<std::uint8_t> ip = eth.subspan(kEthernetHeaderSize, kIpv4HeaderSize);
  ip[0] = kIpv4VersionIhl;
  ip[1] = 0;  // DSCP/ECN: best effort, as the sensors send
  store_be16(ip, 2, static_cast<std::uint16_t>(ip_length));
  store_be16(ip, 4, next_ip_id_++);
  store_be16(ip, 6, kDontFragment);
  ip[8] = kTtl;
  ip[9] = kProtocolUdp;
  store_be16(ip, 10, 0);
  for (std::size_t i = 0; i < 4; ++i) {
    ip[12 + i] = src.ip[i];
    ip[16 + i] = dst.ip[i];
  }
  store_be16(ip, 10, static_cast<std::uint16_t>(~ones_complement_sum(ip)));

  const std::span<std::uint8_t> udp = eth.subspan(kEthernetHeaderSize + kIpv4HeaderSize);
  store_be16(udp, 0, src.port);
  store_be16(udp, 2, dst.port);
  store_be16(udp, 4, static_cast<std::uint16_t>(udp_length));
  store_be16(udp, 6, 0);
  std::memcpy(udp.data() + kUdpHeaderSize, payload.data(), payload.size());
  // The pseudo-header: source and destination address, protocol, UDP length.
  const std::uint32_t pseudo = std::uint32_t{ones_complement_sum(ip.subspan(12, 8))} +
                               kProtocolUdp + static_cast<std::uint32_t>(udp_length);
  const auto checksum = static_cast<std::uint16_t>(~ones_complement_sum(udp, pseudo));
  // A computed 0 is sent as FFFF (RFC 768): 0 means "no checksum".
  store_be16(udp, 6, checksum == 0 ? std::uint16_t{0xFFFF} : checksum);

  if (std::fwrite(record.data(), 1, record.size(), file_.get()) != record.size()) {
    return fail(std::strerror(errno));
  }
  ++records_;
  return true;
}

bool PcapWriter::close() noexcept {
  if (const char* why = finish_file(file_)) return fail(why);
  return true;
}

}  // namespace lrodom::sim
