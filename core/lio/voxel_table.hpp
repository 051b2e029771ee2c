#pragma once
// An open-addressing hash table from voxel keys to 32-bit values (the owner's indices into its
// own arrays), allocated once.
//
// Why this layout: a slot holds the key itself, so a probe compares keys without leaving the
// table; linear probing walks consecutive slots, mostly within one cache line; there are at
// least twice as many slots as keys allowed, so the load stays <= 1/2, probes stay short and
// always end at an empty slot. erase() shifts the entries that follow back into the hole
// instead of leaving a tombstone, so a table that sees inserts and erases forever (the local
// map) never fills up with tombstones or slows down.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/lio/voxel_key.hpp"

namespace lrodom::core {

class VoxelTable {
 public:
  // A value no entry has: find()'s "absent", insert()'s "table at capacity".
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  static constexpr std::size_t kMaxCapacity = std::size_t{1} << 30;

  // Room for `capacity` keys in bit_ceil(2 * capacity) slots (16 bytes each). Throws
  // std::invalid_argument unless capacity is in 1..2^30 (owners validate their config first,
  // naming the key).
  explicit VoxelTable(std::size_t capacity);
  VoxelTable(const VoxelTable&) = delete;
  VoxelTable& operator=(const VoxelTable&) = delete;
  VoxelTable(VoxelTable&&) = delete;
  VoxelTable& operator=(VoxelTable&&) = delete;

  struct Inserted {
    std::uint32_t value = kNone;  // the key's value; kNone when refused
    bool added = false;           // true when the key was new and `value` was stored
  };

  // The key's value if it is present. Otherwise stores `value` (not kNone) for it, unless the
  // table already holds capacity() keys: then nothing is stored and the result is {kNone, false}.
  Inserted insert(const VoxelKey& key, std::uint32_t value) noexcept {
    const std::uint32_t s = probe(key);
    if (slots_[s].value != kNone) return {slots_[s].value, false};
    if (size_ == capacity_) return {};
    slots_[s] = Slot{key, value};
    ++size_;
    return {value, true};
  }

  // The key's value, or kNone.
  std::uint32_t find(const VoxelKey& key) const noexcept { return slots_[probe(key)].value; }

  // Gives a present key a new value; false (and no change) when the key is absent.
  bool assign(const VoxelKey& key, std::uint32_t value) noexcept {
    Slot& slot = slots_[probe(key)];
    if (slot.value == kNone) return false;
    slot.value = value;
    return true;
  }

  // Removes a key; false when it is absent. Backward shift: each following entry of the run
  // whose probe passed the hole moves into it, and the hole moves to where that entry was.
  bool erase(const VoxelKey& key) noexcept {
    std::uint32_t hole = probe(key);
    if (slots_[hole].value == kNone) return false;
    for (std::uint32_t j = (hole + 1) & mask_; slots_[j].value != kNone; j = (j + 1) & mask_) {
      const std::uint32_t home = voxel_home_slot(slots_[j].key, slot_bits_);
      // The entry at j may fill the hole when its home is not in (hole, j], cyclically: it got
      // to j only by probing past the hole. Otherwise moving it would put it before its home.
      if (((j - home) & mask_) >= ((j - hole) & mask_)) {
        slots_[hole] = slots_[j];
        hole = j;
      }
    }
    slots_[hole].value = kNone;
    --size_;
    return true;
  }

  // Empties the table: one pass over every slot. All-ones bytes make every value kNone (and
  // every key (-1, -1, -1), which an empty slot's key may be), and memset writes them several
  // times faster than a loop storing slot by slot.
  void clear() noexcept {
    std::memset(static_cast<void*>(slots_.get()), 0xFF, slot_count() * sizeof(Slot));
    size_ = 0;
  }

  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return capacity_; }
  std::size_t slot_count() const noexcept { return std::size_t{mask_} + 1; }
  unsigned slot_bits() const noexcept { return slot_bits_; }

 private:
  struct Slot {
    VoxelKey key;
    std::uint32_t value = kNone;  // kNone: empty
  };
  static_assert(sizeof(Slot) == 16 && std::is_trivially_copyable_v<Slot>);

  // The slot holding key, or the empty slot where its probe ends (where it would be inserted).
  std::uint32_t probe(const VoxelKey& key) const noexcept {
    std::uint32_t s = voxel_home_slot(key, slot_bits_);
    while (slots_[s].value != kNone && !(slots_[s].key == key)) s = (s + 1) & mask_;
    return s;
  }

  std::unique_ptr<Slot[]> slots_;
  std::uint32_t mask_ = 0;
  unsigned slot_bits_ = 0;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

inline VoxelTable::VoxelTable(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0 || capacity > kMaxCapacity) {
    throw std::invalid_argument("voxel table: capacity " + std::to_string(capacity) +
                                " is outside 1..2^30");
  }
  const std::size_t slots = std::bit_ceil(2 * capacity);
  mask_ = static_cast<std::uint32_t>(slots - 1);
  slot_bits_ = static_cast<unsigned>(std::countr_zero(slots));
  slots_ = std::make_unique<Slot[]>(slots);
}

}  // namespace lrodom::core
