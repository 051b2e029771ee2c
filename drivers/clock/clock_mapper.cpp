#include "drivers/clock/clock_mapper.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lrodom::drivers {
namespace {

// Least squares, then again without the minima above the line by more than the tolerance,
// until the kept set settles. A handful of passes settle every case seen; the bound keeps the
// cost fixed.
constexpr int kFitPasses = 4;

// Beyond this an offset or line value does not fit the int64 arithmetic that follows.
constexpr double kMaxLineNs = 4e18;

void require(bool ok, const char* key, long long value, const char* allowed) {
  if (!ok) {
    throw std::invalid_argument(std::string("clock.") + key + ": " + std::to_string(value) +
                                " is not allowed (" + allowed + ")");
  }
}

}  // namespace

ClockMapper::ClockMapper(const ClockMapperConfig& config) : config_(config) {
  require(config.tick_ns > 0, "tick_ns", config.tick_ns, "> 0");
  require(config.counter_bits >= 8 && config.counter_bits <= 64, "counter_bits",
          config.counter_bits, "8..64");
  require(config.bucket_ns > 0, "bucket_ns", config.bucket_ns, "> 0");
  require(config.bucket_count >= kMinFitBuckets && config.bucket_count <= kMaxBuckets,
          "bucket_count", static_cast<long long>(config.bucket_count), "3..64");
  require(config.fit_tolerance_ns > 0, "fit_tolerance_ns", config.fit_tolerance_ns, "> 0");
  require(config.delayed_threshold_ns > 0, "delayed_threshold_ns", config.delayed_threshold_ns,
          "> 0");
  require(config.jump_threshold_ns > config.delayed_threshold_ns, "jump_threshold_ns",
          config.jump_threshold_ns, "> delayed_threshold_ns");
  require(config.jump_confirm_ns > 0, "jump_confirm_ns", config.jump_confirm_ns, "> 0");
  counter_mask_ =
      config.counter_bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << config.counter_bits) - 1;
}

ClockMapping ClockMapper::observe(std::uint64_t raw_ticks, core::TimeNs receive_ns) noexcept {
  ++stats_.observations;
  raw_ticks &= counter_mask_;
  if (!started_) return restart(raw_ticks, receive_ns, ClockStatus::kStarted);

  // Unwrap: a step of half the counter's range or more reads as a step back, which only a
  // restarted sensor takes (CAN keeps one id's frames in order).
  const std::uint64_t step = (raw_ticks - last_raw_) & counter_mask_;
  if (step > counter_mask_ / 2) {
    ++stats_.jumps_backward;
    return restart(raw_ticks, receive_ns, ClockStatus::kRestarted);
  }
  std::int64_t ticks = 0;
  std::int64_t x = 0;
  std::int64_t elapsed = 0;
  std::int64_t y = 0;
  if (__builtin_add_overflow(ticks_, static_cast<std::int64_t>(step), &ticks) ||
      __builtin_mul_overflow(ticks, config_.tick_ns, &x) ||
      __builtin_sub_overflow(receive_ns, start_host_ns_, &elapsed) ||
      __builtin_sub_overflow(elapsed, x, &y)) {
    ++stats_.jumps_early;
    return restart(raw_ticks, receive_ns, ClockStatus::kRestarted);
  }

  const double residual = static_cast<double>(y) - line(x);  // >= 0 up to noise: the delay
  const auto jump = static_cast<double>(config_.jump_threshold_ns);
  if (residual < -jump) {
    ++stats_.jumps_early;
    return restart(raw_ticks, receive_ns, ClockStatus::kRestarted);
  }
  ClockStatus status = ClockStatus::kTracking;
  if (residual > jump) {
    // Either a stall's backlog (brief) or a host clock step (lasting). Kept out of the minima
    // either way, so a run of them cannot drag the line.
    core::TimeNs late_for = 0;
    if (!late_run_) {
      late_run_ = true;
      late_since_ns_ = receive_ns;
    } else if (__builtin_sub_overflow(receive_ns, late_since_ns_, &late_for) ||
               late_for >= config_.jump_confirm_ns) {
      ++stats_.jumps_late;
      return restart(raw_ticks, receive_ns, ClockStatus::kRestarted);
    }
    status = ClockStatus::kDelayed;
  } else {
    late_run_ = false;
    add_point(x, y);
    if (residual > static_cast<double>(config_.delayed_threshold_ns)) {
      status = ClockStatus::kDelayed;
    }
  }
  if (status == ClockStatus::kDelayed) ++stats_.delayed;

  // The line as it stands after this frame (in the first sub-window a new minimum moves it).
  const double offset = line(x);
  core::TimeNs host = 0;
  if (!(std::fabs(offset) < kMaxLineNs) || __builtin_add_overflow(start_host_ns_, x, &host) ||
      __builtin_add_overflow(host, std::llround(offset), &host)) {
    ++stats_.jumps_early;
    return restart(raw_ticks, receive_ns, ClockStatus::kRestarted);
  }
  last_raw_ = raw_ticks;
  ticks_ = ticks;
  return {host, status};
}

