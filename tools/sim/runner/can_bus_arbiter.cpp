#include "tools/sim/runner/can_bus_arbiter.hpp"

#include <algorithm>
#include <stdexcept>

namespace lrodom::sim {

CanBusArbiter::CanBusArbiter(std::size_t nodes, std::uint32_t bit_rate_bps, FrameSink sink)
    : clock_(bit_rate_bps), sink_(std::move(sink)), nodes_(nodes) {
  if (nodes == 0) throw std::invalid_argument("can bus: no nodes");
}

void CanBusArbiter::queue(std::size_t node, core::TimeNs ready,
                          const drivers::can::CanFrame& frame) {
  nodes_.at(node).push_back({ready, frame});
}

std::size_t CanBusArbiter::queued() const noexcept {
  std::size_t n = 0;
  for (const auto& q : nodes_) n += q.size();
  return n;
}

void CanBusArbiter::send_until(core::TimeNs horizon) {
  for (;;) {
    core::TimeNs earliest = INT64_MAX;
    for (const auto& q : nodes_) {
      if (!q.empty()) earliest = std::min(earliest, q.front().ready);
    }
    if (earliest == INT64_MAX) return;
    const core::TimeNs start = std::max(earliest, clock_.bus_free());
    if (start > horizon) return;
    // Arbitration among the heads ready at the start; equal keys (two nodes sending the same
    // id, a configuration error on a real bus) go to the lower node index.
    std::deque<Pending>* winner = nullptr;
    std::uint64_t best_key = 0;
    for (auto& q : nodes_) {
      if (q.empty() || q.front().ready > start) continue;
      const std::uint64_t key = can_arbitration_key(q.front().frame);
      if (winner == nullptr || key < best_key) {
        winner = &q;
        best_key = key;
      }
    }
    Pending sent = winner->front();
    winner->pop_front();
    max_wait_ns_ = std::max(max_wait_ns_, start - sent.ready);
    sent.frame.time_ns = clock_.schedule(start, sent.frame);
    ++frames_sent_;
    bits_sent_ += can_frame_bits(sent.frame);
    sink_(sent.frame);
  }
}

}  // namespace lrodom::sim
