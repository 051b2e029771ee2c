#pragma once
// IPv4 fragment reassembly for UDP datagrams, in fixed memory: every buffer is allocated by the
// constructor, add() never allocates.
//
// Policy (what a capture replay needs; RFC 791 keys, RFC 5722-style strictness on overlaps):
// - Fragments belong together when source, destination, protocol and identification match.
// - Each in-flight datagram holds one 64 KiB slot. Coverage is tracked per 8-byte block, the
//   unit of the fragment offset field; only the final fragment may end inside a block, so a
//   non-final fragment whose length is not a multiple of 8 is malformed and ignored.
// - A fragment that only repeats bytes already held, byte for byte, is a duplicate: counted and
//   ignored. Identical overlapping bytes are harmless, so a fragment that overlaps with equal
//   bytes and adds new ones is accepted. Overlapping bytes that differ, a second final fragment
//   with another end, or data past the final fragment's end make the datagram ambiguous: it is
//   dropped whole (a conflict) rather than guessed at.
// - A datagram that would end past 65515 bytes (65535 minus the smallest IPv4 header) is dropped
//   whole ("too large", the ping-of-death case) and its later fragments start a new slot.
// - Timeout on capture time: a datagram whose first fragment is more than timeout_ns older than
//   the current capture time (the fragment being added, or expire()'s argument) is dropped.
//   Capture time going backwards expires nothing.
// - All slots busy and a new datagram starts: the one whose first fragment is oldest is evicted,
//   as newer sensor data is worth more than a datagram that is likely already lost.
// - A fragment that arrives after its datagram completed starts a new slot, which times out.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/common/time.hpp"
#include "drivers/capture/ip_decoder.hpp"

namespace lrodom::drivers::capture {

struct ReassemblerConfig {
  // Datagrams in flight at once; each costs a 64 KiB buffer plus a 1 KiB coverage bitmap.
  std::size_t max_datagrams = 8;
  // Longest capture-time span, first fragment to last, before a datagram is abandoned. Sensors
  // send a datagram's fragments back to back, so a second is generous.
  core::TimeNs timeout_ns = core::kNsPerSec;
};

struct ReassemblyStats {
  std::uint64_t fragments_received = 0;
  std::uint64_t datagrams_reassembled = 0;
  std::uint64_t fragments_duplicate = 0;  // added nothing new; ignored
  std::uint64_t fragments_malformed = 0;  // empty, or non-final and not a multiple of 8 long
  std::uint64_t datagrams_dropped_conflict = 0;
  std::uint64_t datagrams_dropped_too_large = 0;
  std::uint64_t datagrams_dropped_timeout = 0;
  std::uint64_t datagrams_dropped_evicted = 0;
  std::uint64_t datagrams_dropped_incomplete = 0;  // still in flight at flush()
};

class Ipv4Reassembler {
 public:
  static constexpr std::size_t kMaxPayload = 65535 - 20;
  static constexpr std::size_t kSlotBytes = 64 * 1024;

  explicit Ipv4Reassembler(const ReassemblerConfig& config = {});

  // Adds one fragment (a kIpv4Fragment from decode_frame) captured at `capture_time`. Returns
  // true when it completes a datagram; `datagram` is then the whole IP payload (UDP header
  // first), valid until the next add() or flush().
  bool add(const DecodedFrame& fragment, core::TimeNs capture_time,
           std::span<const std::uint8_t>& datagram) noexcept;

  // Drops datagrams older than the timeout at capture time `now`. add() does this itself; a
  // reader calls it for every record too, so a datagram whose fragments stopped coming counts
  // as timed out rather than as incomplete at the end.
  void expire(core::TimeNs now) noexcept;

  // Abandons every datagram in flight, counting each as incomplete (the capture has ended).
  void flush() noexcept;

  std::size_t in_flight() const noexcept;
  const ReassemblyStats& stats() const noexcept { return stats_; }

 private:
  static constexpr std::size_t kBlocks = kSlotBytes / 8;

  struct Slot {
    bool in_use = false;
    IpAddress src;
    IpAddress dst;
    std::uint16_t id = 0;
    std::uint8_t protocol = 0;
    core::TimeNs first_time = 0;
    std::size_t end = 0;       // highest byte offset received so far
    bool end_known = false;    // the final fragment (more-fragments clear) has arrived
    std::size_t received = 0;  // distinct payload bytes held
    std::uint8_t* data = nullptr;
    std::array<std::uint64_t, kBlocks / 64> covered{};
  };

  Slot& find_or_claim(const DecodedFrame& fragment, core::TimeNs capture_time) noexcept;
  Slot* find(const DecodedFrame& fragment) noexcept;
  bool conflicts(const Slot& slot, std::span<const std::uint8_t> data, std::size_t offset,
                 bool final_fragment) const noexcept;
  static bool is_covered(const Slot& slot, std::size_t block) noexcept;
  static void release(Slot& slot) noexcept;

  ReassemblerConfig config_;
  std::unique_ptr<std::uint8_t[]> storage_;
  std::vector<Slot> slots_;
  ReassemblyStats stats_;
};

}  // namespace lrodom::drivers::capture
