// SPDX-License-Identifier: MIT
/// @file core/budget.hpp
/// Resource budget (wall time, iterations) plus a cancellation token; every planner takes one.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>

#include <plankton/core/stopwatch.hpp>

namespace plankton {

/// Shared flag another thread can set to stop a running planner.
class CancellationToken {
 public:
  CancellationToken() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  /// Ask every planner holding this token to stop.
  void cancel() noexcept { flag_->store(true, std::memory_order_relaxed); }
  /// True once cancel() was called on any copy.
  [[nodiscard]] bool cancelled() const noexcept { return flag_->load(std::memory_order_relaxed); }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

class BudgetClock;

/// A time and iteration budget with an optional cancellation token.
///
/// Copyable description; call `start()` to get a running clock. Checking is cheap:
/// `BudgetClock::exhausted(iterations)` reads the clock only every `check_every` calls.
struct Budget {
  double seconds = std::numeric_limits<double>::infinity();                 ///< wall-time limit
  std::uint64_t iterations = std::numeric_limits<std::uint64_t>::max();     ///< iteration/expansion limit
  CancellationToken token{};                                                ///< external stop request

  /// Budget of `s` seconds (no iteration limit).
  [[nodiscard]] static Budget of_seconds(double s) {
    Budget b;
    b.seconds = s;
    return b;
  }
  /// Budget of `n` iterations (no time limit).
  [[nodiscard]] static Budget of_iterations(std::uint64_t n) {
    Budget b;
    b.iterations = n;
    return b;
  }

  /// Start a running clock for this budget.
  [[nodiscard]] BudgetClock start() const noexcept;
};

/// A running budget: remembers the start time.
class BudgetClock {
 public:
  /// Start counting now.
  explicit BudgetClock(const Budget& b) noexcept : budget_(b) {}
  /// True when time or iterations are used up or the token was cancelled.
  [[nodiscard]] bool exhausted(std::uint64_t iterations_done) noexcept {
    if (iterations_done >= budget_.iterations) return true;
    if (++calls_ % check_every != 0 && !first_) return expired_;
    first_ = false;
    expired_ = watch_.seconds() >= budget_.seconds || budget_.token.cancelled();
    return expired_;
  }
  /// Checks the clock now (no amortisation).
  [[nodiscard]] bool expired_now() noexcept {
    expired_ = watch_.seconds() >= budget_.seconds || budget_.token.cancelled();
    return expired_;
  }
  /// True if the stop came from the token.
  [[nodiscard]] bool cancelled() const noexcept { return budget_.token.cancelled(); }
  /// Seconds since start.
  [[nodiscard]] double elapsed() const noexcept { return watch_.seconds(); }
  /// Seconds left (may be negative; infinity without a time limit).
  [[nodiscard]] double remaining() const noexcept { return budget_.seconds - watch_.seconds(); }
  static constexpr std::uint32_t check_every = 64;  ///< clock read interval for exhausted()

 private:
  Budget budget_;
  Stopwatch watch_{};
  std::uint32_t calls_ = 0;
  bool expired_ = false;
  bool first_ = true;
};

inline BudgetClock Budget::start() const noexcept { return BudgetClock(*this); }

}  // namespace plankton
