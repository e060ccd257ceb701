// SPDX-License-Identifier: MIT
/// @file learning/critical_sampler.hpp
/// The Learn-and-Link sampler (Molina, Kumar & Srivastava, ICRA 2020, sec. IV-C): with probability p a
/// configuration whose workspace projection lies in a (predicted or labelled) critical region, otherwise a
/// uniform configuration. Because every state keeps probability density >= (1 - p) x uniform, a planner
/// using it stays probabilistically complete.
///
/// The sampler works for any robot whose configuration space has a 2-D workspace projection: a
/// `WorkspaceLift` turns a workspace point into a configuration. For the SE(2) robot (`Se2Lift`) the
/// position is the sampled point of the region (uniform inside a uniformly chosen critical pixel) and the
/// orientation is uniform in its bounds. A planar arm would lift a point by sampling an inverse-kinematics
/// solution for its end effector (or any link chosen as the projection).
#pragma once

#include <concepts>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <plankton/core/error.hpp>
#include <plankton/core/random.hpp>
#include <plankton/learning/clusters.hpp>
#include <plankton/learning/image.hpp>
#include <plankton/learning/se2.hpp>
#include <plankton/motion/sampler.hpp>

namespace plankton::learning {

/// Turns a workspace point (x, y) into a configuration: `l.lift(rng, x, y, out)`.
template <class L, class State>
concept WorkspaceLift = requires(const L& l, Rng& rng, double x, double y, State& out) {
  { l.lift(rng, x, y, out) };
};

/// SE(2) lift: position (x, y), orientation uniform in the space's theta bounds.
class Se2Lift {
 public:
  /// Lift into `space` (kept by reference).
  explicit Se2Lift(const Se2Space& space) noexcept : space_(&space) {}
  /// Write (x, y, theta ~ U[theta_lo, theta_hi)) into `out`.
  void lift(Rng& rng, double x, double y, Se2State& out) const noexcept {
    out[0] = x;
    out[1] = y;
    out[2] = rng.uniform(space_->lower()[2], space_->upper()[2]);
  }

 private:
  const Se2Space* space_;
};

/// Critical regions on a pixel grid: the critical pixels (indices j * columns + i).
struct CriticalRegions {
  PixelGrid grid{};                    ///< grid the pixel indices refer to
  std::vector<std::uint32_t> pixels;   ///< critical pixels (sorted, unique)
  /// True when there is no critical pixel (the sampler is then uniform).
  [[nodiscard]] bool empty() const noexcept { return pixels.empty(); }
};

/// Critical regions from a binary mask (> 0.5) on `grid`.
/// @throws InputError `plankton.learning.regions.size` when the mask does not match the grid.
[[nodiscard]] inline CriticalRegions regions_from_mask(const PixelGrid& grid, const Image& mask) {
  if (mask.width != grid.columns || mask.height != grid.rows)
    plankton::detail::throw_input_error("plankton.learning.regions.size", {"<mask>", 0, 0, ""},
                                        "mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                                            ", grid is " + std::to_string(grid.columns) + "x" + std::to_string(grid.rows));
  CriticalRegions r{grid, {}};
  for (std::uint32_t p = 0; p < mask.size(); ++p)
    if (mask.data[p] > 0.5f) r.pixels.push_back(p);
  return r;
}

/// Critical regions from clusters on `grid`.
[[nodiscard]] inline CriticalRegions regions_from_clusters(const PixelGrid& grid, const std::vector<Cluster>& clusters) {
  return regions_from_mask(grid, cluster_mask(grid.columns, grid.rows, clusters));
}

/// Learn-and-Link sampler: critical regions with probability `p`, `Uniform` samples otherwise
/// (a `motion::Sampler`; usable by `motion::RrtConnect` and `MultiSourceRrtConnect`).
template <class Space, class Lift, class Uniform = motion::UniformSampler<Space>>
  requires WorkspaceLift<Lift, typename Space::State>
class CriticalRegionSampler {
 public:
  /// Configuration type.
  using State = typename Space::State;

  /// Sample `regions` with probability `p` in [0, 1], else from `uniform`.
  /// @throws InputError `plankton.learning.sampler.probability` when p is outside [0, 1].
  CriticalRegionSampler(CriticalRegions regions, double p, Lift lift, Uniform uniform)
      : regions_(std::move(regions)), p_(p), lift_(std::move(lift)), uniform_(std::move(uniform)) {
    if (!(p >= 0.0 && p <= 1.0))
      plankton::detail::throw_input_error("plankton.learning.sampler.probability", {"<CriticalRegionSampler>", 0, 0, "p"},
                                          "the critical-region probability must be in [0, 1], got " + std::to_string(p));
  }

  /// One sample: critical with probability p (and when regions exist), uniform otherwise.
  void sample(Rng& rng, State& out) noexcept {
    if (!regions_.empty() && rng.bernoulli(p_)) {
      sample_critical(rng, out);
      return;
    }
    ++uniform_draws_;
    uniform_.sample(rng, out);
  }
  /// A sample from the critical regions only (uniform pixel, uniform point inside it, lifted);
  /// uniform when there are no regions.
  void sample_critical(Rng& rng, State& out) noexcept {
    if (regions_.empty()) {
      ++uniform_draws_;
      uniform_.sample(rng, out);
      return;
    }
    ++critical_draws_;
    const std::uint32_t p = regions_.pixels[rng.below(regions_.pixels.size())];
    const auto cols = static_cast<std::uint32_t>(regions_.grid.columns);
    const double x = (static_cast<double>(p % cols) + rng.uniform()) * regions_.grid.dx();
    const double y = (static_cast<double>(p / cols) + rng.uniform()) * regions_.grid.dy();
    lift_.lift(rng, x, y, out);
  }
  /// Samples drawn from the critical regions so far.
  [[nodiscard]] std::uint64_t critical_draws() const noexcept { return critical_draws_; }
  /// Uniform samples drawn so far.
  [[nodiscard]] std::uint64_t uniform_draws() const noexcept { return uniform_draws_; }
  /// The regions.
  [[nodiscard]] const CriticalRegions& regions() const noexcept { return regions_; }
  /// The critical-region probability p.
  [[nodiscard]] double probability() const noexcept { return p_; }

 private:
  CriticalRegions regions_;
  double p_;
  Lift lift_;
  Uniform uniform_;
  std::uint64_t critical_draws_ = 0, uniform_draws_ = 0;
};

/// The SE(2) Learn-and-Link sampler.
using Se2CriticalSampler = CriticalRegionSampler<Se2Space, Se2Lift>;

/// SE(2) sampler over `space` with `regions` and probability `p`.
[[nodiscard]] inline Se2CriticalSampler make_se2_critical_sampler(const Se2Space& space, CriticalRegions regions, double p) {
  return Se2CriticalSampler(std::move(regions), p, Se2Lift(space), motion::UniformSampler<Se2Space>(space));
}

}  // namespace plankton::learning
