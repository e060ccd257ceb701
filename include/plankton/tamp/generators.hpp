// SPDX-License-Identifier: MIT
/// @file tamp/generators.hpp
/// The continuous action parameters of thesis 2.2 as lazy, seeded generators over a robot checker:
/// put-down poses (target plank pose = placement * structure pose, gripper pose G_R through the grasp),
/// collision-filtered IK solutions, and straight-line Cartesian moves between pre/post poses.
///
/// Collision filtering uses the refinement world: self, scene, placed planks and the held plank (attached
/// to the checker). Only collision-free configurations are generated; rejected ones are classified
/// (no IK at all vs. IK in collision and with what) so refinement can report *why* a pose failed.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <plankton/collision/checker.hpp>
#include <plankton/motion/cartesian.hpp>
#include <plankton/core/pose.hpp>
#include <plankton/kinematics/ik.hpp>
#include <plankton/tamp/generator.hpp>
#include <plankton/tamp/grasp.hpp>
#include <plankton/tamp/robots.hpp>

namespace plankton::tamp {

/// Target pose of a plank in the robot base frame: world_T_structure * structure_T_plank.
[[nodiscard]] inline Pose put_down_pose(const Pose& world_T_structure, const Pose& structure_T_plank) noexcept {
  return world_T_structure * structure_T_plank;
}

/// Why IK candidates of a pose were rejected (for error-guided replanning).
struct IkRejections {
  std::size_t unreachable = 0;                 ///< poses without any IK solution
  std::size_t in_collision = 0;                ///< IK solutions rejected by the collision check
  std::map<std::string, std::size_t> blockers; ///< world object / link named by each rejected solution
  std::map<std::string, std::size_t> pairs;    ///< the colliding pair of each rejected solution ("a vs b")
  /// The `k` most frequent colliding pairs, "a vs b (n)".
  [[nodiscard]] std::string top_pairs(std::size_t k = 3) const {
    std::vector<std::pair<std::size_t, std::string>> v;
    for (const auto& [p, n] : pairs) v.emplace_back(n, p);
    std::sort(v.rbegin(), v.rend());
    std::string out;
    for (std::size_t i = 0; i < v.size() && i < k; ++i) out += (i ? ", " : "") + v[i].second + " (" + std::to_string(v[i].first) + ")";
    return out;
  }
};

/// Collision-free IK solutions of `target` for the checker's robot, nearest to `seed` first, at most `limit`.
/// Rejections are added to `why`.
template <class M>
[[nodiscard]] std::vector<typename M::Config> valid_ik(collision::RobotChecker<M>& checker, const Pose& target,
                                                       const typename M::Config& seed, std::size_t limit,
                                                       const kinematics::IkOptions& o, IkRejections& why) {
  std::vector<typename M::Config> out;
  const auto r = solve_ik(checker.robot(), target, seed, o);
  if (r.solutions.empty()) {
    ++why.unreachable;
    return out;
  }
  for (const auto& q : r.solutions) {
    if (checker.is_valid(q)) {
      out.push_back(q);
      if (out.size() >= limit) break;
      continue;
    }
    ++why.in_collision;
    const auto rep = checker.explain(q);
    if (!rep.b.empty()) ++why.blockers[rep.b];
    ++why.pairs[rep.describe()];
  }
  return out;
}

/// A lazy generator of collision-free IK solutions of one pose (thesis 2.2: "only collision-free solutions
/// are generated"); solved on the first `next()`, then served nearest-to-seed first.
template <class M>
class IkGenerator {
 public:
  using value_type = typename M::Config;  ///< configuration
  /// Solutions of `target` for `checker` (kept by reference), seeded at `seed`.
  IkGenerator(collision::RobotChecker<M>& checker, Pose target, value_type seed, std::size_t limit,
              kinematics::IkOptions o, IkRejections* why = nullptr)
      : c_(&checker), target_(std::move(target)), seed_(std::move(seed)), limit_(limit), o_(std::move(o)), why_(why) {}
  /// Next solution or nullopt.
  std::optional<value_type> next() {
    if (!solved_) {
      IkRejections local;
      sols_ = valid_ik(*c_, target_, seed_, limit_, o_, why_ ? *why_ : local);
      solved_ = true;
    }
    if (pos_ >= sols_.size()) return std::nullopt;
    return sols_[pos_++];
  }

 private:
  collision::RobotChecker<M>* c_;
  Pose target_;
  value_type seed_;
  std::size_t limit_;
  kinematics::IkOptions o_;
  IkRejections* why_;
  std::vector<value_type> sols_;
  std::size_t pos_ = 0;
  bool solved_ = false;
};

/// Settings of a straight-line Cartesian move.
struct LineSettings {
  double step = 0.004;           ///< TCP translation per step (m)
  double angle_step = 0.05;      ///< TCP rotation per step (rad)
  double max_joint_jump = 0.1;   ///< largest joint change between two steps (rad); more = branch switch
};

/// Joint path that moves the TCP on the straight line (linear position, slerp orientation) from its pose at
/// `q0` to `goal`: `motion::cartesian_line` (damped least squares seeded from the previous step, so the arm stays
/// on its IK branch) with joint-continuity, limit and collision checks (motion check between steps). Empty when
/// the line is infeasible; `why` (optional) receives the reason.
template <class M>
[[nodiscard]] std::vector<typename M::Config> cartesian_line(collision::RobotChecker<M>& checker,
                                                             const typename M::Config& q0, const Pose& goal,
                                                             const LineSettings& s = {},
                                                             motion::CartesianFailure* why = nullptr) {
  motion::CartesianSettings cs;
  cs.max_translation_step = s.step;
  cs.max_rotation_step = s.angle_step;
  cs.max_joint_step = s.max_joint_jump;
  cs.position_tolerance = 1e-5;
  cs.orientation_tolerance = 1e-4;
  auto r = motion::cartesian_line(checker.robot(), checker, q0, goal, cs);
  if (why) *why = r.failure;
  if (!r.ok()) return {};
  return std::move(r.path);
}

}  // namespace plankton::tamp
