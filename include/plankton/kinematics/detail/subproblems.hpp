// SPDX-License-Identifier: MIT
/// @file kinematics/detail/subproblems.hpp
/// Closed-form geometric subproblems of inverse kinematics (private to the IK solvers; not API).
///
/// Paden-Kahan subproblems 1-4 (B. Paden, "Kinematics and Control of Robot Manipulators", PhD thesis, UC
/// Berkeley, 1986; R. Murray, Z. Li, S. Sastry, "A Mathematical Introduction to Robotic Manipulation", 1994, §3.3),
/// in the vector form and naming of A. J. Elias and J. T. Wen, "IK-Geo: Unified Robot Inverse Kinematics Using
/// Subproblem Decomposition" (arXiv:2211.05737, 2022; Mechanism and Machine Theory, 2025). Every axis passes
/// through the origin and is a unit vector; `rot(k, t)` is the rotation about `k` by `t` (Rodrigues). Each solver
/// returns its candidate angles and whether they solve the equation exactly; when no exact solution exists it
/// returns the least-squares angle(s) flagged `exact = false` (as IK-Geo does), so a 1-D search can follow a
/// continuous error. `coupled_circles` is the two-rotation planar problem A u + b = C w (u, w unit 2-vectors),
/// written here for the YuMi shoulder (the 3R position step of `YumiIk`); it is the ellipse/circle intersection
/// behind IK-Geo's subproblems 5 and 6, a quartic solved as the roots of a degree-2 trigonometric polynomial.
/// All functions are noexcept and allocation-free.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/Geometry>

