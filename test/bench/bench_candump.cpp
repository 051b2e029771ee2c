// candump log lines per second on one core: the parser alone over lines in memory, and the
// whole reader (line splitting, parsing, bus lookup) over the same log through fmemopen. The log
// is what a radar and IMU bus give: classic 8-byte frames, 29-bit ids, candump's padding.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/capture/candump_line.hpp"
#include "drivers/capture/candump_reader.hpp"

namespace {

namespace capture = lrodom::drivers::capture;

constexpr int kLines = 100'000;

std::string make_log() {
  std::mt19937 rng(7);
  std::string text;
  unsigned long long micros = 1'700'000'000'000'000ULL;
  char line[96];
  for (int k = 0; k < kLines; ++k) {
    micros += 250 + rng() % 100;
    const unsigned id = 0x0C000000u + static_cast<unsigned>(rng() % 0x400);
    const unsigned long long data = (static_cast<unsigned long long>(rng()) << 32) | rng();
    std::snprintf(line, sizeof line, "(%010llu.%06llu)  can%u %08X#%016llX\n", micros / 1'000'000,
                  micros % 1'000'000, k % 2, id, data);
    text += line;
  }
  return text;
}

const std::string& log_text() {
  static const std::string text = make_log();
  return text;
}

void BM_ParseCandumpLine(benchmark::State& state) {
  std::vector<std::string_view> lines;
  std::string_view rest = log_text();
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    lines.push_back(rest.substr(0, end));
    rest.remove_prefix(end + 1);
  }
  capture::CandumpLine out;
  for (auto _ : state) {
    for (std::string_view line : lines) {
      benchmark::DoNotOptimize(capture::parse_candump_line(line, out));
      benchmark::DoNotOptimize(out);
    }
  }
  state.SetItemsProcessed(state.iterations() * kLines);
}
BENCHMARK(BM_ParseCandumpLine)->Unit(benchmark::kMillisecond)->Repetitions(5);

void BM_CandumpReader(benchmark::State& state) {
  std::string text = log_text();
  constexpr capture::CandumpBus kBuses[] = {{"can0", 0}, {"can1", 1}};
  std::int64_t frames = 0;
  for (auto _ : state) {
    std::string error;
    auto reader = capture::CandumpReader::open(fmemopen(text.data(), text.size(), "rb"), "log",
                                               kBuses, error);
    if (reader == nullptr) {
      state.SkipWithError(error.c_str());
      return;
    }
    lrodom::drivers::can::CanFrame frame;
    while (reader->next(frame) == capture::CandumpReadStatus::kFrame) {
      benchmark::DoNotOptimize(frame);
      ++frames;
    }
  }
  if (frames != state.iterations() * kLines) state.SkipWithError("frames lost");
  state.SetItemsProcessed(state.iterations() * kLines);
}
BENCHMARK(BM_CandumpReader)->Unit(benchmark::kMillisecond)->Repetitions(5);

}  // namespace

BENCHMARK_MAIN();
