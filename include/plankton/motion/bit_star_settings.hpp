// SPDX-License-Identifier: MIT
/// @file motion/bit_star_settings.hpp
/// Settings of BIT* (kept apart from the algorithm, as Ruckig and VAMP do).
#pragma once

#include <cstddef>

namespace plankton::motion {

/// Settings of `BitStar`; defaults follow OMPL's BITstar (100 samples per batch, k-nearest RGG).
struct BitStarSettings {
  /// Samples drawn per batch (m in Gammell et al. 2015, Alg. 1 line 5).
  std::size_t samples_per_batch = 100;
  /// Scale of the k-nearest connection count k = rewire_factor * e (1 + 1/n) log(q) (Karaman & Frazzoli 2011).
  double rewire_factor = 1.1;
  /// Sample the informed set (prolate hyperspheroid, Gammell et al. 2014) once a solution exists.
  bool informed_sampling = true;
  /// Prune states that cannot improve the solution at the start of a batch (Alg. 2).
  bool prune = true;
  /// Only prune when the solution improved by more than this fraction since the last prune.
  double prune_threshold = 0.05;
  /// Stop at the first solution instead of improving until the budget ends.
  bool stop_on_first_solution = false;
  /// Stop once the solution cost is within this factor of the straight-line lower bound (<= 1: never).
  double stop_at_cost_factor = 0.0;
  /// With a goal sampler: goal configurations drawn per batch.
  std::size_t goal_samples_per_batch = 4;
  /// Rejection-sampling attempts per informed sample before it is skipped.
  std::size_t max_sample_attempts = 1000;
  /// Measure time per phase (sampling, nearest-neighbour queries, checking) into the statistics.
  bool time_phases = true;
};

}  // namespace plankton::motion
