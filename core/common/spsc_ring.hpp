#pragma once
// Lock-free single-producer single-consumer ring buffer.
//
// - Capacity is a power of two, fixed at construction; every slot is constructed then and never
//   again, so slots may own preallocated storage (a LidarScan) and be refilled in place.
// - head_ (next slot to write) belongs to the producer, tail_ (next slot to read) to the consumer;
//   each sits on its own cache line with that side's cached copy of the other index, so in the
//   common case neither side touches the other's line.
// - Indices count up forever (64 bits never wrap in practice) and are masked on access, so all
//   `capacity` slots are usable and "full" is simply head - tail == capacity.
// - Exactly one thread may call the producer functions and exactly one the consumer functions.

#include <atomic>
#include <bit>
#include <cstddef>
#include <memory>
#include <new>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace lrodom::core {

template <typename T>
class SpscRing {
 public:
  // Slots are default-constructed. Throws std::invalid_argument unless capacity is a power of
  // two (construction is start-up, where exceptions are allowed).
  explicit SpscRing(std::size_t capacity)
    requires std::is_default_constructible_v<T>
      : SpscRing(capacity, [](std::size_t) { return T{}; }) {}

  // Slot i is move-constructed from make_slot(i): for slot types that need a capacity.
  template <typename MakeSlot>
  SpscRing(std::size_t capacity, MakeSlot&& make_slot)
      : mask_(checked_capacity(capacity) - 1), slots_(allocate(capacity)) {
    try {
      for (std::size_t i = 0; i < capacity; ++i) {
        ::new (static_cast<void*>(&slots_[i])) T(make_slot(i));
        constructed_ = i + 1;
      }
    } catch (...) {
      destroy_slots();
      throw;
    }
  }

  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  ~SpscRing() { destroy_slots(); }

  std::size_t capacity() const noexcept { return mask_ + 1; }

  // ---- producer side ----

  bool try_push(const T& item) noexcept(std::is_nothrow_copy_assignable_v<T>) {
    T* slot = try_claim();
    if (slot == nullptr) return false;
    *slot = item;
    commit();
    return true;
  }

  bool try_push(T&& item) noexcept(std::is_nothrow_move_assignable_v<T>) {
    T* slot = try_claim();
    if (slot == nullptr) return false;
    *slot = std::move(item);
    commit();
    return true;
  }

  // Zero-copy write: returns the next free slot to fill in place, or nullptr when full. The
  // slot becomes visible to the consumer only at commit(). Calling try_claim() again before
  // commit() returns the same slot.
  T* try_claim() noexcept {
    // Relaxed: head_ is written only by this thread.
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - cached_tail_ == capacity()) {
      // Acquire: pairs with the consumer's release in release(), so the consumer has finished
      // with the slot we are about to overwrite.
      cached_tail_ = tail_.load(std::memory_order_acquire);
      if (head - cached_tail_ == capacity()) return nullptr;
    }
    return &slots_[head & mask_];
  }

  // Publishes the slot returned by the last try_claim().
  void commit() noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    // Release: the slot's contents happen-before the consumer's acquire load of head_.
    head_.store(head + 1, std::memory_order_release);
  }

  // ---- consumer side ----

  bool try_pop(T& out) noexcept(std::is_nothrow_move_assignable_v<T>) {
    T* slot = try_front();
    if (slot == nullptr) return false;
    out = std::move(*slot);
    release();
    return true;
  }

  // Zero-copy read: the oldest unread slot, or nullptr when empty. It stays valid and owned by
  // the consumer until release().
  T* try_front() noexcept {
    // Relaxed: tail_ is written only by this thread.
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == cached_head_) {
      // Acquire: pairs with the producer's release in commit(), making the slot's contents
      // visible before we read them.
      cached_head_ = head_.load(std::memory_order_acquire);
      if (tail == cached_head_) return nullptr;
    }
    return &slots_[tail & mask_];
  }

  // Hands the slot returned by the last try_front() back to the producer.
  void release() noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    // Release: our reads of the slot happen-before the producer reuses it.
    tail_.store(tail + 1, std::memory_order_release);
  }

  // ---- either side ----

  // A snapshot that may be stale by the time it is used; for statistics only.
  std::size_t size_approx() const noexcept {
    // Relaxed: no data is read on the strength of this value.
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    const std::size_t head = head_.load(std::memory_order_relaxed);
    return head >= tail ? head - tail : 0;
  }

 private:
  // Destructive interference size: g++ 12 knows it, but warns that it may change between
  // compiler versions; 64 bytes is right for every x86-64 and most ARM64 cores.
  static constexpr std::size_t kCacheLine = 64;

  static std::size_t checked_capacity(std::size_t capacity) {
    if (capacity == 0 || !std::has_single_bit(capacity)) {
      throw std::invalid_argument("SpscRing capacity must be a power of two");
    }
    return capacity;
  }

  void destroy_slots() noexcept {
    for (std::size_t i = 0; i < constructed_; ++i) slots_[i].~T();
    constructed_ = 0;
  }

  struct SlotDeleter {
    void operator()(T* p) const noexcept {
      ::operator delete(static_cast<void*>(p), std::align_val_t{alignof(T)});
    }
  };

  static std::unique_ptr<T[], SlotDeleter> allocate(std::size_t capacity) {
    void* raw = ::operator new(capacity * sizeof(T), std::align_val_t{alignof(T)});
    return std::unique_ptr<T[], SlotDeleter>(static_cast<T*>(raw));
  }

  const std::size_t mask_;
  std::unique_ptr<T[], SlotDeleter> slots_;
  std::size_t constructed_ = 0;

  alignas(kCacheLine) std::atomic<std::size_t> head_{0};
  std::size_t cached_tail_ = 0;  // producer's last view of tail_

  alignas(kCacheLine) std::atomic<std::size_t> tail_{0};
  std::size_t cached_head_ = 0;  // consumer's last view of head_
};

}  // namespace lrodom::core
