// SPDX-License-Identifier: MIT
// Example 03: plan in a toy 2-D configuration space with RRT-Connect, shortcut the path, then
// time-parameterise it and print the statistics. Obstacles are discs and boxes directly in C-space;
// any type with `bool is_valid(const State&)` is a state checker, and DiscreteMotionValidator turns it
// into the motion validator the planners need.
#include <plankton/motion.hpp>

#include <cstdio>
#include <vector>

namespace {

/// A toy world: discs and axis-aligned boxes in the unit square.
struct DiscWorld {
  struct Disc {
    Eigen::Vector2d c;
    double r;
  };
  struct Box {
    Eigen::Vector2d lo, hi;
  };
  std::vector<Disc> discs{{{0.5, 0.5}, 0.18}, {{0.25, 0.72}, 0.1}, {{0.75, 0.25}, 0.12}};
  std::vector<Box> boxes{{{0.3, 0.15}, {0.42, 0.4}}, {{0.6, 0.62}, {0.9, 0.7}}};
  /// True when q is outside every obstacle.
  bool is_valid(const Eigen::Vector2d& q) const noexcept {
    for (const auto& d : discs)
      if ((q - d.c).squaredNorm() <= d.r * d.r) return false;
    for (const auto& b : boxes)
      if ((q.array() >= b.lo.array()).all() && (q.array() <= b.hi.array()).all()) return false;
    return true;
  }
};

}  // namespace

int main() {
  using namespace plankton;
  using namespace plankton::motion;
  using Space = JointSpace<2>;
  using V = Space::State;

  const Space space(V(0.0, 0.0), V(1.0, 1.0));
  DiscWorld world;
  DiscreteMotionValidator<Space, DiscWorld> checker(space, world, 0.005);  // 5 mrad between checked states

  // 1. plan
  RrtConnectSettings settings;
  settings.range = 0.1;
  RrtConnect<Space, decltype(checker)> planner(space, checker, settings);
  const auto problem = make_problem<V>(V(0.05, 0.05), V(0.95, 0.95));
  const auto result = planner.solve(problem, Budget::of_seconds(1.0), /*seed=*/7);
  std::printf("rrt-connect: %s, %zu waypoints, length %.3f, %llu iterations, %llu states, %llu checks, %.3f ms\n",
              std::string(to_string(result.status)).c_str(), result.path.size(), result.cost,
              static_cast<unsigned long long>(result.stats.iterations),
              static_cast<unsigned long long>(result.stats.states),
              static_cast<unsigned long long>(result.stats.checks), result.stats.total_ns * 1e-6);
  if (!result.ok()) return 1;

  // 2. shortcut
  auto path = result.path;
  const auto simplified = simplify_path(space, checker, path, SimplifySettings{}, Budget::of_seconds(0.1), 7);
  std::printf("shortcut:    length %.3f -> %.3f, %zu waypoints (%llu shortcuts, %llu removed)\n",
              simplified.length_before, simplified.length_after, path.size(),
              static_cast<unsigned long long>(simplified.shortcuts), static_cast<unsigned long long>(simplified.removed));

  // 3. time-parameterise (limits per joint), sampled every 4 ms
  TimeParameterizationSettings ts;
  ts.period = 0.004;
  ts.max_deviation = 0.01;
  const auto traj = time_parameterize(path, V(1.0, 1.0), V(4.0, 4.0), ts);
  const std::size_t bad = first_invalid_sample(checker, traj);  // blends cut corners: re-check
  std::printf("trajectory:  %s, %zu samples, %.3f s (time-optimal %.3f s), max joint step %.4f, corner deviation "
              "<= %.4f, %s\n",
              std::string(to_string(traj.status)).c_str(), traj.size(), traj.duration, traj.optimal_duration,
              traj.max_joint_step, traj.max_deviation, bad == traj.size() ? "collision-free" : "IN COLLISION");
  for (std::size_t j = 0; j < traj.size(); j += traj.size() / 5 + 1)
    std::printf("  t=%.3f  q=(%.3f, %.3f)  qd=(%.3f, %.3f)\n", static_cast<double>(j) * traj.period,
                traj.positions[j].x(), traj.positions[j].y(), traj.velocities[j].x(), traj.velocities[j].y());
  return bad == traj.size() ? 0 : 1;
}
