#pragma once
// The producer's side of the input merger's watermark (core/pipeline/input_merger.hpp), shared between one producer thread and
// the core thread: the producer publishes how far its stream is complete, and keeps its stream
// in key order by refusing an item that comes after the watermark already passed its key.
//
// Why refuse rather than pass it on: once the watermark has passed a key the core may already
// have handed on later items, or may not, depending on thread timing; either way the item is
// too late for the pipeline. Refusing it in the producer, on the data alone, keeps replays
// deterministic. Refusals are counted.
//
// The producer's order for each item: admit(key), push it into the ring, advance(key). The
// consumer reads watermark() before it looks at the ring's head, so an empty ring after a
// watermark w means every item at or below w has been consumed.

#include <atomic>
#include <cstdint>
#include <limits>

#include "core/common/time.hpp"

namespace lrodom::core {

// A stream that will deliver nothing more (the end of a capture).
inline constexpr TimeNs kStreamFinished = std::numeric_limits<TimeNs>::max();

class StreamWatermark {
 public:
  // Producer: whether an item with this key may still be pushed (false counts it as late).
  bool admit(TimeNs key) noexcept {
    // Relaxed: watermark_ is written only by the producer, this thread.
    if (key >= watermark_.load(std::memory_order_relaxed)) return true;
    // Relaxed: a statistic; nothing is read on the strength of it.
    late_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }

  // Producer: every item at or below `key` has been pushed. Never moves back.
  void advance(TimeNs key) noexcept {
    // Relaxed: written only by this thread.
    if (key <= watermark_.load(std::memory_order_relaxed)) return;
    // Release: the pushes of the items at or below `key` happen-before the consumer's acquire
    // load that sees it.
    watermark_.store(key, std::memory_order_release);
  }

  // Producer: nothing more will come.
  void finish() noexcept { advance(kStreamFinished); }

  // Consumer: read before looking at the ring's head.
  TimeNs watermark() const noexcept {
    // Acquire: pairs with advance()'s release (see there).
    return watermark_.load(std::memory_order_acquire);
  }

  std::uint64_t late() const noexcept {
    // Relaxed: a statistic.
    return late_.load(std::memory_order_relaxed);
  }

 private:
  std::atomic<TimeNs> watermark_{std::numeric_limits<TimeNs>::min()};
  std::atomic<std::uint64_t> late_{0};
};

}  // namespace lrodom::core
