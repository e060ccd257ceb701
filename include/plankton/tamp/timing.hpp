// SPDX-License-Identifier: MIT
/// @file tamp/timing.hpp
/// Execution-grade timing of a refined build: the joint paths of every phase (transit, approach, lift, transfer,
/// put-down, retreat, home) become one whole-robot trajectory at the robot's fixed control period, under its
/// velocity and acceleration limits, with the robot at rest only where it must be.
///
/// Phases of one arm group follow each other without stopping as long as nothing changes but the path: the same
/// group moving, the same jaw gap, the same held plank and the same obstacles. Such a run of phases (a *move*) is
/// one TOPP-RA problem (`motion::time_parameterize`: Kunz-Stilman blends at the corners, Pham & Pham 2018
/// reachability analysis), so the velocity is continuous across waypoints and phase boundaries and the move ends
/// at rest. A move ends where the robot must rest: grasp and release (the jaws close or open with the arm
/// still), a jaw-gap change, and a change of the moving group (YuMi: the other arm waits tucked).
///
/// Corner blends leave the planned polyline, so every sample on a blend (and every chord between samples of
/// different pieces) is re-checked with the planner's own checker of that move (`first_invalid_sample` with
/// `blends_only`): a blend in collision is made four times smaller, down to none (the polyline itself, checked by
/// the planner). Free-space corners blend by up to `TimingSettings::free_deviation`; corners on straight-line
/// moves (and where they meet free motions) by `line_deviation` only, and the TCP of every sample of a straight
/// line is checked to stay within `line_tolerance` of the line's segment.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <plankton/collision/geometry.hpp>
#include <plankton/core/assert.hpp>
#include <plankton/core/pose.hpp>
#include <plankton/motion/time_parameterization.hpp>
#include <plankton/tamp/failures.hpp>
#include <plankton/tamp/refine.hpp>
#include <plankton/tamp/robots.hpp>
#include <plankton/tamp/scene.hpp>
#include <plankton/tamp/trajectory.hpp>

namespace plankton::tamp {

/// A plank held by the moving group during a move.
struct HeldPlank {
  std::string id;                      ///< plank name
  collision::Geometry geometry;        ///< its checked geometry on straight-line moves (it touches its supports)
  collision::Geometry free_geometry;   ///< its checked geometry in free space (`carried_plank_geometry`)
  Pose tcp_T_object = Pose::Identity();  ///< plank pose in the TCP frame
};

namespace detail {

/// A checker over whole-robot states of one group's checker: the group's joints are read out of the whole
/// configuration (the other joints are those the group's planning model assumes).
template <class M>
struct GroupStateChecker {
  collision::RobotChecker<M>& checker;  ///< the group's checker (world, held plank attached)
  const ArmGroup<M>& group;             ///< which joints
  [[nodiscard]] typename M::Config config(const Eigen::VectorXd& w) const {
    typename M::Config c(static_cast<Eigen::Index>(group.whole_index.size()));
    for (std::size_t k = 0; k < group.whole_index.size(); ++k) c[static_cast<Eigen::Index>(k)] = w[group.whole_index[k]];
    return c;
  }
  [[nodiscard]] bool is_valid(const Eigen::VectorXd& w) { return checker.is_valid(config(w)); }
  [[nodiscard]] bool is_motion_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return checker.is_motion_valid(config(a), config(b));
  }
};

/// Distance of point p from the segment [a, b].
[[nodiscard]] inline double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) noexcept {
  const Vec3 d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

}  // namespace detail

/// A run of phases of one group between two rests (see the file comment), in whole-robot waypoints.
struct Move {
  int group = -1;                                      ///< moving group (-1: only fingers move, the arms rest)
  std::vector<Eigen::VectorXd> waypoints;              ///< whole-robot waypoints
  std::vector<double> deviation;                       ///< per waypoint: corner blend allowed (rad)
  std::vector<std::pair<std::size_t, std::size_t>> lines;  ///< straight-line parts: first and last waypoint
  double gap = 0;                                      ///< jaw gap of the moving group
};

