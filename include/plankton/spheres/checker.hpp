// SPDX-License-Identifier: MIT
/// @file spheres/checker.hpp
/// `SphereChecker<N, Exact>`: the vectorized validity checker and raked motion validator over a `SphereRobot` and
/// an `Environment`. It models `motion::MotionValidator` and `motion::CountingChecker` (structurally: this module
/// does not include motion/).
///
/// - `is_valid(q)`: limits, then the sphere scan of one configuration (lane type `F1`).
/// - `is_motion_valid(a, b)`: the segment is cut into n = ceil(|b - a| / resolution) steps (L-infinity or L2 norm,
///   `CheckerSettings::norm`); states 1..n (b included, a excluded: motion/checker.hpp's convention) are checked 8
///   at a time, *raked*: batch k holds the states n - (l B + k), l = 0..7, B = ceil(n / 8), so the first batch
///   already samples the whole edge at spacing B and later batches fill in (VAMP's rake, Thomason et al. 2024).
/// - Spheres are conservative (they contain every collision-mesh triangle, plus `RobotOptions::padding`): a state
///   they call free is free for the meshes. A sphere hit is final unless an `Exact` checker is given: then it is
///   the broadphase and `Exact::is_valid(q)` decides every state the spheres reject (the hook for contact-accurate
///   TAMP checks: grasps, put-downs, the held plank).
/// @sa docs/spheres.md
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <plankton/core/error.hpp>
#include <plankton/spheres/detail/kernel.hpp>
#include <plankton/spheres/environment.hpp>
#include <plankton/spheres/lanes.hpp>
#include <plankton/spheres/model.hpp>

namespace plankton::spheres {

/// Norm that sets the number of states of a motion check.
enum class StepNorm : std::uint8_t {
  linf,  ///< max_i |b_i - a_i| (plankton's DiscreteMotionValidator)
  l2,    ///< Euclidean (OMPL's DiscreteMotionValidator on a real vector space)
};

/// Settings of a `SphereChecker`.
struct CheckerSettings {
  double resolution = 0.02;                 ///< longest step between checked states (rad or m, in `norm`)
  StepNorm norm = StepNorm::linf;           ///< norm of the step
  std::vector<std::pair<std::string, std::string>> allowed;  ///< (link, obstacle id) pairs never checked (ACM)
};

/// No exact fallback: sphere hits are final.
struct NoExact {
  static constexpr bool enabled = false;  ///< compile-time switch
  /// Never called.
  template <class S>
  bool is_valid(const S&) noexcept { return false; }
};

/// An exact checker a sphere hit falls back to.
template <class E, class State>
concept ExactChecker = requires(E& e, const State& q) { { e.is_valid(q) } -> std::same_as<bool>; };

/// Counters of a `SphereChecker`.
struct SphereCounters {
  std::uint64_t states = 0;         ///< configurations evaluated by the sphere scan (every lane of every batch)
  std::uint64_t motions = 0;        ///< is_motion_valid calls
  std::uint64_t rejections = 0;     ///< motions found invalid
  std::uint64_t batches = 0;        ///< 8-lane batches evaluated
  std::uint64_t exact_calls = 0;    ///< fallback evaluations
};

/// The vectorized checker (see file comment). `N`: configuration size (`Eigen::Dynamic` for runtime).
template <int N = Eigen::Dynamic, class Exact = NoExact>
class SphereChecker {
 public:
  using State = Eigen::Matrix<double, N, 1>;  ///< configuration

  /// Bind `robot` (copied) to `env`; unknown link or obstacle names in `settings.allowed` throw
  /// `plankton.spheres.unknown_link` / `.unknown_obstacle`, a non-positive resolution `.resolution`.
  SphereChecker(const SphereRobot& robot, Environment env, CheckerSettings settings = {}, Exact exact = {})
      : robot_(robot), env_(std::move(env)), settings_(std::move(settings)), exact_(std::move(exact)),
        ws1_(robot_), ws8_(robot_) {
    if (!(settings_.resolution > 0) || !std::isfinite(settings_.resolution))
      ::plankton::detail::throw_input_error("plankton.spheres.resolution", {"", 0, 0, "resolution"},
                                            "the motion-check resolution must be positive and finite");
    bind();
  }

