// Xsens MTi CAN frames per second on one core through ImuSampleAssembler, clock mapping
// included: the whole work the CAN driver thread does per IMU frame after the socket.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "drivers/xsens/imu_sample_assembler.hpp"
#include "test/drivers/xsens/mti_test_stream.hpp"

namespace {

namespace xs = lrodom::drivers::xsens;

// 60 s of a 400 Hz MTi sending all six fields per group (144000 frames), its clock 50 ppm slow,
// behind exponential bus delays with 5 ms outliers.
void BM_MtiFramesThroughAssembler(benchmark::State& state) {
  const lrodom::test::SyntheticMtiClock clock;
  const std::vector<lrodom::drivers::can::CanFrame> frames =
      lrodom::test::mti_stream(clock, 60 * 400);
  std::uint64_t samples = 0;
  for (auto _ : state) {
    xs::ImuSampleAssembler assembler{xs::ImuSampleAssemblerConfig{}};
    for (const auto& frame : frames) {
      const xs::FrameResult r = assembler.add_frame(frame);
      samples += r.outcome == xs::FrameOutcome::kSampleComplete ? 1 : 0;
    }
    benchmark::DoNotOptimize(assembler.completed());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frames.size()));
  state.counters["samples_per_pass"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_MtiFramesThroughAssembler)->Unit(benchmark::kMillisecond)->Repetitions(5);

}  // namespace

BENCHMARK_MAIN();
