// SPDX-License-Identifier: MIT
/// @file collision/detail/analytic.hpp
/// Exact closed-form distance between swept spheres (spheres and capsules): segment-segment closest points.
#pragma once

#include <algorithm>
#include <cmath>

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

}  // namespace plankton::collision::detail
