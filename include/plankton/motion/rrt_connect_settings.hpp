// SPDX-License-Identifier: MIT
/// @file motion/rrt_connect_settings.hpp
/// Settings of RRT-Connect (kept apart from the algorithm, as Ruckig and VAMP do).
#pragma once

#include <cstddef>

namespace plankton::motion {

/// Settings of `RrtConnect`; defaults suit 6-16 joint arms with a 0.01-0.05 rad checker resolution.
struct RrtConnectSettings {
  /// Extension step ("range") in the space metric; <= 0 means 0.2 x the space's maximum extent (OMPL's default).
  double range = 0.0;
  /// Try the straight segment start -> each goal before growing trees (one motion check per goal).
  bool try_direct = true;
  /// Lazy edge evaluation (Bohlin & Kavraki 2000's lazy idea applied to RRT-Connect, as in Lazy RRT-Connect
  /// / OMPL's LazyRRT): EXTEND checks only the new *state*; tree edges are collision-checked when the two
  /// trees meet, and only the edges of the candidate path (unchecked ones only, newest first). An invalid
  /// edge removes the subtree below it from its tree and the search continues. false (default): every
  /// extension is motion-checked when it is made (Kuffner & LaValle 2000 as published). Lazy pays off when many
  /// extensions lead nowhere (narrow passages); on open scenes the final path's checks dominate and eager
  /// checking is as cheap or cheaper (docs/motion.md, benchmark).
  bool lazy = false;
  /// With a goal sampler: probability per iteration of drawing one more goal configuration
  /// (always drawn while the goal tree is empty).
  double goal_sample_probability = 0.05;
  /// On budget exhaustion return the start-tree path that ends closest to a goal, with status approximate.
  bool approximate_solutions = false;
  /// Measure time per phase (sampling, nearest-neighbour queries, checking) into the statistics.
  bool time_phases = true;
  /// Tree capacity reserved up front (states per tree), to avoid reallocation while planning.
  std::size_t reserve_states = 4096;
};

}  // namespace plankton::motion
