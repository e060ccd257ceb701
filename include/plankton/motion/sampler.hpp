// SPDX-License-Identifier: MIT
/// @file motion/sampler.hpp
/// State samplers: the `Sampler` concept (so later work can bias sampling, e.g. with learned critical
/// regions) and uniform, Gaussian-around-a-state and Halton (low-discrepancy) samplers.
///
/// Samplers draw from the planner's `plankton::Rng`, so a planner seed fixes the sequence. A sampler with
/// internal state (Halton) also offers `reset(Rng&)`, which planners call at the start of every solve.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string>
#include <utility>

#include <plankton/core/error.hpp>
#include <plankton/core/random.hpp>
#include <plankton/motion/space.hpp>

namespace plankton::motion {

/// A state sampler: `s.sample(rng, out)` writes a state (within the space bounds) into `out`.
template <class S, class State>
concept Sampler = requires(S& s, Rng& rng, State& out) {
  { s.sample(rng, out) };
};

/// A sampler with per-solve state: `s.reset(rng)` restarts its sequence (called by planners at solve start).
template <class S>
concept ResettableSampler = requires(S& s, Rng& rng) {
  { s.reset(rng) };
};

/// Restart `s` if it has per-solve state (no-op otherwise).
template <class S>
void reset_sampler(S& s, Rng& rng) noexcept {
  if constexpr (ResettableSampler<S>) s.reset(rng);
}

/// Uniform samples in the space's bounding box.
template <class Space>
class UniformSampler {
 public:
  /// Configuration type.
  using State = typename Space::State;
  /// Sample in `space` (kept by reference).
  explicit UniformSampler(const Space& space) noexcept : space_(&space) {}
  /// Write a uniform state into `out`.
  void sample(Rng& rng, State& out) const noexcept {
    const auto& lo = space_->lower();
    const auto& hi = space_->upper();
    for (Eigen::Index i = 0; i < lo.size(); ++i) out[i] = rng.uniform(lo[i], hi[i]);
  }

 private:
  const Space* space_;
};

/// Gaussian samples N(mean, diag(sigma^2)) around a state, re-drawn per joint until inside the bounds
/// (after 16 tries the joint is clamped), for sampling near a goal or a narrow passage.
template <class Space>
class GaussianSampler {
 public:
  /// Configuration type.
  using State = typename Space::State;
  /// Sample around `mean` with the same `sigma` on every joint.
  /// @throws InputError `plankton.motion.sampler.sigma` when sigma is not > 0.
  GaussianSampler(const Space& space, State mean, double sigma)
      : GaussianSampler(space, std::move(mean), State::Constant(space.dimension(), sigma)) {}
  /// Sample around `mean` with per-joint standard deviations.
  GaussianSampler(const Space& space, State mean, State sigma)
      : space_(&space), mean_(std::move(mean)), sigma_(std::move(sigma)) {
    if (mean_.size() != space.dimension() || sigma_.size() != space.dimension())
      plankton::detail::throw_input_error("plankton.motion.sampler.size", {"<GaussianSampler>", 0, 0, "mean"},
                                "expected " + std::to_string(space.dimension()) + " values");
    for (Eigen::Index i = 0; i < sigma_.size(); ++i)
      if (!(sigma_[i] > 0.0) || !std::isfinite(sigma_[i]))
        plankton::detail::throw_input_error("plankton.motion.sampler.sigma", {"<GaussianSampler>", 0, 0, "sigma"},
                                  "standard deviations must be finite and > 0, got " + std::to_string(sigma_[i]));
  }
  /// Write a Gaussian state (within bounds) into `out`.
  void sample(Rng& rng, State& out) const noexcept {
    const auto& lo = space_->lower();
    const auto& hi = space_->upper();
    for (Eigen::Index i = 0; i < lo.size(); ++i) {
      double v = mean_[i];
      for (int t = 0; t < 16; ++t) {
        v = rng.normal(mean_[i], sigma_[i]);
        if (v >= lo[i] && v <= hi[i]) break;
      }
      out[i] = std::clamp(v, lo[i], hi[i]);
    }
  }
  /// Move the centre.
  void set_mean(const State& m) { mean_ = m; }

 private:
  const Space* space_;
  State mean_, sigma_;
};

/// Halton low-discrepancy sequence (Halton 1960) with a Cranley-Patterson random shift drawn from the
/// seed at `reset()`: deterministic per seed, more even coverage than uniform. Up to 32 dimensions
/// (first 32 primes as bases).
template <class Space>
class HaltonSampler {
 public:
  /// Configuration type.
  using State = typename Space::State;
  /// Sample in `space` (kept by reference).
  /// @throws InputError `plankton.motion.sampler.dimension` above 32 joints.
  explicit HaltonSampler(const Space& space) : space_(&space) {
    if (space.dimension() > static_cast<int>(primes.size()))
      plankton::detail::throw_input_error("plankton.motion.sampler.dimension", {"<HaltonSampler>", 0, 0, "dimension"},
                                "Halton sampling supports up to 32 joints, got " + std::to_string(space.dimension()));
    shift_.fill(0.0);
  }
  /// Restart the sequence (index 1) with a new random shift from `rng`.
  void reset(Rng& rng) noexcept {
    index_ = 1;
    for (int i = 0; i < space_->dimension(); ++i) shift_[static_cast<std::size_t>(i)] = rng.uniform();
  }
  /// Next point of the shifted sequence, scaled to the bounds. (`rng` is not used: Halton is deterministic.)
  void sample(Rng& /*rng*/, State& out) noexcept {
    const auto& lo = space_->lower();
    const auto& hi = space_->upper();
    for (int i = 0; i < space_->dimension(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      double u = radical_inverse(index_, primes[k]) + shift_[k];
      if (u >= 1.0) u -= 1.0;
      out[i] = lo[i] + u * (hi[i] - lo[i]);
    }
    ++index_;
  }
  /// Radical inverse of `n` in base `b` (van der Corput): digits of n mirrored about the radix point.
  [[nodiscard]] static double radical_inverse(std::uint64_t n, std::uint32_t b) noexcept {
    double inv = 1.0 / b, f = inv, r = 0.0;
    while (n > 0) {
      r += static_cast<double>(n % b) * f;
      n /= b;
      f *= inv;
    }
    return r;
  }
  /// The first 32 primes (one Halton base per joint).
  static constexpr std::array<std::uint32_t, 32> primes{2,  3,  5,  7,  11, 13, 17, 19, 23, 29,  31,
                                                        37, 41, 43, 47, 53, 59, 61, 67, 71, 73,  79,
                                                        83, 89, 97, 101, 103, 107, 109, 113, 127, 131};

 private:
  const Space* space_;
  std::uint64_t index_ = 1;
  std::array<double, 32> shift_{};
};

}  // namespace plankton::motion
