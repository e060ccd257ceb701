// SPDX-License-Identifier: MIT
/// @file tests/unit/motion/toy_worlds.hpp
/// Toy configuration-space worlds for the motion tests: axis-aligned boxes and balls as C-space obstacles.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include <plankton/motion/space.hpp>

namespace plankton::test {

/// An axis-aligned box obstacle in C-space.
template <int N>
struct CBox {
  Eigen::Matrix<double, N, 1> lo, hi;  ///< corners
};
/// A ball obstacle in C-space.
template <int N>
struct CBall {
  Eigen::Matrix<double, N, 1> c;  ///< centre
  double r = 0.0;                 ///< radius
};

/// State checker: valid when outside every obstacle; counts its checks.
template <int N>
struct ToyChecker {
  std::vector<CBox<N>> boxes;    ///< box obstacles
  std::vector<CBall<N>> balls;   ///< ball obstacles
  std::uint64_t count = 0;       ///< checks made
  /// True when q is in no obstacle.
  bool is_valid(const Eigen::Matrix<double, N, 1>& q) noexcept {
    ++count;
    for (const auto& b : boxes)
      if ((q.array() >= b.lo.array()).all() && (q.array() <= b.hi.array()).all()) return false;
    for (const auto& b : balls)
      if ((q - b.c).squaredNorm() <= b.r * b.r) return false;
    return true;
  }
  /// Checks made so far.
  [[nodiscard]] std::uint64_t checks() const noexcept { return count; }
};

/// The same world with every obstacle grown by `m` (boxes on every side, balls in radius). Planning in the
/// world inflated by the checker resolution and re-checking in the original world at a finer resolution
/// tests "no collision is missed" independently of corner clipping between checked states.
template <int N>
ToyChecker<N> inflated(const ToyChecker<N>& w, double m) {
  ToyChecker<N> out;
  for (auto b : w.boxes) {
    b.lo.array() -= m;
    b.hi.array() += m;
    out.boxes.push_back(b);
  }
  for (auto b : w.balls) {
    b.r += m;
    out.balls.push_back(b);
  }
  return out;
}

/// [0,1]^N unit cube space.
template <int N>
motion::JointSpace<N> unit_space() {
  using V = Eigen::Matrix<double, N, 1>;
  return motion::JointSpace<N>(V::Zero(), V::Ones());
}

/// 2-D world: a wall at x in [0.45, 0.55] with a narrow gap of width `gap` around y = 0.5 (0: closed).
inline ToyChecker<2> narrow_passage_2d(double gap) {
  ToyChecker<2> c;
  using V = Eigen::Vector2d;
  c.boxes.push_back({V(0.45, 0.0), V(0.55, 0.5 - gap / 2)});
  c.boxes.push_back({V(0.45, 0.5 + gap / 2), V(0.55, 1.0)});
  return c;
}

/// 2-D world with a few discs and boxes between (0.1, 0.1) and (0.9, 0.9).
inline ToyChecker<2> cluttered_2d() {
  ToyChecker<2> c;
  using V = Eigen::Vector2d;
  c.balls.push_back({V(0.5, 0.5), 0.2});
  c.balls.push_back({V(0.25, 0.75), 0.1});
  c.boxes.push_back({V(0.6, 0.1), V(0.7, 0.35)});
  c.boxes.push_back({V(0.2, 0.25), V(0.4, 0.3)});
  return c;
}

/// 3-D world: a plate at z in [0.45, 0.55] with a square hole of side `hole` at (0.5, 0.5) (0: closed).
inline ToyChecker<3> plate_with_hole_3d(double hole) {
  ToyChecker<3> c;
  using V = Eigen::Vector3d;
  const double a = 0.5 - hole / 2, b = 0.5 + hole / 2;
  c.boxes.push_back({V(0.0, 0.0, 0.45), V(a, 1.0, 0.55)});
  c.boxes.push_back({V(b, 0.0, 0.45), V(1.0, 1.0, 0.55)});
  c.boxes.push_back({V(a, 0.0, 0.45), V(b, a, 0.55)});
  c.boxes.push_back({V(a, b, 0.45), V(b, 1.0, 0.55)});
  return c;
}

}  // namespace plankton::test
