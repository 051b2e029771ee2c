#pragma once
// Counters for everything a capture reader skipped or noticed, each under its own name, so a
// bad capture shows up as numbers rather than a flood of log lines.

#include <cstdint>
#include <string>
#include <string_view>

#include "drivers/capture/frame_status.hpp"
#include "drivers/capture/ipv4_reassembler.hpp"

namespace lrodom::drivers::capture {

struct CaptureStats {
  std::uint64_t records = 0;    // packet records libpcap returned
  std::uint64_t datagrams = 0;  // UDP payloads delivered
  std::uint64_t filtered_by_port = 0;
  std::uint64_t not_ip = 0;
  std::uint64_t not_udp = 0;
  std::uint64_t truncated_frames = 0;  // snapshot length cut off needed bytes
  std::uint64_t malformed_link_layer = 0;
  std::uint64_t malformed_ipv4 = 0;
  std::uint64_t malformed_ipv6 = 0;
  std::uint64_t malformed_udp = 0;
  std::uint64_t unsupported_link_type = 0;
  std::uint64_t ipv6_fragments_dropped = 0;
  std::uint64_t ip_total_length_exceeds_frame = 0;  // accepted anyway; see ip_decoder.hpp
  std::uint64_t timestamp_out_of_range = 0;         // not representable as int64 ns
  std::uint64_t truncated_final_record = 0;         // the file ends inside a record
  ReassemblyStats reassembly;
};

// Counts a frame the decoder rejected under its reason; kUdp and kIpv4Fragment count nothing
// (the reader and the reassembler count those).
void count_rejected(CaptureStats& stats, FrameStatus status) noexcept;

// Calls visit(std::string_view name, std::uint64_t value) for every counter, in declaration
// order, reassembly counters included. The names are the member names.
template <typename Visit>
void for_each_counter(const CaptureStats& s, Visit&& visit) {
  visit(std::string_view{"records"}, s.records);
  visit(std::string_view{"datagrams"}, s.datagrams);
  visit(std::string_view{"filtered_by_port"}, s.filtered_by_port);
  visit(std::string_view{"not_ip"}, s.not_ip);
  visit(std::string_view{"not_udp"}, s.not_udp);
  visit(std::string_view{"truncated_frames"}, s.truncated_frames);
  visit(std::string_view{"malformed_link_layer"}, s.malformed_link_layer);
  visit(std::string_view{"malformed_ipv4"}, s.malformed_ipv4);
  visit(std::string_view{"malformed_ipv6"}, s.malformed_ipv6);
  visit(std::string_view{"malformed_udp"}, s.malformed_udp);
  visit(std::string_view{"unsupported_link_type"}, s.unsupported_link_type);
  visit(std::string_view{"ipv6_fragments_dropped"}, s.ipv6_fragments_dropped);
  visit(std::string_view{"ip_total_length_exceeds_frame"}, s.ip_total_length_exceeds_frame);
  visit(std::string_view{"timestamp_out_of_range"}, s.timestamp_out_of_range);
  visit(std::string_view{"truncated_final_record"}, s.truncated_final_record);
  const ReassemblyStats& r = s.reassembly;
  visit(std::string_view{"fragments_received"}, r.fragments_received);
  visit(std::string_view{"datagrams_reassembled"}, r.datagrams_reassembled);
  visit(std::string_view{"fragments_duplicate"}, r.fragments_duplicate);
  visit(std::string_view{"fragments_malformed"}, r.fragments_malformed);
  visit(std::string_view{"datagrams_dropped_conflict"}, r.datagrams_dropped_conflict);
  visit(std::string_view{"datagrams_dropped_too_large"}, r.datagrams_dropped_too_large);
  visit(std::string_view{"datagrams_dropped_timeout"}, r.datagrams_dropped_timeout);
  visit(std::string_view{"datagrams_dropped_evicted"}, r.datagrams_dropped_evicted);
  visit(std::string_view{"datagrams_dropped_incomplete"}, r.datagrams_dropped_incomplete);
}

// "records=100 datagrams=100 ..." with the counters that are not zero, plus records and
// datagrams always. For tools and logs; allocates.
std::string to_string(const CaptureStats& stats);

}  // namespace lrodom::drivers::capture
