// SPDX-License-Identifier: MIT
/// @file collision/detail/analytic.hpp
/// Exact closed-form distance between swept spheres (spheres and capsules): segment-segment closest points.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <plankton/core/pose.hpp>

namespace plankton::collision::detail {

/// Squared distance between segments [p1, q1] and [p2, q2] (Ericson 2005, "Real-Time Collision Detection",
/// section 5.1.9, ClosestPtSegmentSegment). Degenerate segments (points) are handled.
[[nodiscard]] inline double segment_segment_dist2(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2,
                                                  Vec3* c1 = nullptr, Vec3* c2 = nullptr) noexcept {
  constexpr double eps = 1e-12;
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= eps && e <= eps) {
    s = t = 0;
  } else if (a <= eps) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= eps) {
      t = 0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  const Vec3 x1 = p1 + d1 * s, x2 = p2 + d2 * t;
  if (c1) *c1 = x1;
  if (c2) *c2 = x2;
  return (x1 - x2).squaredNorm();
}

/// Squared distance between segment [p0, p1] and the box [-h, h] (both in the box frame), exactly.
///
/// f(t) = dist^2(p0 + t (p1 - p0), box) is convex and piecewise quadratic in t; its pieces are separated by
/// the (at most six) parameters where the segment crosses a face plane. On each piece every axis is either
/// inside its slab (contributes 0) or beyond one face (contributes (p_i(t) -+ h_i)^2), so the piece's minimum
/// is found in closed form; the smallest piece minimum is the answer.
[[nodiscard]] inline double segment_box_dist2(const Vec3& p0, const Vec3& p1, const Vec3& h) noexcept {
  const Vec3 d = p1 - p0;
  double ts[8];
  int n = 0;
  ts[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (double face : {-h[i], h[i]}) {
      const double t = (face - p0[i]) / d[i];
      if (t > 0.0 && t < 1.0) ts[n++] = t;
    }
  }
  ts[n++] = 1.0;
  for (int i = 2; i < n - 1; ++i)  // insertion sort of the (at most six) interior breakpoints
    for (int j = i; j > 1 && ts[j - 1] > ts[j]; --j) std::swap(ts[j - 1], ts[j]);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k + 1 < n; ++k) {
    const double lo = ts[k], hi = ts[k + 1], mid = 0.5 * (lo + hi);
    double A = 0, B = 0, C = 0;
    for (int i = 0; i < 3; ++i) {
      const double x = p0[i] + d[i] * mid;
      double a;
      if (x > h[i]) a = p0[i] - h[i];
      else if (x < -h[i]) a = p0[i] + h[i];
      else continue;
      A += d[i] * d[i];
      B += 2 * a * d[i];
      C += a * a;
    }
    const double t = A > 0 ? std::clamp(-B / (2 * A), lo, hi) : lo;
    best = std::min(best, std::max(0.0, (A * t + B) * t + C));
    if (best == 0.0) break;
  }
  return best;
}

/// True if the oriented boxes (poses `A`, `B`, half extents `ha`, `hb`) overlap; touching counts. Separating-axis
/// test over the 15 candidate axes (Gottschalk, Lin & Manocha 1996, "OBBTree"; Ericson 2005, section 4.4.1,
/// TestOBBOBB, with the same epsilon on |R| against near-parallel edge pairs).
[[nodiscard]] inline bool obb_overlap(const Pose& A, const Vec3& ha, const Pose& B, const Vec3& hb) noexcept {
  constexpr double eps = 1e-12;
  const Eigen::Matrix3d R = A.linear().transpose() * B.linear();  // B's axes in A's frame
  const Vec3 t = A.linear().transpose() * (B.translation() - A.translation());
  const Eigen::Matrix3d AbsR = R.cwiseAbs().array() + eps;
  for (int i = 0; i < 3; ++i)  // A's face axes
    if (std::abs(t[i]) > ha[i] + hb.dot(AbsR.row(i))) return false;
  for (int j = 0; j < 3; ++j)  // B's face axes
    if (std::abs(t.dot(R.col(j))) > ha.dot(AbsR.col(j)) + hb[j]) return false;
  for (int i = 0; i < 3; ++i) {  // edge-edge axes A_i x B_j
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ha[i1] * AbsR(i2, j) + ha[i2] * AbsR(i1, j);
      const double rb = hb[j1] * AbsR(i, j2) + hb[j2] * AbsR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

}  // namespace plankton::collision::detail
