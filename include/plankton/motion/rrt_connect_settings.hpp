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
