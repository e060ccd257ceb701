// SPDX-License-Identifier: MIT
/// @file tamp/trajectory.hpp
/// Timed whole-robot joint trajectories for `result.json`: rest-to-rest time scaling of a piecewise-linear
/// joint path, sampled at a fixed period so that no joint moves more than a given step between two points.
///
/// Time scaling (path-parameter form, Hollerbach 1984; Bobrow et al. 1985): the polyline q(u) is parameterised
/// by u with |dq_j/du| <= v_j (segment i takes d_i = max_j |dq_ij| / v_j units of u), and u(t) follows a
/// trapezoidal profile with peak rate s <= 1 and acceleration alpha = s * min_j(a_j / v_j). Joint velocities
/// qd_j = dq_j/du * u'(t) then stay within s * v_j and joint accelerations within segments within a_j. The
/// path starts and ends at rest; at interior waypoints the velocity direction changes (no blending), which the
/// position-controlled robots of plankton accept at these speeds. Every waypoint is a sample, so the samples'
/// piecewise-linear interpolation is exactly the collision-checked path.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace plankton::tamp {

/// One sample of a timed trajectory.
struct TrajectoryPoint {
  double t = 0;          ///< time since the start (s)
  Eigen::VectorXd q;     ///< joint positions (whole robot)
  Eigen::VectorXd qd;    ///< joint velocities
};

/// Settings of the time scaling.
struct TimingSettings {
  double speed_scale = 0.5;  ///< fraction of the URDF velocity limits used (0, 1]
  double period = 0.01;      ///< sampling period (s); shortened when a joint step would exceed max_step
  double max_step = 0.05;    ///< largest joint change between two samples (rad or m)
};

/// A timed trajectory (strictly increasing `t`).
struct Trajectory {
  std::vector<TrajectoryPoint> points;  ///< samples
  /// Time of the last sample (0 when empty).
  [[nodiscard]] double duration() const noexcept { return points.empty() ? 0.0 : points.back().t; }

  /// Start at rest at `q` (only when empty).
  void start(const Eigen::VectorXd& q) {
    if (points.empty()) points.push_back({0.0, q, Eigen::VectorXd::Zero(q.size())});
  }

  /// Append a rest-to-rest motion through the waypoints `path` (its first waypoint must equal the last sample).
  /// `vmax`, `amax`: per-joint limits. Returns the time at which the motion ends (at rest).
  double append(const std::vector<Eigen::VectorXd>& path, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                const TimingSettings& s = {}) {
    if (path.empty()) return duration();
    start(path.front());
    std::vector<double> d(path.size(), 0.0);  // cumulative u at each waypoint
    double alpha = std::numeric_limits<double>::infinity();
    double vtop = 0;
    for (Eigen::Index j = 0; j < vmax.size(); ++j) {
      alpha = std::min(alpha, amax[j] / vmax[j]);
      vtop = std::max(vtop, vmax[j]);
    }
    for (std::size_t i = 1; i < path.size(); ++i)
      d[i] = d[i - 1] + ((path[i] - path[i - 1]).cwiseAbs().array() / vmax.array()).maxCoeff();
    const double D = d.back();
    if (!(D > 1e-12)) return duration();
    const double rate = std::clamp(s.speed_scale, 1e-3, 1.0);
    const double acc = rate * alpha;
    // Trapezoid (or triangle) in u: accelerate at acc to rate, cruise, decelerate.
    double ta = rate / acc, peak = rate;
    if (D < rate * ta) {
      ta = std::sqrt(D / acc);
      peak = acc * ta;
    }
    const double tc = std::max(0.0, (D - peak * ta) / peak);
    const double T = 2 * ta + tc;
    const double dt = std::min(s.period, 0.9 * s.max_step / (peak * vtop));
    const double t0 = duration();
    auto profile = [&](double t, double& u, double& ud) {
      if (t <= ta) {
        u = 0.5 * acc * t * t;
        ud = acc * t;
      } else if (t <= ta + tc) {
        u = 0.5 * acc * ta * ta + peak * (t - ta);
        ud = peak;
      } else {
        const double r = std::max(0.0, T - t);
        u = D - 0.5 * acc * r * r;
        ud = acc * r;
      }
    };
    // u(t)^-1: the time at which the profile reaches u (interior waypoints become samples, so that linear
    // interpolation between samples is exactly the checked polyline: no corner is cut)
    auto time_of = [&](double u) {
      const double ua = 0.5 * acc * ta * ta;
      if (u <= ua) return std::sqrt(2 * u / acc);
      if (u <= ua + peak * tc) return ta + (u - ua) / peak;
      return T - std::sqrt(std::max(0.0, 2 * (D - u) / acc));
    };
    std::size_t seg = 1;
    auto sample = [&](double t, std::size_t waypoint) {  // waypoint: index of the waypoint at t, or 0
      double u = 0, ud = 0;
      profile(t, u, ud);
      if (waypoint == path.size() - 1) {
        u = D;
        ud = 0;
      } else if (waypoint > 0) {
        u = d[waypoint];
      }
      while (seg + 1 < path.size() && u > d[seg]) ++seg;
      const double len = d[seg] - d[seg - 1];
      const double f = len > 0 ? std::clamp((u - d[seg - 1]) / len, 0.0, 1.0) : 1.0;
      Eigen::VectorXd q = waypoint > 0 ? path[waypoint] : Eigen::VectorXd(path[seg - 1] + f * (path[seg] - path[seg - 1]));
      Eigen::VectorXd qd = len > 0 ? Eigen::VectorXd((path[seg] - path[seg - 1]) / len * ud)
                                   : Eigen::VectorXd::Zero(q.size());
      points.push_back({t0 + t, std::move(q), std::move(qd)});
    };
    const auto n = static_cast<long>(std::ceil(T / dt - 1e-9));
    std::size_t next_wp = 1;
    constexpr double merge = 1e-9;  // a uniform sample this close to a waypoint's time is the waypoint
    for (long k = 1; k <= n; ++k) {
      const double t = k == n ? T : static_cast<double>(k) * T / static_cast<double>(n);
      double last_t = points.back().t - t0;
      for (; next_wp + 1 < path.size(); ++next_wp) {  // interior waypoints up to t
        if (d[next_wp] <= d[next_wp - 1]) continue;    // repeated waypoint: nothing to add
        const double tw = time_of(d[next_wp]);
        if (tw > t + merge) break;
        if (tw > last_t + merge && tw < t - merge) {
          sample(tw, next_wp);
          last_t = tw;
        } else if (tw >= t - merge) {
          break;  // coincides with the uniform sample: handled below
        }
      }
      std::size_t wp = k == n ? path.size() - 1 : 0;
      if (wp == 0 && next_wp + 1 < path.size() && std::abs(time_of(d[next_wp]) - t) <= merge) wp = next_wp++;
      sample(t, wp);
    }
    return duration();
  }
};

}  // namespace plankton::tamp
