// VLP-16 packets per second on one core: parsing, geometry and scan assembly together, the
// whole work the LiDAR driver thread does per packet after the socket.

#include <benchmark/benchmark.h>

#include <vector>

#include "drivers/velodyne/scan_assembler.hpp"
#include "test/drivers/velodyne/synthetic_packets.hpp"

namespace {

using lrodom::core::LidarScan;
using lrodom::drivers::velodyne::ScanAssembler;
using lrodom::drivers::velodyne::ScanAssemblerConfig;
using lrodom::drivers::velodyne::ScanSink;

// Refills one scan forever, as the ring's consumer would hand slots back.
class RecyclingSink : public ScanSink {
 public:
  explicit RecyclingSink(std::size_t capacity) : scan_(capacity) {}
  LidarScan* begin_scan() noexcept override { return &scan_; }
  void publish_scan() noexcept override { ++published; }
  std::uint64_t published = 0;

 private:
  LidarScan scan_;
};

// Every record returns (the worst case: no empty sky), 10 s of a 600 rpm VLP-16.
void BM_Vlp16DecodeAndAssemble(benchmark::State& state) {
  lrodom::test::Vlp16Stream stream;
  stream.distance_raw = 7000;
  std::vector<std::vector<std::uint8_t>> packets;
  std::vector<std::int64_t> receive;
  constexpr int kPackets = 7540;
  for (int n = 0; n < kPackets; ++n) {
    packets.push_back(stream.packet(n));
    receive.push_back(stream.receive_ns(n, 1'800'000'000LL * 1'000'000'000LL));
  }
  ScanAssemblerConfig config;
  RecyclingSink sink(ScanAssembler::worst_case_points(lrodom::core::LidarModel::kVlp16));
  for (auto _ : state) {
    ScanAssembler assembler(config, sink);
    for (int n = 0; n < kPackets; ++n) {
      assembler.add_packet(packets[static_cast<std::size_t>(n)], receive[static_cast<std::size_t>(n)]);
    }
    assembler.flush();
  }
  state.SetItemsProcessed(state.iterations() * kPackets);
  state.counters["scans"] = static_cast<double>(sink.published);
}
BENCHMARK(BM_Vlp16DecodeAndAssemble)->Unit(benchmark::kMillisecond)->Repetitions(5);

}  // namespace

BENCHMARK_MAIN();
