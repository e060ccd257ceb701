// SPDX-License-Identifier: MIT
/// @file kinematics/fetch_ik.hpp
/// Closed-form IK of Fetch with two free parameters: `shoulder_pan_joint` (as Fetch's IKFast plugin,
/// `GetFreeParameters() = {0}`) and the torso height.
///
/// For fixed torso t and pan q1 the remaining 6R has a spherical wrist (Pieper 1968), solved geometrically
/// (KINEMATICS.md §2.4): the wrist centre W = p - 0.30495 x_TCP; in the pan frame d = W - S gives the elbow from
/// |d| (law of cosines, two signs), then upperarm_roll from d_y and shoulder_lift from a planar rotation
/// (two branches), then the X-Y-X Euler angles of the spherical wrist (two branches): up to 8 solutions per
/// (t, q1), plus the 2 pi multiples of the continuous joints inside their planning range. The free parameters are
/// swept on a grid that starts at the seed and alternates outward (`IkOptions::free_resolution`,
/// `torso_samples`; for the first solution only, pan values coarse to fine with every torso value at each), or
/// fixed by `IkOptions::free_value` / `IkOptions::torso`.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <plankton/kinematics/fetch.hpp>
#include <plankton/kinematics/ik.hpp>

namespace plankton::kinematics {

/// Analytic Fetch IK (model kept by reference; it must outlive the solver).
class FetchIk : public IkSolverBase<FetchIk, Fetch> {
 public:
  using IkSolverBase<FetchIk, Fetch>::ik_all;  // (target, options); ik_near comes from the base too
  using Config = Fetch::Config;     ///< torso + 7 arm joints
  using Result = IkResult<8>;       ///< result type
  static constexpr double default_pan_resolution = 0.02;  ///< pan sweep step (rad)
  static constexpr int default_torso_samples = 9;         ///< torso values in a sweep

  /// Read the link geometry from `robot` (FK at the zero configuration).
  explicit FetchIk(const Fetch& robot) : r_(robot) {
    auto ws = r_.make_workspace();
    r_.fk(Config::Zero(), ws);
    auto pos = [&](const char* n) { return ws.link_pose(r_.link_index(n)).translation(); };
    pan0_ = pos("shoulder_pan_link");
    s_off_ = pos("shoulder_lift_link") - pan0_;
    upper_ = (pos("elbow_flex_link") - pos("shoulder_lift_link")).norm();
    fore_ = (pos("wrist_flex_link") - pos("elbow_flex_link")).norm();
    hand_ = (pos("gripper_link") - pos("wrist_flex_link")).norm();
  }

  /// All solutions at one (torso, pan) cell appended to `sink` (verified there); returns candidates produced.
  template <class Sink>
  int solve_cell(const Pose& target, double torso, double pan, Sink& sink) const noexcept {
    const Eigen::Matrix3d& R = target.linear();
    const Vec3 W = target.translation() - hand_ * R.col(0);
    const Vec3 P = pan0_ + Vec3(0, 0, torso);
    const double c1 = std::cos(pan), s1 = std::sin(pan);
    const Vec3 rel = W - P;
    const Vec3 w(c1 * rel.x() + s1 * rel.y(), -s1 * rel.x() + c1 * rel.y(), rel.z());
    const Vec3 d = w - s_off_;
    const double a = upper_, b = fore_;
    const double c4 = (d.squaredNorm() - a * a - b * b) / (2 * a * b);
    if (c4 < -1.0 || c4 > 1.0) return 0;
    int produced = 0;
    for (int es = 0; es < 2; ++es) {
      const double q4 = es == 0 ? std::acos(c4) : -std::acos(c4);
      const double vx = a + b * std::cos(q4), vz = -b * std::sin(q4);
      if (std::abs(vz) < 1e-12) continue;  // elbow stretched: upperarm_roll undetermined (singular set)
      const double s3 = -d.y() / vz;
      if (s3 < -1.0 || s3 > 1.0) continue;
      const double base3 = std::asin(s3);
      for (int rs = 0; rs < 2; ++rs) {
        const double q3 = rs == 0 ? base3 : std::numbers::pi - base3;
        const double A = vx, C = std::cos(q3) * vz;
        const double n = A * A + C * C;
        const double q2 = std::atan2((C * d.x() - A * d.z()) / n, (A * d.x() + C * d.z()) / n);
        const Eigen::Matrix3d R0 = (Eigen::AngleAxisd(pan, Vec3::UnitZ()) * Eigen::AngleAxisd(q2, Vec3::UnitY()) *
                                    Eigen::AngleAxisd(q3, Vec3::UnitX()) * Eigen::AngleAxisd(q4, Vec3::UnitY()))
                                       .toRotationMatrix();
        const Eigen::Matrix3d M = R0.transpose() * R;  // = Rx(q5) Ry(q6) Rx(q7)
        const double c6 = std::clamp(M(0, 0), -1.0, 1.0);
        for (int ws = 0; ws < 2; ++ws) {
          const double q6 = ws == 0 ? std::acos(c6) : -std::acos(c6);
          const double s6 = std::sin(q6);
          if (std::abs(s6) < 1e-12) continue;  // wrist_flex = 0: forearm/wrist roll coupled (singular set)
          const double q5 = std::atan2(M(1, 0) / s6, -M(2, 0) / s6);
          const double q7 = std::atan2(M(0, 1) / s6, M(0, 2) / s6);
          Config q;
          q << torso, pan, q2, q3, q4, q5, q6, q7;
          produced += expand_periodic(q, sink);
        }
      }
    }
    return produced;
  }

