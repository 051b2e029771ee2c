#pragma once
// Test inputs for the Xsens driver: CAN frames from literal bytes, and a synthetic MTi whose
// clock has a known offset and drift, sending over a bus with random positive delays. The
// truth (the delay-free arrival time of every sample time frame) is computed here from the
// model, independently of the mapper under test.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <vector>

#include "core/common/time.hpp"
#include "drivers/can/can_frame.hpp"

namespace lrodom::test {

inline drivers::can::CanFrame mti_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes,
                                        core::TimeNs time_ns = 0) {
  drivers::can::CanFrame f;
  f.id = id;
  f.time_ns = time_ns;
  f.len = static_cast<std::uint8_t>(bytes.size());
  std::size_t i = 0;
  for (std::uint8_t b : bytes) f.data[i++] = b;
  return f;
}

// Big-endian int16 fields, for frames whose values are chosen by the test.
inline drivers::can::CanFrame mti_int16_frame(std::uint32_t id, std::initializer_list<int> raw,
                                              core::TimeNs time_ns = 0) {
  drivers::can::CanFrame f;
  f.id = id;
  f.time_ns = time_ns;
  std::size_t i = 0;
  for (int v : raw) {
    const auto u = static_cast<std::uint16_t>(v);
    f.data[i++] = static_cast<std::uint8_t>(u >> 8);
    f.data[i++] = static_cast<std::uint8_t>(u & 0xFF);
  }
  f.len = static_cast<std::uint8_t>(i);
  return f;
}

inline drivers::can::CanFrame mti_u32_frame(std::uint32_t id, std::uint32_t v,
                                            core::TimeNs time_ns = 0) {
  return mti_frame(id,
                   {static_cast<std::uint8_t>(v >> 24), static_cast<std::uint8_t>(v >> 16),
                    static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)},
                   time_ns);
}

// A sensor clock and the bus between it and the host. Sample k has sensor time
// tick_start + k * period_ticks (wrapping at 2^32) and happens at host time
// host_start + k * period_ticks * tick_ns * (1 + skew); its first frame arrives latency_ns plus
// a random delay later: exponential with mean delay_mean_ns, plus outlier_ns with probability
// outlier_probability.
struct SyntheticMtiClock {
  double skew = 50e-6;  // host seconds per sensor second, minus 1: the sensor runs slow
  core::TimeNs host_start = 1'800'000'000LL * core::kNsPerSec;
  std::uint32_t tick_start = 123'456;
  std::uint32_t period_ticks = 25;  // 400 Hz
  core::TimeNs tick_ns = 100'000;
  core::TimeNs latency_ns = 150 * core::kNsPerUs;
  double delay_mean_ns = 300e3;
  double outlier_probability = 0.01;
  core::TimeNs outlier_ns = 5 * core::kNsPerMs;
  std::uint64_t seed = 1;

  std::uint32_t ticks(std::int64_t k) const {
    return static_cast<std::uint32_t>(tick_start + static_cast<std::uint64_t>(k) * period_ticks);
  }
  // When sample k's first frame can arrive at the earliest: the truth the mapper should find.
  core::TimeNs earliest_arrival(std::int64_t k) const {
    const double sensor_ns = static_cast<double>(k) * period_ticks * static_cast<double>(tick_ns);
    return host_start + std::llround(sensor_ns * (1.0 + skew)) + latency_ns;
  }
};

// Draws the bus delays of a SyntheticMtiClock, one per sample, reproducibly.
class DelayModel {
 public:
  explicit DelayModel(const SyntheticMtiClock& c)
      : rng_(c.seed),
        exponential_(1.0 / c.delay_mean_ns),
        outlier_(c.outlier_probability),
        outlier_ns_(c.outlier_ns) {}
  // The next delay; sets `outlier` when it includes the outlier.
  core::TimeNs next(bool& outlier) {
    outlier = outlier_(rng_);
    return std::llround(exponential_(rng_)) + (outlier ? outlier_ns_ : 0);
  }

 private:
  std::mt19937_64 rng_;
  std::exponential_distribution<double> exponential_;
  std::bernoulli_distribution outlier_;
  core::TimeNs outlier_ns_;
};

// The frames of `groups` MTi output groups in the default order and ids: sample time, group
// counter, status word, quaternion, rate of turn, acceleration, each frame at least 130 us after
// the previous (a 1 Mbit/s bus), the group's delay applied to all of them. Arrivals stay in
// order, as on a bus: a long delay holds up the groups behind it too.
inline std::vector<drivers::can::CanFrame> mti_stream(const SyntheticMtiClock& clock,
                                                      std::int64_t groups) {
  std::vector<drivers::can::CanFrame> frames;
  frames.reserve(static_cast<std::size_t>(groups) * 6);
  DelayModel delays(clock);
  constexpr core::TimeNs kFrameGapNs = 130 * core::kNsPerUs;
  core::TimeNs t = 0;
  for (std::int64_t k = 0; k < groups; ++k) {
    bool outlier = false;
    const core::TimeNs due = clock.earliest_arrival(k) + delays.next(outlier);
    t = k == 0 ? due : std::max(due, t + kFrameGapNs);
    frames.push_back(mti_u32_frame(0x005, clock.ticks(k), t));
    frames.push_back(mti_frame(0x006,
                               {static_cast<std::uint8_t>(k >> 8), static_cast<std::uint8_t>(k)},
                               t += kFrameGapNs));
    frames.push_back(mti_u32_frame(0x011, 0x00000003, t += kFrameGapNs));
    frames.push_back(mti_int16_frame(0x021, {32767, 0, 0, 0}, t += kFrameGapNs));
    frames.push_back(mti_int16_frame(0x032, {5, -7, static_cast<int>(k % 512)}, t += kFrameGapNs));
    frames.push_back(mti_int16_frame(0x034, {12, -30, 2511}, t += kFrameGapNs));
  }
  return frames;
}

}  // namespace lrodom::test
