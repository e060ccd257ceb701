// SPDX-License-Identifier: MIT
/// @file kinematics/yumi_ik.hpp
/// IK of one YuMi arm with `yumi_joint_7_*` (ABB axis 7, chain position 3) as the free joint.
///
/// YuMi has no closed form for any single free joint (KINEMATICS.md §1.4). With j7 locked, the 6R left over
/// (j1, j2, j3, j4, j5, j6) has j4 and j6 always intersecting; following the idea of Elias & Wen (IK-Geo,
/// arXiv:2211.05737, 2022/2025: `IK_4_6_intersecting`, a 1-D search over q5 with closed-form subproblems) this
/// solver searches q5 and solves the rest in closed form at each sample. The decomposition is derived here in
/// product-of-exponentials form (axes h_i through points o_i at q = 0, tool M = TCP(0), g = T* M^-1):
///  1. q5 fixed: the j6 axis line is known from the target (g maps it), and the j4 and j6 axes meet at a point c
///     whose place on the j4 axis (link frame) and on the j6 axis (base frame, P + t f) depend on q5 only.
///  2. c does not move with j4, so j1, j2, j3 (j7 locked) must place it: the j2-axis component and the norm of
///     the j2-relative vector give two equations that are linear in (cos, sin) of q1 and of q3, A u + b = C w,
///     an ellipse/circle intersection (a quartic, `detail::sp::coupled_circles`, up to 4 branches); then q2 by
///     subproblem 1.
///  3. The orientation gives j4 by subproblem 1 on the j6 axis; its solvability condition
///     e(q5) = h4 . (R5 h6) - h4 . (N h6) is the 1-D error function. Sign changes of e along the q5 grid (per
///     branch, matched by the nearest (q1, q3)) are refined by regula falsi, then j4 and j6 by subproblem 1.
///     Branches end/start in pairs at folds (two quartic roots merge); e is continuous through a fold, so a pair
///     with opposite signs has a root on the arc to the fold, located by bisection and refined the same way.
///  4. Newton polish: the locked-j7 Levenberg-Marquardt iteration (6 x 6, quadratic convergence) to |e| < 1e-11,
///     the 2 pi multiples of j4/j6 inside the limits, and FK verification by the solution sink.
/// What it does not do: roots where e touches zero without changing sign, and roots closer together than one
/// grid step of the same branch, are missed; near q5 = 0 (j4 and j6 collinear, c at infinity) samples with
/// sin(angle(j4, j6)) < 1e-3 are skipped. The unlocked LM iteration (`NumericIk`'s algorithm) is kept where it
/// was measured to help (docs/kinematics.md): as the first attempt from the seed in `ik_near` (median first-solution
/// time 53 -> 18 us), from a cell's nearest root just outside the limits, and as random restarts when every cell
/// failed. `YumiIkMethod::lm_sweep` selects the previous solver (j7 sweep + locked-6R LM) for comparison.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <plankton/kinematics/detail/subproblems.hpp>
#include <plankton/kinematics/fetch_ik.hpp>
#include <plankton/kinematics/ik.hpp>
#include <plankton/kinematics/yumi.hpp>

namespace plankton::kinematics {

/// How `YumiIk` solves the 6R left at each j7 value.
enum class YumiIkMethod : std::uint8_t {
  subproblem,  ///< 1-D search over q5 + closed-form subproblems + Newton polish (default)
  lm_sweep,    ///< the previous solver: projected Levenberg-Marquardt on the locked 6R (for comparison)
};

/// Free-joint (j7) sweep IK for a `YumiArm` (kept by reference): subproblem decomposition per j7 value.
class YumiIk : public IkSolverBase<YumiIk, YumiArm> {
 public:
  using IkSolverBase<YumiIk, YumiArm>::ik_all;  // (target, options); ik_near comes from the base too
  using Config = YumiArm::Config;  ///< 7 joints, chain order
  using Result = IkResult<7>;      ///< result type
  static constexpr int free_index = 2;                     ///< chain position of yumi_joint_7_*
  static constexpr double default_resolution = 0.1;        ///< j7 sweep step (rad)
  static constexpr int restarts_per_cell = 2;              ///< random restarts per j7 value (`lm_sweep` only)
  static constexpr int default_search_samples = 32;        ///< q5 grid of the 1-D search per j7 value