/// Assembles the trajectory of a build phase by phase (see the file comment). `world`, `held` and the jaw gaps
/// describe the state the next phase is checked in; the planner's checkers come from a `RefineWorld`.
template <class M>
class TrajectoryAssembler {
 public:
  using Config = typename M::Config;  ///< group configuration

  /// Assembler for `setup` starting at rest at `start` (whole robot); counts repairs into `counts` (optional).
  TrajectoryAssembler(const RobotSetup<M>& setup, const WorkScene& scene, const RefineSettings& rs,
                      const TimingSettings& ts, const Eigen::VectorXd& start, FailureCounts* counts = nullptr)
      : setup_(setup), world_(setup, scene, rs), ts_(ts), q_(start), counts_(counts) {
    check_timing(ts);
    out_.period = ts.control_period > 0 ? ts.control_period : setup.control_period;
    const double m = std::clamp(ts.limit_margin, 0.5, 1.0);
    vmax_ = setup.velocity * ts.speed_scale;
    amax_ = setup.acceleration * ts.accel_scale;
    vplan_ = vmax_ * m;
    aplan_ = amax_ * m;
    out_.start(start);
  }

  /// Velocity limits the trajectory keeps (the robot's, scaled).
  [[nodiscard]] const Eigen::VectorXd& velocity_limits() const noexcept { return vmax_; }
  /// Acceleration limits the trajectory keeps.
  [[nodiscard]] const Eigen::VectorXd& acceleration_limits() const noexcept { return amax_; }
  /// The obstacles from now on (ends the current move).
  void set_world(const std::vector<WorldItem>& items) {
    rest();
    world_.assign(items);
  }
  /// The plank held by the moving group from now on (ends the current move).
  void set_held(std::optional<HeldPlank> h) {
    rest();
    held_ = std::move(h);
  }
  /// Jaw gap of group `g`: at rest, the fingers move to it (nothing happens when they are there already).
  void set_gap(int g, double gap) {
    Eigen::VectorXd w = q_;
    for (int fi : setup_.groups[static_cast<std::size_t>(g)].finger_index) w[fi] = gap / 2;
    if ((w - q_).cwiseAbs().maxCoeff() <= 1e-12) return;
    rest();
    Move m;
    m.waypoints = {q_, w};
    m.deviation = {0.0, 0.0};
    append(m);
  }
  /// Jaw gap of group `g` now.
  [[nodiscard]] double gap(int g) const {
    const auto& f = setup_.groups[static_cast<std::size_t>(g)].finger_index;
    return f.empty() ? 0.0 : 2 * q_[f.front()];
  }
  /// Move group `g` along `path` (its first configuration is where the group is); `line`: a straight-line move.
  /// Continues the current move when the group and its gap are the same.
  void phase(int g, const std::vector<Config>& path, bool line) {
    if (path.size() < 2) return;
    if (!pending_.waypoints.empty() && pending_.group != g) rest();
    if (pending_.waypoints.empty()) {
      pending_.group = g;
      pending_.gap = gap(g);
      pending_.waypoints.push_back(q_);
      pending_.deviation.push_back(0.0);
    }
    const double dev = line ? ts_.line_deviation : ts_.free_deviation;
    const std::size_t first = pending_.waypoints.size() - 1;
    pending_.deviation.back() = std::min(pending_.deviation.size() > 1 ? pending_.deviation.back() : dev, dev);
    const auto& grp = setup_.groups[static_cast<std::size_t>(g)];
    PLANKTON_ASSERT((detail::GroupStateChecker<M>{world_.checker(g, pending_.gap), grp}.config(q_) - path.front()).cwiseAbs().maxCoeff() < 1e-9,
                    "a phase starts where the group is");
    for (std::size_t i = 1; i < path.size(); ++i) {
      Eigen::VectorXd w = q_;
      for (std::size_t k = 0; k < grp.whole_index.size(); ++k) w[grp.whole_index[k]] = path[i][static_cast<Eigen::Index>(k)];
      pending_.waypoints.push_back(w);
      pending_.deviation.push_back(dev);
      q_ = w;
    }
    if (line) pending_.lines.emplace_back(first, pending_.waypoints.size() - 1);
  }
  /// End the current move: the robot comes to rest.
  void rest() {
    if (pending_.waypoints.empty()) return;
    Move m = std::move(pending_);
    pending_ = Move{};
    append(m);
  }
  /// Trajectory time (s) of the last sample.
  [[nodiscard]] double time() const noexcept { return out_.duration(); }
  /// Whole-robot configuration at the end of what was added so far.
  [[nodiscard]] const Eigen::VectorXd& configuration() const noexcept { return q_; }
  /// The trajectory (ends the current move); moved out, so call it once, last.
  [[nodiscard]] Trajectory finish() {
    rest();
    return std::move(out_);
  }