namespace plankton::kinematics::detail::sp {

using Vec3 = Eigen::Vector3d;

/// Rotation matrix about unit axis `k` by `t` (Rodrigues' formula).
[[nodiscard]] inline Eigen::Matrix3d rot(const Vec3& k, double t) noexcept {
  return Eigen::AngleAxisd(t, k).toRotationMatrix();
}

/// Up to `Cap` candidate angles (or angle pairs) of one subproblem.
template <class T, int Cap>
struct Solutions {
  std::array<T, Cap> v{};  ///< candidates, `n` of them
  int n = 0;               ///< number of candidates
  bool exact = true;       ///< false: the equation has no solution and `v` are least-squares approximations
  /// Append one candidate (ignored when full).
  void push(const T& x) noexcept {
    if (n < Cap) v[static_cast<std::size_t>(n++)] = x;
  }
};

/// Subproblem 1 result: one angle.
struct Angle {
  double theta = 0;   ///< the angle
  bool exact = true;  ///< false: no exact solution (|p| components differ, or p on the axis)
};

/// Subproblem 1 (Paden-Kahan): theta with rot(k, theta) p = q; otherwise the least-squares theta (p, q projected
/// onto the plane perpendicular to k aligned). Any theta solves it when p and q lie on the axis; 0 is returned.
[[nodiscard]] inline Angle sp1(const Vec3& p, const Vec3& q, const Vec3& k) noexcept {
  const Vec3 pp = p - k.dot(p) * k, qp = q - k.dot(q) * k;
  Angle a;
  a.theta = std::atan2(k.dot(pp.cross(qp)), pp.dot(qp));
  const double scale = std::max({1.0, p.norm(), q.norm()});
  a.exact = std::abs(k.dot(p) - k.dot(q)) <= 1e-9 * scale && std::abs(pp.norm() - qp.norm()) <= 1e-9 * scale;
  return a;
}

/// Subproblem 2 (Paden-Kahan): (theta1, theta2) with rot(k1, theta1) rot(k2, theta2) p = q, k1 not parallel to k2;
/// up to 2 solutions; no candidate when the axes are parallel, the least-squares pair when the circles miss.
[[nodiscard]] inline Solutions<std::array<double, 2>, 2> sp2(const Vec3& p, const Vec3& q, const Vec3& k1,
                                                             const Vec3& k2) noexcept {
  Solutions<std::array<double, 2>, 2> s;
  const double c = k1.dot(k2);
  const Vec3 n = k1.cross(k2);
  const double n2 = n.squaredNorm();
  if (n2 < 1e-14) {
    s.exact = false;
    return s;
  }
  // z = rot(k2, t2) p = rot(k1, -t1) q = alpha k1 + beta k2 + gamma (k1 x k2): z.k1 = k1.q, z.k2 = k2.p, |z| = |p|.
  const double alpha = (k1.dot(q) - c * k2.dot(p)) / (1 - c * c);
  const double beta = (k2.dot(p) - c * k1.dot(q)) / (1 - c * c);
  const double g2 = (p.squaredNorm() - alpha * alpha - beta * beta - 2 * alpha * beta * c) / n2;
  const bool ok = g2 >= 0;
  s.exact = ok && std::abs(p.norm() - q.norm()) <= 1e-9 * std::max(1.0, p.norm());
  const double g = ok ? std::sqrt(g2) : 0.0;
  for (int sign = 0; sign < (ok && g > 0 ? 2 : 1); ++sign) {
    const Vec3 z = alpha * k1 + beta * k2 + (sign == 0 ? g : -g) * n;
    s.push({sp1(z, q, k1).theta, sp1(p, z, k2).theta});
  }
  return s;
}

/// Subproblem 3 (Paden-Kahan): theta with |rot(k, theta) p - q| = d (d >= 0); up to 2 solutions, else the
/// least-squares angle (the one minimising ||rot p - q| - d|).
[[nodiscard]] inline Solutions<double, 2> sp3(const Vec3& p, const Vec3& q, const Vec3& k, double d) noexcept {
  Solutions<double, 2> s;
  const Vec3 pp = p - k.dot(p) * k, qp = q - k.dot(q) * k;
  const double dz = k.dot(p - q);
  const double d2 = d * d - dz * dz;  // squared distance left for the plane perpendicular to k
  const double a = pp.norm(), b = qp.norm();
  const double t0 = std::atan2(k.dot(pp.cross(qp)), pp.dot(qp));  // angle that aligns p' with q'
  if (a * b < 1e-14) {  // p or q on the axis: the distance does not depend on theta
    s.exact = std::abs(a * a + b * b - d2) <= 1e-9;
    s.push(t0);
    return s;
  }
  const double cphi = (a * a + b * b - d2) / (2 * a * b);  // cos of the angle between rot(theta) p' and q'
  if (cphi > 1 || cphi < -1) {
    s.exact = false;
    s.push(cphi > 1 ? t0 : t0 + std::numbers::pi);
    return s;
  }
  const double phi = std::acos(cphi);
  s.push(t0 + phi);
  if (phi > 0) s.push(t0 - phi);
  return s;
}

/// Subproblem 4 (Paden-Kahan): theta with h . rot(k, theta) p = d; up to 2 solutions, else the least-squares one.
[[nodiscard]] inline Solutions<double, 2> sp4(const Vec3& h, const Vec3& p, const Vec3& k, double d) noexcept {
  Solutions<double, 2> s;
  // h . rot p = (k.p)(h.k) + cos(theta) h.p_perp + sin(theta) h.(k x p)
  const Vec3 pp = p - k.dot(p) * k;
  const double A = h.dot(pp), B = h.dot(k.cross(p)), rhs = d - k.dot(p) * h.dot(k);
  const double r = std::hypot(A, B);
  if (r < 1e-14) {  // the left side does not depend on theta
    s.exact = std::abs(rhs) <= 1e-12;
    s.push(0.0);
    return s;
  }
  const double t0 = std::atan2(B, A), c = rhs / r;
  if (c > 1 || c < -1) {
    s.exact = false;
    s.push(c > 1 ? t0 : t0 + std::numbers::pi);
    return s;
  }
  const double phi = std::acos(c);
  s.push(t0 + phi);
  if (phi > 0) s.push(t0 - phi);
  return s;
}

/// Roots in (-pi, pi] of f(t) = a0 + a1 cos t + b1 sin t + a2 cos 2t + b2 sin 2t (at most 4; the half-angle
/// substitution makes it a quartic). Found by bracketing on a 64-point grid: sign changes of f are refined by
/// safeguarded Newton/bisection; in an interval where f keeps its sign but f' changes sign, the extremum is
/// located first, and splits the interval into two brackets when f changes sign there (two close roots) or is a
/// (near-)double root itself. Roots are missed only where f' changes sign twice within one grid interval.
/// Every root returned has |f| <= 1e-10 max|coefficient|.
[[nodiscard]] inline Solutions<double, 4> trig2_roots(double a0, double a1, double b1, double a2, double b2) noexcept {
  Solutions<double, 4> s;
  const double scale = std::max({std::abs(a0), std::abs(a1), std::abs(b1), std::abs(a2), std::abs(b2)});
  if (!(scale > 0) || !std::isfinite(scale)) return s;
  // f and its derivatives from one cos/sin pair (double-angle formulas)
  auto f = [&](double t) {
    const double c = std::cos(t), sn = std::sin(t);
    return a0 + a1 * c + b1 * sn + a2 * (c * c - sn * sn) + b2 * (2 * sn * c);
  };
  auto f_df = [&](double t) {  // (f, f')
    const double c = std::cos(t), sn = std::sin(t), c2 = c * c - sn * sn, s2 = 2 * sn * c;
    return std::array<double, 2>{a0 + a1 * c + b1 * sn + a2 * c2 + b2 * s2, -a1 * sn + b1 * c - 2 * a2 * s2 + 2 * b2 * c2};
  };
  auto df_ddf = [&](double t) {  // (f', f'')
    const double c = std::cos(t), sn = std::sin(t), c2 = c * c - sn * sn, s2 = 2 * sn * c;
    return std::array<double, 2>{-a1 * sn + b1 * c - 2 * a2 * s2 + 2 * b2 * c2, -a1 * c - b1 * sn - 4 * a2 * c2 - 4 * b2 * s2};
  };
  constexpr int K = 64;
  constexpr double h = 2 * std::numbers::pi / K;
  // cos/sin of t and 2t on the grid t = i h, computed once (independent iterations: the loop below vectorises)
  struct Grid {
    std::array<double, K + 1> c, s, c2, s2;
  };
  static const Grid grid = [] {
    Grid g{};
    for (int i = 0; i <= K; ++i) {
      const auto k = static_cast<std::size_t>(i);
      g.c[k] = std::cos(i * h);
      g.s[k] = std::sin(i * h);
      g.c2[k] = std::cos(2 * i * h);
      g.s2[k] = std::sin(2 * i * h);
    }
    return g;
  }();
  std::array<double, K + 1> fv{}, dv{};
  for (std::size_t i = 0; i < K; ++i) {
    fv[i] = a0 + a1 * grid.c[i] + b1 * grid.s[i] + a2 * grid.c2[i] + b2 * grid.s2[i];
    dv[i] = -a1 * grid.s[i] + b1 * grid.c[i] - 2 * a2 * grid.s2[i] + 2 * b2 * grid.c2[i];
  }
  fv[K] = fv[0];  // the same point (t = 2 pi), bit-identical so no sign change is invented at the seam
  dv[K] = dv[0];
  const double tol = 1e-10 * scale;
  const double m2 = std::abs(a1) + std::abs(b1) + 4 * (std::abs(a2) + std::abs(b2));  // bound on |f''|
  auto add = [&](double t) {
    if (!(std::abs(f(t)) <= tol)) return;
    t = std::remainder(t, 2 * std::numbers::pi);
    for (int j = 0; j < s.n; ++j)
      if (std::abs(std::remainder(t - s.v[static_cast<std::size_t>(j)], 2 * std::numbers::pi)) < 1e-8) return;
    s.push(t);
  };
  // Root of g in [a, b] where g(a), g(b) differ in sign (safeguarded Newton/bisection; g_dg(x) = (g, g')).
  auto bracket = [&](auto&& g_dg, double a, double b, double ga, double gb) {
    double x = ga != gb ? a + (b - a) * ga / (ga - gb) : 0.5 * (a + b);
    for (int it = 0; it < 60; ++it) {
      const auto [gx, d] = g_dg(x);
      if (std::abs(gx) <= 1e-15 * scale) break;
      if ((gx > 0) == (ga > 0)) {
        a = x;
        ga = gx;
      } else {
        b = x;
      }
      double xn = d != 0 ? x - gx / d : 0.5 * (a + b);
      if (!(xn > a && xn < b)) xn = 0.5 * (a + b);
      if (std::abs(xn - x) < 1e-15 * std::max(1.0, std::abs(x))) {
        x = xn;
        break;
      }
      x = xn;
    }
    return x;
  };
  for (int i = 0; i < K; ++i) {
    const double a = i * h, b = a + h;
    const double fa = fv[static_cast<std::size_t>(i)], fb = fv[static_cast<std::size_t>(i + 1)];
    if (fa == 0) {
      add(a);
      continue;
    }
    if (fb != 0 && (fa > 0) != (fb > 0)) {
      add(bracket(f_df, a, b, fa, fb));
      continue;
    }
    const double da = dv[static_cast<std::size_t>(i)], db = dv[static_cast<std::size_t>(i + 1)];
    if ((da > 0) == (db > 0) || da == 0) continue;
    // |f - linear interpolant| <= h^2/8 max|f''| on the interval: far from zero at both ends, no root inside.
    if (std::min(std::abs(fa), std::abs(fb)) > h * h / 8 * m2) continue;
    // f keeps its sign at both ends but has an extremum inside: two close roots, a double root, or none.
    const double xm = bracket(df_ddf, a, b, da, db);
    const double fm = f(xm);
    if (std::abs(fm) <= tol) {
      add(xm);
    } else if ((fm > 0) != (fa > 0)) {
      add(bracket(f_df, a, xm, fa, fm));
      add(bracket(f_df, xm, b, fm, fb));
    }
  }
  return s;
}

/// Unit 2-vector (cos t, sin t).
[[nodiscard]] inline Eigen::Vector2d unit2(double t) noexcept { return {std::cos(t), std::sin(t)}; }

/// (tu, tw) with A u + b = C w, u = (cos tu, sin tu), w = (cos tw, sin tw): the intersection of the ellipse
/// A u + b (u on the unit circle) with the circle C w, as a quartic (up to 4 solutions). The better conditioned
/// of A and C is inverted; no candidate when both are singular.
[[nodiscard]] inline Solutions<std::array<double, 2>, 4> coupled_circles(const Eigen::Matrix2d& A,
                                                                         const Eigen::Vector2d& b,
                                                                         const Eigen::Matrix2d& C) noexcept {
  Solutions<std::array<double, 2>, 4> s;
  const double dA = std::abs(A.determinant()) / std::max(A.squaredNorm(), 1e-300);
  const double dC = std::abs(C.determinant()) / std::max(C.squaredNorm(), 1e-300);
  const bool swap = dA > dC;  // invert A instead: C w - b = A u
  const Eigen::Matrix2d& X = swap ? C : A;  // matrix of the variable we solve for first
  const Eigen::Matrix2d& Y = swap ? A : C;  // matrix we invert
  const Eigen::Vector2d bb = swap ? Eigen::Vector2d(-b) : b;
  if (std::max(dA, dC) < 1e-12) {
    s.exact = false;
    return s;
  }
  const Eigen::Matrix2d Yi = Y.inverse();
  // |Yi (X x + bb)|^2 = 1  ->  x^T Q x + 2 r^T x + (s0 - 1) = 0 on the unit circle.
  const Eigen::Matrix2d G = Yi.transpose() * Yi;
  const Eigen::Matrix2d Q = X.transpose() * G * X;
  const Eigen::Vector2d r = X.transpose() * G * bb;
  const double s0 = bb.dot(G * bb) - 1.0;
  const auto roots = trig2_roots((Q(0, 0) + Q(1, 1)) / 2 + s0, 2 * r[0], 2 * r[1], (Q(0, 0) - Q(1, 1)) / 2,
                                 (Q(0, 1) + Q(1, 0)) / 2);
  for (int i = 0; i < roots.n; ++i) {
    const double tx = roots.v[static_cast<std::size_t>(i)];
    const Eigen::Vector2d y = Yi * (X * unit2(tx) + bb);
    const double ty = std::atan2(y[1], y[0]);
    s.push(swap ? std::array<double, 2>{ty, tx} : std::array<double, 2>{tx, ty});
  }
  s.exact = s.n > 0;
  return s;
}

}  // namespace plankton::kinematics::detail::sp