  /// The robot model.
  [[nodiscard]] const SphereRobot& robot() const noexcept { return robot_; }
  /// The obstacles.
  [[nodiscard]] const Environment& environment() const noexcept { return env_; }
  /// The settings.
  [[nodiscard]] const CheckerSettings& settings() const noexcept { return settings_; }
  /// Counters since construction or `reset_counters()`.
  [[nodiscard]] const SphereCounters& counters() const noexcept { return counters_; }
  /// Configurations evaluated (motion::CountingChecker).
  [[nodiscard]] std::uint64_t checks() const noexcept { return counters_.states; }
  /// Zero the counters.
  void reset_counters() noexcept { counters_ = {}; }
  /// A link that never moves touches an obstacle: every configuration is invalid.
  [[nodiscard]] bool static_collision() const noexcept { return !static_hit_.empty(); }

  /// Within the limits and collision-free.
  [[nodiscard]] bool is_valid(const State& q) {
    if (!within_limits(q)) return false;
    ++counters_.states;
    if (!sphere_hit(q)) return true;
    return fallback(q);
  }

  /// Every state of a -> b except a (assumed valid) is valid; raked batches of 8 (file comment).
  [[nodiscard]] bool is_motion_valid(const State& a, const State& b) {
    ++counters_.motions;
    if (!within_limits(b)) return reject();
    const int d = static_cast<int>(a.size());
    const int n = steps(a, b);
    const int B = (n + batch_width - 1) / batch_width;
    alignas(32) float lanes[64][batch_width];
    Batch qv[64];
    for (int k = 0; k < B; ++k) {
      int idx[batch_width];
      int active = 0;
      for (int l = 0; l < batch_width; ++l) {
        const int i = n - (l * B + k);
        idx[l] = i >= 1 ? i : n;
        active += i >= 1 ? 1 : 0;
        const double t = static_cast<double>(idx[l]) / n;
        for (int j = 0; j < d; ++j) lanes[j][l] = static_cast<float>(idx[l] == n ? b(j) : a(j) + t * (b(j) - a(j)));
      }
      for (int j = 0; j < d; ++j) qv[j] = Batch::load(lanes[j]);
      counters_.states += static_cast<std::uint64_t>(active);
      ++counters_.batches;
      if (static_collision()) return reject();
      const std::uint32_t m = bits(detail::collide(robot_, env_.obstacles(), near_, qv, ws8_, true, nullptr));
      if (m == 0) continue;
      if constexpr (!Exact::enabled) {
        return reject();
      } else {
        for (int l = 0; l < batch_width; ++l) {
          if (!((m >> l) & 1u)) continue;
          const double t = static_cast<double>(idx[l]) / n;
          const State q = idx[l] == n ? State(b) : State(a + t * (b - a));
          if (!fallback(q)) return reject();
        }
      }
    }
    return true;
  }

  /// Bit l set when configuration `qs[l]` collides under the spheres (limits not checked, no fallback): the
  /// batch-of-8 entry point (e.g. for cost measurements).
  [[nodiscard]] std::uint32_t collision_mask(const std::array<State, batch_width>& qs) {
    alignas(32) float lanes[64][batch_width];
    Batch qv[64];
    const int d = static_cast<int>(qs[0].size());
    for (int l = 0; l < batch_width; ++l)
      for (int j = 0; j < d; ++j) lanes[j][l] = static_cast<float>(qs[static_cast<std::size_t>(l)](j));
    for (int j = 0; j < d; ++j) qv[j] = Batch::load(lanes[j]);
    counters_.states += batch_width;
    ++counters_.batches;
    if (static_collision()) return (1u << batch_width) - 1u;
    return bits(detail::collide(robot_, env_.obstacles(), near_, qv, ws8_, false, nullptr));
  }

  /// The first colliding pair under the spheres ("link vs obstacle", "link vs link"), empty when free.
  [[nodiscard]] std::string explain(const State& q) {
    if (!static_hit_.empty()) return static_hit_;
    detail::Hit h;
    F1 qv[64];
    for (int j = 0; j < q.size(); ++j) qv[j] = F1::all(static_cast<float>(q(j)));
    if (!detail::collide(robot_, env_.obstacles(), near_, qv, ws1_, true, &h)) return {};
    const std::string a(robot_.link_name(robot_.groups()[static_cast<std::size_t>(h.group)].link));
    if (h.other >= 0) return a + " vs " + std::string(robot_.link_name(robot_.groups()[static_cast<std::size_t>(h.other)].link));
    return a + " vs " + env_.obstacles()[static_cast<std::size_t>(h.obstacle)].id;
  }