 private:
  /// Time-parameterise a move, repairing blends until its samples are valid, and append it.
  void append(Move& m) {
    motion::TimeParameterizationSettings tp;
    tp.period = out_.period;
    tp.grid_step = ts_.grid_step;
    tp.max_joint_step = 0.0;  // the limits and the period bound the step (verify: <= 0.05)
    tp.corner_deviations = m.deviation;
    if (m.group >= 0) prefit_blends(m, tp.corner_deviations);
    motion::Trajectory<Eigen::VectorXd> tr;
    for (int attempt = 0;; ++attempt) {
      tr = motion::time_parameterize(m.waypoints, vplan_, aplan_, tp);
      if (m.group < 0) break;
      bool stuck = false;
      const auto bad = repair(m, tr, tp.corner_deviations, stuck);
      if (bad && counts_) counts_->add(*bad);
      if (!bad || stuck || attempt >= ts_.max_repairs) break;  // stuck: verify reports what is left
    }
    out_.append(std::move(tr));
    q_ = m.waypoints.back();
  }

  /// The checker for the part of move `m` around waypoint `i`: strictly inside a straight line the held plank
  /// is checked as the planner checked the line, elsewhere grown as in free space.
  collision::RobotChecker<M>& checker_at(const Move& m, std::size_t i) {
    bool in_line = false;
    for (const auto& [i0, i1] : m.lines) in_line = in_line || (i > i0 && i < i1);
    auto& c = world_.checker(m.group, m.gap);
    if (held_) c.attach(held_->id, in_line ? held_->geometry : held_->free_geometry, held_->tcp_T_object);
    return c;
  }

  /// Check each corner's blend on its own (its arc depends only on the corner and its neighbours) and make the
  /// blends in collision smaller before any timing: cheaper than timing the move again for each one.
  void prefit_blends(const Move& m, std::vector<double>& dev) {
    const auto& grp = setup_.groups[static_cast<std::size_t>(m.group)];
    for (std::size_t i = 1; i + 1 < m.waypoints.size(); ++i) {
      while (dev[i] > 0) {
        const auto arc = motion::corner_blend(m.waypoints[i - 1], m.waypoints[i], m.waypoints[i + 1], dev[i], 0.01);
        detail::GroupStateChecker<M> gc{checker_at(m, i), grp};
        bool ok = true;
        for (std::size_t k = 1; k < arc.size() && ok; ++k) ok = gc.is_motion_valid(arc[k - 1], arc[k]);
        if (ok) break;
        dev[i] = dev[i] > 1e-4 ? dev[i] / 4 : 0.0;
        if (counts_) counts_->add(FailureKind::blend_collision);
      }
    }
  }