ClockMapping ClockMapper::restart(std::uint64_t raw_ticks, core::TimeNs receive_ns,
                                  ClockStatus status) noexcept {
  started_ = true;
  start_host_ns_ = receive_ns;
  last_raw_ = raw_ticks;
  ticks_ = 0;
  late_run_ = false;
  open_valid_ = false;
  closed_head_ = 0;
  closed_count_ = 0;
  x_c_ = 0.0;
  y_c_ = 0.0;
  slope_ = 0.0;
  add_point(0, 0);
  return {receive_ns, status};
}

void ClockMapper::add_point(std::int64_t x, std::int64_t y) noexcept {
  const std::int64_t key = x / config_.bucket_ns;  // x >= 0: the counter never steps back
  if (!open_valid_) {
    open_ = {key, x, y};
    open_valid_ = true;
  } else if (key == open_.key) {
    // The lowest point once the line's slope is taken out: a plain minimum of y would favour
    // the sub-window's early (or late) end under drift and sit on a frame with a larger delay.
    const double below =
        static_cast<double>(y - open_.y_ns) - slope_ * static_cast<double>(x - open_.x_ns);
    if (below < 0.0) open_ = {key, x, y};
  } else {
    const std::size_t n = config_.bucket_count;
    if (closed_count_ < n) {
      closed_[(closed_head_ + closed_count_) % n] = open_;
      ++closed_count_;
    } else {
      closed_[closed_head_] = open_;
      closed_head_ = (closed_head_ + 1) % n;
    }
    open_ = {key, x, y};
    fit();
  }
  // Until the first fit: the lowest offset seen, no slope. The error this leaves grows with the
  // drift, to at most skew * (kMinFitBuckets + 1) * bucket_ns (200 us at 50 ppm and 1 s).
  if (!fitted()) y_c_ = std::fmin(y_c_, static_cast<double>(y));
}

void ClockMapper::fit() noexcept {
  const std::size_t n = closed_count_;
  if (n < kMinFitBuckets) return;
  // Relative to the newest minimum, so that the sums stay small.
  const auto x0 = static_cast<double>(closed(n - 1).x_ns);
  const auto y0 = static_cast<double>(closed(n - 1).y_ns);
  const auto tolerance = static_cast<double>(config_.fit_tolerance_ns);
  std::array<bool, kMaxBuckets> keep{};
  keep.fill(true);
  for (int pass = 0; pass < kFitPasses; ++pass) {
    double sx = 0.0;
    double sy = 0.0;
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      sx += static_cast<double>(closed(i).x_ns) - x0;
      sy += static_cast<double>(closed(i).y_ns) - y0;
      ++k;
    }
    // Too few left to fit (only after a pass that rejected most): keep the last fit.
    if (k < 2) break;
    const double mx = sx / static_cast<double>(k);
    const double my = sy / static_cast<double>(k);
    double sxx = 0.0;
    double sxy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      const double dx = static_cast<double>(closed(i).x_ns) - x0 - mx;
      sxx += dx * dx;
      sxy += dx * (static_cast<double>(closed(i).y_ns) - y0 - my);
    }
    // Distinct sub-windows keep sxx > 0: their minima lie in disjoint ranges of x.
    const double slope = sxy / sxx;
    x_c_ = x0 + mx;
    y_c_ = y0 + my;
    slope_ = slope;
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const double above = static_cast<double>(closed(i).y_ns) - y0 - my -
                           slope * (static_cast<double>(closed(i).x_ns) - x0 - mx);
      const bool in = above <= tolerance;
      changed = changed || in != keep[i];
      keep[i] = in;
    }
    if (!changed) break;
  }
}

}  // namespace lrodom::drivers