  /// Solver for `robot`; reads the joint axes at q = 0 from the Jacobian (product-of-exponentials form).
  explicit YumiIk(const YumiArm& robot, YumiIkMethod method = YumiIkMethod::subproblem) noexcept
      : r_(robot), method_(method) {
    YumiArm::Jacobian J;
    r_.tcp_and_jacobian(Config::Zero(), M_, J);
    const Vec3 p = M_.translation();
    for (int i = 0; i < 7; ++i) {
      // Column i = [v; h], v = h x (p - o): h x v = -(p - o) off-axis part, so p + h x v lies on the axis.
      const Vec3 hv = J.col(i).tail<3>(), v = J.col(i).head<3>();
      h_[static_cast<std::size_t>(i)] = hv.normalized();
      o_[static_cast<std::size_t>(i)] = p + hv.normalized().cross(v);
    }
    const Vec3 hf = h_[6];
    perp_f_ = (std::abs(hf.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(hf).normalized();
  }

  /// Number of q5 samples of the 1-D search per j7 value (>= 2).
  void set_search_samples(int n) noexcept { samples_ = std::max(2, n); }
  /// Unlocked LM random restarts `ik_near` runs after the seed attempt and before the first search cell.
  void set_restarts_before_search(int n) noexcept { restarts_first_ = std::max(0, n); }
  /// The method in use.
  [[nodiscard]] YumiIkMethod method() const noexcept { return method_; }

  /// A root of the search whose joints fall just outside the limits (clamped), and by how much (rad).
  struct NearMiss {
    Config q = Config::Zero();                                   ///< the clamped configuration
    double excess = std::numeric_limits<double>::infinity();     ///< worst limit violation before clamping
  };
  static constexpr double max_near_miss = 0.3;  ///< near misses farther outside the limits are not kept (rad)

  /// All solutions at j7 = `v` found by the 1-D search, offered to `sink` (verified there). Returns the number
  /// of candidates offered. Stops early when the sink is full. Roots outside the limits update `near`.
  template <class Sink>
  int solve_cell(const Pose& target, double v, Sink& sink, IkStats& stats, NearMiss* near = nullptr) const noexcept {
    Cell cell = make_cell(target, v);
    // The q5 grid reaches one step past each limit, so roots just inside a limit are still bracketed.
    const double step5 = (r_.upper()[5] - r_.lower()[5]) / (samples_ - 1);
    const double lo = r_.lower()[5] - step5, hi = r_.upper()[5] + step5;
    std::array<Branch, 4> prev{}, cur{};
    int np = 0, offered = 0;
    double qe_prev = 0;
    for (int k = 0; k < samples_ + 2; ++k) {
      const double qe = lo + (hi - lo) * k / (samples_ + 1);
      const int nc = branches(cell, qe, cur);
      std::array<bool, 4> matched{};
      std::array<int, 4> ended{};
      int ne = 0;
      for (int i = 0; i < np; ++i) {
        const Branch& a = prev[static_cast<std::size_t>(i)];
        const int j = nearest(a, cur, nc);
        if (j < 0) {
          ended[static_cast<std::size_t>(ne++)] = i;
          continue;
        }
        matched[static_cast<std::size_t>(j)] = true;
        const Branch& b = cur[static_cast<std::size_t>(j)];
        if ((a.e > 0) == (b.e > 0)) continue;
        offered += refine_and_offer(target, cell, qe_prev, a, qe, b, sink, stats, near);
        if (sink.full()) return offered;
      }
      // Branches that end (or start) inside this interval: roots on the arc up to the fold.
      std::array<int, 4> started{};
      int ns = 0;
      for (int j = 0; j < nc; ++j)
        if (!matched[static_cast<std::size_t>(j)] && k > 0) started[static_cast<std::size_t>(ns++)] = j;
      offered += fold_pairs(target, cell, qe_prev, qe, prev, ended, ne, sink, stats, near);
      offered += fold_pairs(target, cell, qe, qe_prev, cur, started, ns, sink, stats, near);
      if (sink.full()) return offered;
      prev = cur;
      np = nc;
      qe_prev = qe;
    }
    return offered;
  }

  /// Solutions over the j7 sweep (or at `o.free_value`), nearest to `seed` first, within the budget.
  [[nodiscard]] Result ik_all(const Pose& target, const Config& seed, const IkOptions& o = {}) const noexcept {
    Result res;
    BudgetClock clock = o.budget.start();
    if (!valid_target(target)) {
      res.status = Status::invalid_goal;
      return res;
    }
    detail::SolutionSink<YumiArm> sink(r_, target, seed, o, res);
    Rng rng(o.seed);
    bool exhausted = false;
    auto lm_restart = [&](bool from_seed) {
      Config q = from_seed ? seed : r_.random_config(rng);
      r_.clamp(q);
      ++res.stats.attempts;
      if (detail::lm_solve(r_, target, q, o.max_iterations, -1, res.stats)) sink.offer(q);
    };
    const bool sub = method_ == YumiIkMethod::subproblem;
    if (o.first_only && !o.free_value) {
      // First solution: the unlocked 7-DOF iteration from the seed (the nearest solution when the seed is close).
      lm_restart(true);
      for (int rr = 0; sub && rr < restarts_first_ && !sink.full(); ++rr) lm_restart(false);
      if (!sub) {
        // Previous solver: unlocked restarts only (measured: they succeed more often than locked ones).
        for (std::uint64_t attempt = 1; !sink.full(); ++attempt) {
          if (clock.expired_now() || attempt >= o.budget.iterations) {
            exhausted = true;
            break;
          }
          lm_restart(false);
        }
        sink.finish(exhausted);
        res.stats.seconds = clock.elapsed();
        return res;
      }
    }
    const double lo = r_.lower()[free_index], hi = r_.upper()[free_index];
    const double step = o.free_resolution > 0 ? o.free_resolution : default_resolution;
    const int n = o.free_value ? 1 : static_cast<int>(std::ceil((hi - lo) / step)) + 1;
    const double h = n > 1 ? (hi - lo) / (n - 1) : 0.0;
    const int c = n > 1 ? static_cast<int>(std::lround((std::clamp(seed[free_index], lo, hi) - lo) / h)) : 0;
    // Cells c, c+1, c-1, c+2, c-2, ...: the upward and downward walks each continue their own solutions (LM).
    // ik_near with the subproblem method visits the cells coarse to fine instead (van der Corput order from the
    // seed's cell), so the whole j7 range is covered early in the budget.
    const bool spread = sub && o.first_only && !o.free_value;
    std::vector<char> seen(spread ? static_cast<std::size_t>(n) : 0, 0);
    std::vector<Config> up_prev, down_prev, cur;
    for (int k = 0; k <= 2 * n && !sink.full(); ++k) {
      if (clock.expired_now()) {
        exhausted = true;
        break;
      }
      int idx = k == 0 ? c : (k % 2 == 1 ? c + (k + 1) / 2 : c - k / 2);
      if (spread) {
        idx = (c + static_cast<int>(van_der_corput(static_cast<unsigned>(k)) * n)) % n;
        for (int tries = 0; seen[static_cast<std::size_t>(idx)] && tries < n; ++tries) idx = (idx + 1) % n;
        if (seen[static_cast<std::size_t>(idx)]) break;
        seen[static_cast<std::size_t>(idx)] = 1;
      }
      if (idx < 0 || idx >= n) continue;
      if (res.stats.attempts >= o.budget.iterations) {
        exhausted = true;
        break;
      }
      const double v = o.free_value ? *o.free_value : lo + idx * h;
      if (sub) {
        ++res.stats.attempts;
        NearMiss near;
        const std::size_t before = res.solutions.size();
        solve_cell(target, v, sink, res.stats, &near);
        if (res.solutions.size() == before && near.excess < max_near_miss && !o.free_value) {
          // Roots just outside the limits: the unlocked projected LM from the clamped root (j7 may move).
          ++res.stats.attempts;
          if (detail::lm_solve(r_, target, near.q, o.max_iterations, -1, res.stats)) sink.offer(near.q);
        }
      } else {
        std::vector<Config>& prev = idx >= c ? up_prev : down_prev;
        cur.clear();
        auto attempt = [&](Config q) {
          q[free_index] = v;
          r_.clamp(q);
          ++res.stats.attempts;
          if (!detail::lm_solve(r_, target, q, o.max_iterations, free_index, res.stats)) return;
          sink.offer(q);
          for (const auto& x : cur)
            if ((x - q).cwiseAbs().maxCoeff() < o.distinct_tolerance) return;
          cur.push_back(q);
        };
        for (const auto& p : prev) attempt(p);
        if (!sink.full()) attempt(seed);
        for (int rr = 0; rr < restarts_per_cell && !sink.full(); ++rr) attempt(r_.random_config(rng));
        prev = cur;
        if (idx == c) down_prev = cur;
      }
      if (clock.expired_now()) {
        exhausted = true;
        break;
      }
    }
    // The sweep is exhausted without a solution: unlocked 7-DOF restarts for the rest of the budget (at most
    // `o.fallback_attempts`).
    for (std::uint64_t fb = 0; res.solutions.empty() && !exhausted && !o.free_value; ++fb) {
      if (clock.expired_now() || res.stats.attempts >= o.budget.iterations) {
        exhausted = true;
        break;
      }
      if (fb >= o.fallback_attempts) break;
      lm_restart(false);
    }
    sink.finish(exhausted);
    res.stats.seconds = clock.elapsed();
    return res;
  }
  /// The model.
  [[nodiscard]] const YumiArm& robot() const noexcept { return r_; }

 private:
  static constexpr double two_pi = 2 * std::numbers::pi;
  /// k-th point of the base-2 van der Corput sequence in [0, 1).
  static double van_der_corput(unsigned k) noexcept {
    double x = 0, b = 0.5;
    for (; k; k >>= 1, b *= 0.5)
      if (k & 1u) x += b;
    return x;
  }
  /// Per (target, j7) constants of the search.
  struct Cell {
    double v = 0;               // j7 value
    Eigen::Matrix3d Rg, RL;     // rotation of g = T* M^-1; rotation of the locked joint
    Vec3 P, f;                  // a point on the j6 axis and its direction (base frame)
    Vec3 k, hc;                 // o_L - o_B + R_L (o_C - o_L); R_L h_C
  };
  /// One branch of the 3R position step at one q5 sample.
  struct Branch {
    double q1 = 0, q2 = 0, q3 = 0, e = 0;  // shoulder angles and the orientation error function
  };

  [[nodiscard]] Cell make_cell(const Pose& target, double v) const noexcept {
    Cell c;
    c.v = v;
    const Pose g = target * M_.inverse();
    c.Rg = g.linear();
    c.P = g * o_[6];
    c.f = c.Rg * h_[6];
    c.RL = detail::sp::rot(h_[2], v);
    c.k = o_[2] - o_[1] + c.RL * (o_[3] - o_[2]);
    c.hc = c.RL * h_[3];
    return c;
  }

  /// Shoulder branches (q1, q2, q3) placing the j4/j6 intersection point for this q5, with e(q5) each.
  int branches(const Cell& cell, double qe, std::array<Branch, 4>& out) const noexcept {
    const Vec3 &hA = h_[0], &hB = h_[1], &hD = h_[4], &hE = h_[5], &hF = h_[6];
    const Vec3 &oA = o_[0], &oB = o_[1], &oC = o_[3], &oD = o_[4], &oE = o_[5], &oF = o_[6];
    const Eigen::Matrix3d RE = detail::sp::rot(hE, qe);
    // j6 axis rotated by q5 (link-4 coordinates at q = 0) against the j4 axis: intersection c0 = oD + s hD.
    const Vec3 pf = oE + RE * (oF - oE), fe = RE * hF;
    const double b = hD.dot(fe), den = 1 - b * b;
    if (den < 1e-6) return 0;  // j4 and j6 (nearly) collinear: c at infinity
    const Vec3 w0 = oD - pf;
    const double d0 = hD.dot(w0), e0 = fe.dot(w0);
    const double s = (b * e0 - d0) / den, t = (e0 - b * d0) / den;
    const Vec3 c0 = oD + s * hD, cb = cell.P + t * cell.f;
    // R_A^T d - eAB = R_B (k + R(hc, q3) p), d = cb - oA, eAB = oB - oA, p = R_L (c0 - oC).
    const Vec3 d = cb - oA, eab = oB - oA, p = cell.RL * (c0 - oC);
    const Vec3 dpar = hA.dot(d) * hA, dperp = d - dpar, hxd = hA.cross(d);
    const Vec3 ppar = cell.hc.dot(p) * cell.hc, pperp = p - ppar, hxp = cell.hc.cross(p);
    Eigen::Matrix2d A, C;
    Eigen::Vector2d bl, br;
    A << hB.dot(dperp), -hB.dot(hxd), -2 * eab.dot(dperp), 2 * eab.dot(hxd);
    bl << hB.dot(dpar) - hB.dot(eab), d.squaredNorm() + eab.squaredNorm() - 2 * eab.dot(dpar);
    C << hB.dot(pperp), hB.dot(hxp), 2 * cell.k.dot(pperp), 2 * cell.k.dot(hxp);
    br << hB.dot(cell.k) + hB.dot(ppar), cell.k.squaredNorm() + p.squaredNorm() + 2 * cell.k.dot(ppar);
    const auto sol = detail::sp::coupled_circles(A, bl - br, C);
    int n = 0;
    const Vec3 v6 = RE * hF;
    for (int i = 0; i < sol.n; ++i) {
      const double q1 = sol.v[static_cast<std::size_t>(i)][0], q3 = sol.v[static_cast<std::size_t>(i)][1];
      const Eigen::Matrix3d RA = detail::sp::rot(hA, q1), RC = detail::sp::rot(cell.hc, q3);
      const Vec3 x = RA.transpose() * d - eab, y = cell.k + RC * p;
      const double q2 = detail::sp::sp1(y, x, hB).theta;
      // R_0C = R_A R_B R_L R_C = R_A R_B R(hc, q3) R_L; N = R_0C^T R_g.
      const Eigen::Matrix3d R0C = RA * detail::sp::rot(hB, q2) * RC * cell.RL;
      const Vec3 nf = R0C.transpose() * (cell.Rg * hF);
      out[static_cast<std::size_t>(n++)] = Branch{q1, q2, q3, hD.dot(v6) - hD.dot(nf)};
    }
    return n;
  }

  /// Branches `idx` of `br` exist at q5 = `qe` but have no neighbour at `q_gone` (they end in pairs where two
  /// roots of the quartic merge). e is continuous through the fold, so for a member whose pair has the opposite
  /// sign of e, the fold is located by bisection (10 halvings, following the member) and a sign change between the
  /// sample and the fold is refined like any other bracket.
  template <class Sink>
  int fold_pairs(const Pose& target, const Cell& cell, double qe, double q_gone, const std::array<Branch, 4>& br,
                 const std::array<int, 4>& idx, int n, Sink& sink, IkStats& stats, NearMiss* near) const noexcept {
    int offered = 0;
    std::array<Branch, 4> tmp{};
    for (int a = 0; a < n && !sink.full(); ++a) {
      const Branch& x = br[static_cast<std::size_t>(idx[static_cast<std::size_t>(a)])];
      bool opposite = false;
      for (int b = 0; b < n; ++b)
        opposite = opposite || (b != a && (br[static_cast<std::size_t>(idx[static_cast<std::size_t>(b)])].e > 0) != (x.e > 0));
      if (!opposite) continue;
      double in = qe, out = q_gone;
      Branch ref = x;
      for (int it = 0; it < 10; ++it) {
        const double mid = 0.5 * (in + out);
        const int j = nearest(ref, tmp, branches(cell, mid, tmp));
        if (j >= 0) {
          in = mid;
          ref = tmp[static_cast<std::size_t>(j)];
        } else {
          out = mid;
        }
      }
      if ((ref.e > 0) != (x.e > 0)) offered += refine_and_offer(target, cell, qe, x, in, ref, sink, stats, near);
    }
    return offered;
  }

  /// Index of the branch of `cur` closest to `a` in (q1, q3), -1 if none is within 0.5 rad.
  static int nearest(const Branch& a, const std::array<Branch, 4>& cur, int nc) noexcept {
    int best = -1;
    double bd = 0.5;
    for (int j = 0; j < nc; ++j) {
      const Branch& b = cur[static_cast<std::size_t>(j)];
      const double dd = std::abs(std::remainder(a.q1 - b.q1, two_pi)) + std::abs(std::remainder(a.q3 - b.q3, two_pi));
      if (dd < bd) {
        bd = dd;
        best = j;
      }
    }
    return best;
  }

  /// Regula falsi (Illinois) on the bracket [(x0, a), (x1, b)], then j4, j6, the polish and the 2 pi variants.
  template <class Sink>
  int refine_and_offer(const Pose& target, const Cell& cell, double x0, Branch a, double x1, Branch b, Sink& sink,
                       IkStats& stats, NearMiss* near) const noexcept {
    std::array<Branch, 4> tmp{};
    double x = x1;
    Branch m = b;
    int side = 0;
    for (int it = 0; it < 8; ++it) {
      double fa = a.e, fb = b.e;
      if (side == -1) fa *= 0.5;
      if (side == 1) fb *= 0.5;
      x = (x0 * fb - x1 * fa) / (fb - fa);
      Branch guess = a;
      const double w = (x - x0) / (x1 - x0);
      guess.q1 = a.q1 + w * std::remainder(b.q1 - a.q1, two_pi);
      guess.q3 = a.q3 + w * std::remainder(b.q3 - a.q3, two_pi);
      const int j = nearest(guess, tmp, branches(cell, x, tmp));
      if (j < 0) break;
      m = tmp[static_cast<std::size_t>(j)];
      if (std::abs(m.e) < 1e-12) break;
      if ((m.e > 0) == (a.e > 0)) {
        x0 = x;
        a = m;
        side = 1;
      } else {
        x1 = x;
        b = m;
        side = -1;
      }
    }
    return complete_and_offer(target, cell, x, m, 10, sink, stats, near);
  }

  /// j4 and j6 for the shoulder branch `m` at q5 = `x` (subproblem 1 twice: j4 on the j6 axis, j6 on a vector
  /// perpendicular to it), then the locked-j7 Newton/LM polish (`iterations`) and the 2 pi variants.
  template <class Sink>
  int complete_and_offer(const Pose& target, const Cell& cell, double x, const Branch& m, int iterations, Sink& sink,
                         IkStats& stats, NearMiss* near) const noexcept {
    const Vec3 &hD = h_[4], &hE = h_[5], &hF = h_[6];
    const Eigen::Matrix3d RE = detail::sp::rot(hE, x);
    const Eigen::Matrix3d R0C = detail::sp::rot(h_[0], m.q1) * detail::sp::rot(h_[1], m.q2) *
                                detail::sp::rot(cell.hc, m.q3) * cell.RL;
    const Eigen::Matrix3d N = R0C.transpose() * cell.Rg;
    const double q4 = detail::sp::sp1(RE * hF, N * hF, hD).theta;
    const Eigen::Matrix3d RDE = detail::sp::rot(hD, q4) * RE;
    const double q6 = detail::sp::sp1(perp_f_, RDE.transpose() * N * perp_f_, hF).theta;
    Config q;
    q << m.q1, m.q2, cell.v, m.q3, q4, x, q6;
    const double excess = into_limits(q);
    if (excess > 1e-9) {  // outside the limits: remember the nearest miss (seed of an unlocked LM run)
      if (near && excess < near->excess && excess < max_near_miss) {
        near->q = q;
        near->excess = excess;
      }
      return 0;
    }
    detail::lm_solve(r_, target, q, iterations, free_index, stats);  // Newton polish (quadratic from here)
    return offer_periodic(q, sink);
  }


  /// Move every angle to the 2 pi multiple nearest its limits and clamp; returns how far the worst joint was
  /// outside its limits (0: `q` is a solution candidate, > 0: a near miss).
  double into_limits(Config& q) const noexcept {
    double excess = 0;
    for (int i = 0; i < 7; ++i) {
      const double lo = r_.lower()[i], hi = r_.upper()[i];
      double x = std::remainder(q[i], two_pi), best = x, out = std::numeric_limits<double>::infinity();
      for (double y = x - two_pi; y <= x + two_pi + 1e-12; y += two_pi) {
        const double d = y < lo ? lo - y : (y > hi ? y - hi : 0.0);
        if (d < out) {
          out = d;
          best = y;
        }
      }
      excess = std::max(excess, out);
      q[i] = std::clamp(best, lo, hi);
    }
    return excess;
  }

  /// Offer `q` and its 2 pi multiples inside the limits (j4 and j6 span more than 2 pi).
  template <class Sink>
  int offer_periodic(Config q, Sink& sink) const noexcept {
    int offered = 0;
    auto rec = [&](auto&& self, int i) -> void {
      if (i == 7) {
        ++offered;
        sink.offer(q);
        return;
      }
      const double base = q[i], lo = r_.lower()[i], hi = r_.upper()[i];
      double x = base;
      while (x - two_pi >= lo - 1e-12) x -= two_pi;
      for (; x <= hi + 1e-12 && !sink.full(); x += two_pi) {
        q[i] = std::clamp(x, lo, hi);
        self(self, i + 1);
      }
      q[i] = base;
    };
    rec(rec, 0);
    return offered;
  }

  const YumiArm& r_;
  YumiIkMethod method_ = YumiIkMethod::subproblem;
  int samples_ = default_search_samples;
  int restarts_first_ = 0;
  std::array<Vec3, 7> h_{}, o_{};  // joint axes and points on them at q = 0 (base frame), chain order
  Pose M_ = Pose::Identity();      // TCP at q = 0
  Vec3 perp_f_ = Vec3::UnitX();    // a unit vector perpendicular to the j6 axis at q = 0
};

/// The best IK solver plankton has for `robot`: analytic for Fetch.
[[nodiscard]] inline FetchIk make_ik(const Fetch& robot) { return FetchIk(robot); }
/// The best IK solver plankton has for `robot`: the j7 sweep + q5 subproblem search for a YuMi arm.
[[nodiscard]] inline YumiIk make_ik(const YumiArm& robot) noexcept { return YumiIk(robot); }
/// The best IK solver plankton has for `robot`: numeric for any other chain.
template <int N>
[[nodiscard]] NumericIk<SerialChain<N>> make_ik(const SerialChain<N>& robot) noexcept {
  return NumericIk<SerialChain<N>>(robot);
}

}  // namespace plankton::kinematics
