// Items per second through lrodom's SPSC ring and through boost::lockfree::spsc_queue, one
// producer thread and one consumer thread, in the same run so the machine's noise hits both.

#include <benchmark/benchmark.h>

#include <boost/lockfree/spsc_queue.hpp>
#include <pthread.h>
#include <sched.h>

#include <cstdint>
#include <thread>

#include "core/common/spsc_ring.hpp"

namespace {

constexpr std::size_t kCapacity = 1024;
constexpr std::uint64_t kItemsPerIteration = 1'000'000;

// Each side on a core of its own, when the machine has two: otherwise the scheduler's choices
// (both threads on one core for a while) swamp the difference between the queues.
void pin_to_cpu(int cpu) {
  if (std::thread::hardware_concurrency() < 2) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
}

template <typename Push, typename Pop>
void run_pair(benchmark::State& state, Push push, Pop pop) {
  pin_to_cpu(0);
  for (auto _ : state) {
    std::thread producer([&] {
      pin_to_cpu(1);
      for (std::uint64_t i = 0; i < kItemsPerIteration; ++i) {
        while (!push(i)) {
        }
      }
    });
    std::uint64_t sum = 0;
    std::uint64_t value = 0;
    for (std::uint64_t received = 0; received < kItemsPerIteration;) {
      if (pop(value)) {
        sum += value;
        ++received;
      }
    }
    producer.join();
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kItemsPerIteration));
}

void BM_LrodomSpscRing(benchmark::State& state) {
  lrodom::core::SpscRing<std::uint64_t> ring(kCapacity);
  run_pair(
      state, [&](std::uint64_t v) { return ring.try_push(v); },
      [&](std::uint64_t& v) { return ring.try_pop(v); });
}

void BM_BoostSpscQueue(benchmark::State& state) {
  boost::lockfree::spsc_queue<std::uint64_t, boost::lockfree::capacity<kCapacity>> queue;
  run_pair(
      state, [&](std::uint64_t v) { return queue.push(v); },
      [&](std::uint64_t& v) { return queue.pop(v); });
}

BENCHMARK(BM_LrodomSpscRing)->UseRealTime()->Unit(benchmark::kMillisecond)->Repetitions(9);
BENCHMARK(BM_BoostSpscQueue)->UseRealTime()->Unit(benchmark::kMillisecond)->Repetitions(9);

}  // namespace

BENCHMARK_MAIN();