  /// Solutions over the free-parameter sweep (or at the fixed values of `o`), nearest to `seed` first.
  [[nodiscard]] Result ik_all(const Pose& target, const Config& seed, const IkOptions& o = {}) const noexcept {
    Result res;
    BudgetClock clock = o.budget.start();
    if (!valid_target(target)) {
      res.status = Status::invalid_goal;
      return res;
    }
    detail::SolutionSink<Fetch> sink(r_, target, seed, o, res);
    const double tlo = r_.lower()[0], thi = r_.upper()[0], plo = r_.lower()[1], phi = r_.upper()[1];
    const double pres = o.free_resolution > 0 ? o.free_resolution : default_pan_resolution;
    const int tn = o.torso ? 1 : (o.torso_samples > 0 ? o.torso_samples : default_torso_samples);
    const double tstep = tn > 1 ? (thi - tlo) / (tn - 1) : 0.0;
    const int pn = o.free_value ? 1 : static_cast<int>(std::ceil((phi - plo) / pres)) + 1;
    const double pstep = pn > 1 ? (phi - plo) / (pn - 1) : 0.0;
    // Grid indices nearest to the seed, then alternate outward (so the first solution is near the seed).
    const int t0 = tn > 1 ? static_cast<int>(std::lround((std::clamp(seed[0], tlo, thi) - tlo) / tstep)) : 0;
    const int p0 = pn > 1 ? static_cast<int>(std::lround((std::clamp(seed[1], plo, phi) - plo) / pstep)) : 0;
    bool exhausted = false;
    // One grid cell; false when the search should stop (sink full or budget exhausted).
    auto visit = [&](int tk, int pk) noexcept {
      ++res.stats.attempts;
      solve_cell(target, o.torso ? *o.torso : tlo + tk * tstep, o.free_value ? *o.free_value : plo + pk * pstep,
                 sink);
      if (sink.full()) return false;
      exhausted = clock.exhausted(res.stats.attempts);
      return !exhausted;
    };
    // The seed's own cell first: a seed that solves the target (or is close) yields the nearest solutions.
    if (!o.torso || !o.free_value) {
      ++res.stats.attempts;
      solve_cell(target, o.torso ? *o.torso : std::clamp(seed[0], tlo, thi),
                 o.free_value ? *o.free_value : std::clamp(seed[1], plo, phi), sink);
    }
    if (o.first_only && !o.torso && !o.free_value && pn > 1) {
      // First solution: pan values coarse to fine (van der Corput order from the seed's), every torso value
      // (outward from the seed's) at each, so a pose whose solutions lie far from the seed is found early.
      std::vector<char> seen(static_cast<std::size_t>(pn), 0);
      bool go = true;
      for (int k = 0; k < pn && go && !sink.full(); ++k) {
        int pk = (p0 + static_cast<int>(van_der_corput(static_cast<unsigned>(k)) * pn)) % pn;
        for (int tries = 0; seen[static_cast<std::size_t>(pk)] && tries < pn; ++tries) pk = (pk + 1) % pn;
        seen[static_cast<std::size_t>(pk)] = 1;
        Outward tw{t0, tn};
        int tk = 0;
        while (go && tw.next(tk)) go = visit(tk, pk);
      }
    } else {
      Outward tw{t0, tn};
      int tk = 0;
      bool go = !sink.full();
      while (go && tw.next(tk)) {
        Outward pw{p0, pn};
        int pk = 0;
        while (go && pw.next(pk)) go = visit(tk, pk);
      }
    }
    sink.finish(exhausted);
    res.stats.seconds = clock.elapsed();
    return res;
  }
  /// The model.
  [[nodiscard]] const Fetch& robot() const noexcept { return r_; }

 private:
  /// k-th point of the base-2 van der Corput sequence in [0, 1).
  static double van_der_corput(unsigned k) noexcept {
    double x = 0, b = 0.5;
    for (; k; k >>= 1, b *= 0.5)
      if (k & 1u) x += b;
    return x;
  }
  /// Indices c, c+1, c-1, c+2, c-2, ... restricted to [0, n).
  struct Outward {
    int c, n, step = 0;
    bool next(int& idx) noexcept {
      while (step <= 2 * n + 2) {
        const int k = step++;
        idx = k == 0 ? c : (k % 2 == 1 ? c + (k + 1) / 2 : c - k / 2);
        if (idx >= 0 && idx < n) return true;
      }
      return false;
    }
  };
  /// Offer `q` with every combination of 2 pi shifts of the continuous joints (indices 3, 5, 7) in range.
  template <class Sink>
  int expand_periodic(Config q, Sink& sink) const noexcept {
    static constexpr std::array<int, 3> idx{3, 5, 7};
    int produced = 0;
    auto rec = [&](auto&& self, int k) -> void {
      if (k == 3) {
        ++produced;
        sink.offer(q);
        return;
      }
      const int i = idx[static_cast<std::size_t>(k)];
      const double base = q[i];
      const double lo = r_.lower()[i], hi = r_.upper()[i];
      const double two_pi = 2 * std::numbers::pi;
      double m = std::fmod(base - lo, two_pi);
      if (m < 0) m += two_pi;
      if (m > two_pi - 1e-12) m -= two_pi;
      double v = lo + m;  // smallest representative >= lo (up to rounding)
      for (; v <= hi + 1e-12; v += two_pi) {
        q[i] = std::clamp(v, lo, hi);
        self(self, k + 1);
      }
      q[i] = base;
    };
    rec(rec, 0);
    return produced;
  }

  const Fetch& r_;
  Vec3 pan0_, s_off_;
  double upper_ = 0, fore_ = 0, hand_ = 0;
};

}  // namespace plankton::kinematics