  /// Number of states a motion check of a -> b evaluates at most (>= 1).
  [[nodiscard]] int steps(const State& a, const State& b) const noexcept {
    double m = 0;
    if (settings_.norm == StepNorm::linf) m = (b - a).cwiseAbs().maxCoeff();
    else m = (b - a).norm();
    return std::max(1, static_cast<int>(std::ceil(m / settings_.resolution)));
  }

 private:
  bool reject() noexcept {
    ++counters_.rejections;
    return false;
  }
  [[nodiscard]] bool within_limits(const State& q) const noexcept {
    if (q.size() != robot_.dof()) return false;
    for (int j = 0; j < q.size(); ++j) {
      const auto i = static_cast<std::size_t>(j);
      if (!(q(j) >= robot_.lower()[i] && q(j) <= robot_.upper()[i])) return false;
    }
    return true;
  }
  bool sphere_hit(const State& q) {
    if (static_collision()) return true;
    F1 qv[64];
    for (int j = 0; j < q.size(); ++j) qv[j] = F1::all(static_cast<float>(q(j)));
    return detail::collide(robot_, env_.obstacles(), near_, qv, ws1_, true, nullptr);
  }
  bool fallback(const State& q) {
    if constexpr (!Exact::enabled) {
      (void)q;
      return false;
    } else {
      ++counters_.exact_calls;
      return exact_.is_valid(q);
    }
  }
  void bind();

  SphereRobot robot_;
  Environment env_;
  CheckerSettings settings_;
  Exact exact_;
  detail::Workspace<F1> ws1_;
  detail::Workspace<Batch> ws8_;
  std::vector<std::vector<int>> near_;  // per group: obstacles to test
  std::string static_hit_;
  SphereCounters counters_;
};

template <int N, class Exact>
void SphereChecker<N, Exact>::bind() {
  if (robot_.dof() > 64)
    ::plankton::detail::throw_input_error("plankton.spheres.dof", {"", 0, 0, "robot"}, "at most 64 configuration joints");
  const auto& groups = robot_.groups();
  const auto& obs = env_.obstacles();
  std::vector<std::pair<int, int>> off;  // (link, obstacle)
  for (const auto& [l, o] : settings_.allowed) {
    const int li = robot_.link_index(l);
    if (li < 0)
      ::plankton::detail::throw_input_error("plankton.spheres.unknown_link", {"", 0, 0, "allowed"},
                                            "robot '" + std::string(robot_.name()) + "' has no link '" + l + "'");
    bool found = false;
    for (std::size_t i = 0; i < obs.size(); ++i)
      if (obs[i].id == o) {
        off.emplace_back(li, static_cast<int>(i));
        found = true;
      }
    if (!found)
      ::plankton::detail::throw_input_error("plankton.spheres.unknown_obstacle", {"", 0, 0, "allowed"},
                                            "there is no obstacle '" + o + "'");
  }
  near_.assign(groups.size(), {});
  detail::Hit h;
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (std::size_t o = 0; o < obs.size(); ++o) {
      if (std::find(off.begin(), off.end(), std::pair<int, int>(groups[g].link, static_cast<int>(o))) != off.end()) continue;
      if (groups[g].moving) {
        near_[g].push_back(static_cast<int>(o));
        continue;
      }
      // a link that never moves: test it once here
      const auto& f = ws1_.frames[static_cast<std::size_t>(groups[g].frame)];
      for (int s = groups[g].first; s < groups[g].first + groups[g].count && static_hit_.empty(); ++s) {
        const auto& sp = robot_.fine()[static_cast<std::size_t>(s)];
        F1 x, y, z;
        detail::place(f, sp.data(), x, y, z);
        if (detail::touches(obs[o], x, y, z, F1::all(sp[3])))
          static_hit_ = std::string(robot_.link_name(groups[g].link)) + " vs " + obs[o].id;
      }
    }
  (void)h;
}

}  // namespace plankton::spheres