  /// Check a timed move; on a problem make the blend responsible smaller and return the kind of problem (`stuck`:
  /// there is no blend left to make smaller).
  std::optional<FailureKind> repair(const Move& m, const motion::Trajectory<Eigen::VectorXd>& tr, std::vector<double>& dev,
                                    bool& stuck) {
    const auto& grp = setup_.groups[static_cast<std::size_t>(m.group)];
    // samples strictly inside a straight line are checked as the planner checked the line, the others (free
    // motions and the junctions) with the plank grown as in free space
    std::vector<char> in_line(tr.size(), 0);
    for (const auto& [i0, i1] : m.lines)
      for (std::size_t j = 0; j < tr.size(); ++j)
        if (tr.arc[j] > tr.waypoint_arc[i0] && tr.arc[j] < tr.waypoint_arc[i1]) in_line[j] = 1;
    std::vector<std::size_t> bad;  // invalid samples
    for (std::size_t b = 0; b < tr.size();) {
      std::size_t e = b + 1;
      while (e < tr.size() && in_line[e] == in_line[b]) ++e;
      const std::size_t begin = in_line[b] ? b + 1 : b, end = in_line[b] ? e : std::min(e + 1, tr.size());
      auto& c = world_.checker(m.group, m.gap);
      if (held_) c.attach(held_->id, in_line[b] ? held_->geometry : held_->free_geometry, held_->tcp_T_object);
      detail::GroupStateChecker<M> gc{c, grp};
      for (std::size_t j = motion::first_invalid_sample(gc, tr, true, begin, end); j < end;
           j = motion::first_invalid_sample(gc, tr, true, j + 1, end))
        bad.push_back(j);
      b = e;
    }
    if (!bad.empty()) {  // every blend next to an invalid sample gets smaller at once
      std::vector<std::size_t> corners;
      for (std::size_t j : bad)
        if (const std::size_t i = nearest_blend(tr.waypoint_arc, tr.arc[j], dev); i > 0) corners.push_back(i);
      std::sort(corners.begin(), corners.end());
      corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
      for (std::size_t i : corners) dev[i] = dev[i] > 1e-4 ? dev[i] / 4 : 0.0;
      stuck = corners.empty();
      return FailureKind::blend_collision;
    }
    auto& c = world_.checker(m.group, m.gap);
    detail::GroupStateChecker<M> gc{c, grp};
    for (const auto& [i0, i1] : m.lines) {
      const Vec3 a = grp.model.tcp(gc.config(m.waypoints[i0])).translation();
      const Vec3 b = grp.model.tcp(gc.config(m.waypoints[i1])).translation();
      const double s0 = tr.waypoint_arc[i0], s1 = tr.waypoint_arc[i1];
      bool off = false;
      for (std::size_t j = 0; j < tr.size() && !off; ++j)
        if (tr.arc[j] >= s0 && tr.arc[j] <= s1)
          off = detail::segment_distance(grp.model.tcp(gc.config(tr.positions[j])).translation(), a, b) > ts_.line_tolerance;
      if (!off) continue;
      bool shrunk = false;
      for (std::size_t i = i0; i <= i1; ++i)
        if (dev[i] > 0) {
          dev[i] = dev[i] > 1e-6 ? dev[i] / 4 : 0.0;
          shrunk = true;
        }
      if (shrunk) return FailureKind::line_deviation;
    }
    return std::nullopt;
  }

  /// The blended corner nearest to arc length `s` (0 when no corner blends).
  static std::size_t nearest_blend(const std::vector<double>& warc, double s, const std::vector<double>& dev) {
    std::size_t best = 0;
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i + 1 < dev.size(); ++i)
      if (dev[i] > 0 && std::abs(warc[i] - s) < d) {
        d = std::abs(warc[i] - s);
        best = i;
      }
    return best;
  }

  const RobotSetup<M>& setup_;
  RefineWorld<M> world_;
  TimingSettings ts_;
  Eigen::VectorXd q_;
  FailureCounts* counts_;
  Eigen::VectorXd vmax_, amax_, vplan_, aplan_;
  std::optional<HeldPlank> held_;
  Move pending_;
  Trajectory out_;
};

}  // namespace plankton::tamp
