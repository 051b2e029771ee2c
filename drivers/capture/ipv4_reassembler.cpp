#include "drivers/capture/ipv4_reassembler.hpp"

#include <algorithm>

namespace lrodom::drivers::capture {
namespace {

constexpr std::size_t kBlockBytes = 8;  // the fragment offset field counts 8-byte blocks

}  // namespace

Ipv4Reassembler::Ipv4Reassembler(const ReassemblerConfig& config)
    : config_(config),
      // Zero slots could never reassemble anything; a negative timeout would never expire.
      storage_(new std::uint8_t[std::max<std::size_t>(config.max_datagrams, 1) * kSlotBytes]),
      slots_(std::max<std::size_t>(config.max_datagrams, 1)) {
  config_.timeout_ns = std::max<core::TimeNs>(config.timeout_ns, 0);
  for (std::size_t i = 0; i < slots_.size(); ++i) slots_[i].data = storage_.get() + i * kSlotBytes;
}

bool Ipv4Reassembler::add(const DecodedFrame& fragment, core::TimeNs capture_time,
                          std::span<const std::uint8_t>& datagram) noexcept {
  ++stats_.fragments_received;
  expire(capture_time);

  const std::span<const std::uint8_t> data = fragment.ip_payload;
  const std::size_t offset = fragment.fragment_offset;
  const bool final_fragment = !fragment.more_fragments;
  if (data.empty() || offset % kBlockBytes != 0 ||
      (!final_fragment && data.size() % kBlockBytes != 0)) {
    ++stats_.fragments_malformed;
    return false;
  }
  const std::size_t end = offset + data.size();
  if (end > kMaxPayload) {
    if (Slot* slot = find(fragment)) release(*slot);
    ++stats_.datagrams_dropped_too_large;
    return false;
  }

  Slot& slot = find_or_claim(fragment, capture_time);
  if (conflicts(slot, data, offset, final_fragment)) {
    ++stats_.datagrams_dropped_conflict;
    release(slot);
    return false;
  }

  // Overlapping bytes are equal (conflicts() checked), so copying them again changes nothing.
  std::copy(data.begin(), data.end(), slot.data + offset);
  std::size_t added = 0;
  for (std::size_t block = offset / kBlockBytes; block * kBlockBytes < end; ++block) {
    if (is_covered(slot, block)) continue;
    slot.covered[block / 64] |= std::uint64_t{1} << (block % 64);
    added += std::min(kBlockBytes, end - block * kBlockBytes);
  }
  const bool learns_end = final_fragment && !slot.end_known;
  if (added == 0 && !learns_end) {
    ++stats_.fragments_duplicate;
    return false;
  }
  slot.received += added;
  slot.end = std::max(slot.end, end);
  slot.end_known = slot.end_known || final_fragment;

  if (!slot.end_known || slot.received != slot.end) return false;
  datagram = std::span<const std::uint8_t>(slot.data, slot.end);
  ++stats_.datagrams_reassembled;
  release(slot);  // the bytes stay in place until the slot is claimed again
  return true;
}

void Ipv4Reassembler::flush() noexcept {
  for (Slot& slot : slots_) {
    if (!slot.in_use) continue;
    ++stats_.datagrams_dropped_incomplete;
    release(slot);
  }
}

std::size_t Ipv4Reassembler::in_flight() const noexcept {
  return static_cast<std::size_t>(
      std::count_if(slots_.begin(), slots_.end(), [](const Slot& s) { return s.in_use; }));
}

void Ipv4Reassembler::expire(core::TimeNs now) noexcept {
  for (Slot& slot : slots_) {
    if (!slot.in_use || now <= slot.first_time) continue;
    // Unsigned subtraction: capture times come from files and may be anywhere in int64's range.
    const std::uint64_t age =
        static_cast<std::uint64_t>(now) - static_cast<std::uint64_t>(slot.first_time);
    if (age > static_cast<std::uint64_t>(config_.timeout_ns)) {
      ++stats_.datagrams_dropped_timeout;
      release(slot);
    }
  }
}

Ipv4Reassembler::Slot* Ipv4Reassembler::find(const DecodedFrame& fragment) noexcept {
  for (Slot& slot : slots_) {
    if (slot.in_use && slot.id == fragment.ipv4_id && slot.protocol == fragment.protocol &&
        slot.src == fragment.src && slot.dst == fragment.dst) {
      return &slot;
    }
  }
  return nullptr;
}

Ipv4Reassembler::Slot& Ipv4Reassembler::find_or_claim(const DecodedFrame& fragment,
                                                      core::TimeNs capture_time) noexcept {
  if (Slot* slot = find(fragment)) return *slot;
  Slot* chosen = nullptr;
  for (Slot& slot : slots_) {
    if (!slot.in_use) {
      chosen = &slot;
      break;
    }
    if (chosen == nullptr || slot.first_time < chosen->first_time) chosen = &slot;
  }
  if (chosen->in_use) {
    ++stats_.datagrams_dropped_evicted;
    release(*chosen);
  }
  chosen->in_use = true;
  chosen->src = fragment.src;
  chosen->dst = fragment.dst;
  chosen->id = fragment.ipv4_id;
  chosen->protocol = fragment.protocol;
  chosen->first_time = capture_time;
  return *chosen;
}

bool Ipv4Reassembler::conflicts(const Slot& slot, std::span<const std::uint8_t> data,
                                std::size_t offset, bool final_fragment) const noexcept {
  const std::size_t end = offset + data.size();
  if (final_fragment) {
    if (slot.end_known ? end != slot.end : end < slot.end) return true;
  } else if (slot.end_known && end > slot.end) {
    return true;
  }
  // Held blocks are whole except the final fragment's last one, which can only be compared with
  // another final fragment of the same end (checked above), so [from, to) is always held.
  for (std::size_t block = offset / kBlockBytes; block * kBlockBytes < end; ++block) {
    if (!is_covered(slot, block)) continue;
    const std::size_t from = block * kBlockBytes;
    const std::size_t to = std::min(from + kBlockBytes, end);
    if (!std::equal(slot.data + from, slot.data + to, data.begin() + (from - offset))) {
      return true;
    }
  }
  return false;
}

bool Ipv4Reassembler::is_covered(const Slot& slot, std::size_t block) noexcept {
  return ((slot.covered[block / 64] >> (block % 64)) & 1u) != 0;
}

void Ipv4Reassembler::release(Slot& slot) noexcept {
  std::uint8_t* const data = slot.data;
  slot = Slot{};
  slot.data = data;
}

}  // namespace lrodom::drivers::capture
