// SPDX-License-Identifier: MIT
/// @file core/stopwatch.hpp
/// A monotonic stopwatch (std::chrono::steady_clock).
#pragma once

#include <chrono>
#include <cstdint>

namespace plankton {

/// Monotonic stopwatch; starts on construction.
class Stopwatch {
 public:
  using clock = std::chrono::steady_clock;  ///< the monotonic clock used
  Stopwatch() noexcept : start_(clock::now()) {}
  /// Restart from zero.
  void reset() noexcept { start_ = clock::now(); }
  /// Elapsed seconds.
  [[nodiscard]] double seconds() const noexcept {
    return std::chrono::duration<double>(clock::now() - start_).count();
  }
  /// Elapsed nanoseconds.
  [[nodiscard]] std::int64_t nanoseconds() const noexcept {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now() - start_).count();
  }

 private:
  clock::time_point start_;
};

}  // namespace plankton
