// SPDX-License-Identifier: MIT
// Paden-Kahan subproblems 1-4 and the coupled-circles step (kinematics/detail/subproblems.hpp): on random
// instances built from known angles, every returned solution satisfies its defining equation and the generating
// angle is among them; degenerate and unsolvable instances report `exact = false` (least-squares answers).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <plankton/core/random.hpp>
#include <plankton/kinematics/detail/subproblems.hpp>
#include <plankton/kinematics/yumi_ik.hpp>

using namespace plankton;
using namespace plankton::kinematics::detail::sp;

namespace {

Vec3 rand_vec(Rng& rng) { return Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)); }
Vec3 rand_unit(Rng& rng) {
  Vec3 v;
  do v = rand_vec(rng);
  while (v.norm() < 0.1);
  return v.normalized();
}
double rand_angle(Rng& rng) { return rng.uniform(-std::numbers::pi, std::numbers::pi); }
double ang_dist(double a, double b) { return std::abs(std::remainder(a - b, 2 * std::numbers::pi)); }

}  // namespace

TEST_CASE("subproblem 1: rot(k, t) p = q", "[kinematics][subproblems]") {
  Rng rng(11);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 p = rand_vec(rng), ax = rand_unit(rng);
    const double t = rand_angle(rng);
    const Vec3 q = rot(ax, t) * p;
    const Angle a = sp1(p, q, ax);
    REQUIRE(a.exact);
    REQUIRE((rot(ax, a.theta) * p - q).norm() < 1e-12);
    REQUIRE(ang_dist(a.theta, t) < 1e-9);
  }
  // Unsolvable: |q| differs. The answer is the least-squares angle (projections aligned).
  const Vec3 ax = Vec3::UnitZ();
  const Angle ls = sp1(Vec3(1, 0, 0), Vec3(0, 2, 0.5), ax);
  CHECK_FALSE(ls.exact);
  CHECK(ang_dist(ls.theta, std::numbers::pi / 2) < 1e-12);
  // p and q on the axis: any angle solves it.
  CHECK(sp1(Vec3(0, 0, 1), Vec3(0, 0, 1), ax).exact);
}

TEST_CASE("subproblem 2: rot(k1, t1) rot(k2, t2) p = q", "[kinematics][subproblems]") {
  Rng rng(12);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 p = rand_vec(rng), k1 = rand_unit(rng), k2 = rand_unit(rng);
    if (k1.cross(k2).norm() < 0.05) continue;
    const double t1 = rand_angle(rng), t2 = rand_angle(rng);
    const Vec3 q = rot(k1, t1) * rot(k2, t2) * p;
    const auto s = sp2(p, q, k1, k2);
    REQUIRE(s.exact);
    REQUIRE(s.n >= 1);
    REQUIRE(s.n <= 2);
    bool has = false;
    for (int i = 0; i < s.n; ++i) {
      const auto& v = s.v[static_cast<std::size_t>(i)];
      REQUIRE((rot(k1, v[0]) * rot(k2, v[1]) * p - q).norm() < 1e-9);
      has = has || (ang_dist(v[0], t1) < 1e-7 && ang_dist(v[1], t2) < 1e-7);
    }
    REQUIRE(has);
  }
  // Parallel axes: degenerate, no candidate.
  const auto par = sp2(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3::UnitZ(), Vec3::UnitZ());
  CHECK(par.n == 0);
  CHECK_FALSE(par.exact);
  // The circles miss: p about z stays at z = 1, q about x needs |q_x| ... (k1.q = 0 but |z| too small).
  const auto miss = sp2(Vec3(0, 0, 1), Vec3(0.99, 0.141067, 0), Vec3::UnitX(), Vec3::UnitZ());
  CHECK_FALSE(miss.exact);
}

TEST_CASE("subproblem 3: |rot(k, t) p - q| = d", "[kinematics][subproblems]") {
  Rng rng(13);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 p = rand_vec(rng), q = rand_vec(rng), ax = rand_unit(rng);
    const double t = rand_angle(rng);
    const double d = (rot(ax, t) * p - q).norm();
    const auto s = sp3(p, q, ax, d);
    if (!s.exact) {
      // Only when p or q is (numerically) on the axis or the instance is tangent; never on generic draws.
      REQUIRE((p - ax.dot(p) * ax).norm() * (q - ax.dot(q) * ax).norm() < 1e-6);
      continue;
    }
    bool has = false;
    for (int i = 0; i < s.n; ++i) {
      const double ti = s.v[static_cast<std::size_t>(i)];
      REQUIRE(std::abs((rot(ax, ti) * p - q).norm() - d) < 1e-9);
      has = has || ang_dist(ti, t) < 1e-6;
    }
    REQUIRE(has);
  }
  // Too far: d larger than any reachable distance -> least squares (the farthest point, 1 + 1 = 2 < 5).
  const auto far = sp3(Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3::UnitZ(), 5.0);
  CHECK_FALSE(far.exact);
  REQUIRE(far.n == 1);
  CHECK(ang_dist(far.v[0], std::numbers::pi) < 1e-12);
  // Too near: d smaller than the axial offset.
  const auto near = sp3(Vec3(1, 0, 0), Vec3(1, 0, 1), Vec3::UnitZ(), 0.5);
  CHECK_FALSE(near.exact);
  CHECK(ang_dist(near.v[0], 0.0) < 1e-12);
}

TEST_CASE("subproblem 4: h . rot(k, t) p = d", "[kinematics][subproblems]") {
  Rng rng(14);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 h = rand_unit(rng), p = rand_vec(rng), ax = rand_unit(rng);
    const double t = rand_angle(rng);
    const double d = h.dot(rot(ax, t) * p);
    const auto s = sp4(h, p, ax, d);
    REQUIRE(s.exact);
    bool has = false;
    for (int i = 0; i < s.n; ++i) {
      const double ti = s.v[static_cast<std::size_t>(i)];
      REQUIRE(std::abs(h.dot(rot(ax, ti) * p) - d) < 1e-9);
      has = has || ang_dist(ti, t) < 1e-6;
    }
    REQUIRE(has);
  }
  // No solution: |d| beyond the range of h . rot p.
  const auto none = sp4(Vec3::UnitX(), Vec3(1, 0, 0), Vec3::UnitZ(), 2.0);
  CHECK_FALSE(none.exact);
  REQUIRE(none.n == 1);
  CHECK(ang_dist(none.v[0], 0.0) < 1e-12);
  // Degenerate: h parallel to the axis, the left side is constant.
  CHECK_FALSE(sp4(Vec3::UnitZ(), Vec3(1, 0, 0), Vec3::UnitZ(), 0.5).exact);
  CHECK(sp4(Vec3::UnitZ(), Vec3(1, 0, 0.5), Vec3::UnitZ(), 0.5).exact);
}

TEST_CASE("trigonometric quartic and coupled circles A u + b = C w", "[kinematics][subproblems]") {
  Rng rng(15);
  // Roots of a0 + a1 cos + b1 sin + a2 cos 2t + b2 sin 2t: each returned value is a root; a constructed root
  // (the polynomial shifted to vanish at t0) is found unless it is a near-double root.
  int found = 0, total = 0;
  for (int k = 0; k < 2000; ++k) {
    const double a1 = rng.uniform(-1, 1), b1 = rng.uniform(-1, 1), a2 = rng.uniform(-1, 1), b2 = rng.uniform(-1, 1);
    const double t0 = rand_angle(rng);
    const double a0 = -(a1 * std::cos(t0) + b1 * std::sin(t0) + a2 * std::cos(2 * t0) + b2 * std::sin(2 * t0));
    const auto r = trig2_roots(a0, a1, b1, a2, b2);
    REQUIRE(r.n <= 4);
    bool has = false;
    for (int i = 0; i < r.n; ++i) {
      const double t = r.v[static_cast<std::size_t>(i)];
      REQUIRE(std::abs(a0 + a1 * std::cos(t) + b1 * std::sin(t) + a2 * std::cos(2 * t) + b2 * std::sin(2 * t)) < 1e-9);
      has = has || ang_dist(t, t0) < 1e-6;
    }
    const double slope = -a1 * std::sin(t0) + b1 * std::cos(t0) - 2 * a2 * std::sin(2 * t0) + 2 * b2 * std::cos(2 * t0);
    if (std::abs(slope) > 1e-2) {
      ++total;
      found += has;
    }
  }
  CHECK(found == total);
  // No real root: a0 dominates.
  CHECK(trig2_roots(5, 1, 1, 1, 1).n == 0);
  CHECK(trig2_roots(0, 0, 0, 0, 0).n == 0);
  // Coupled circles from known (tu, tw).
  int cfound = 0, ctotal = 0;
  for (int k = 0; k < 2000; ++k) {
    Eigen::Matrix2d A, C;
    A << rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1);
    C << rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1);
    const double tu = rand_angle(rng), tw = rand_angle(rng);
    const Eigen::Vector2d b = C * unit2(tw) - A * unit2(tu);
    const auto s = coupled_circles(A, b, C);
    bool has = false;
    for (int i = 0; i < s.n; ++i) {
      const auto& v = s.v[static_cast<std::size_t>(i)];
      REQUIRE((A * unit2(v[0]) + b - C * unit2(v[1])).norm() < 1e-7);
      has = has || (ang_dist(v[0], tu) < 1e-6 && ang_dist(v[1], tw) < 1e-6);
    }
    if (std::abs(A.determinant()) > 0.05 || std::abs(C.determinant()) > 0.05) {
      ++ctotal;
      cfound += has;
    }
  }
  CHECK(cfound >= ctotal * 995 / 1000);  // the misses are near-tangent (double-root) instances
  // No solution: the ellipse lies far outside the circle.
  const auto none = coupled_circles(Eigen::Matrix2d::Identity(), Eigen::Vector2d(10, 0), Eigen::Matrix2d::Identity());
  CHECK(none.n == 0);
  CHECK_FALSE(none.exact);
  // Both matrices singular: degenerate, no candidate.
  Eigen::Matrix2d S;
  S << 1, 1, 1, 1;
  CHECK(coupled_circles(S, Eigen::Vector2d(0, 0), S).n == 0);
}

TEST_CASE("YumiIk subproblem search recovers the generating configuration at its j7 value", "[kinematics][ik][yumi]") {
  using namespace plankton::kinematics;
  for (Arm arm : {Arm::left, Arm::right}) {
    const YumiArm robot(arm);
    const YumiIk ik(robot);
    Rng rng(21);
    int tried = 0, recovered = 0;
    for (int k = 0; k < 300; ++k) {
      const auto q = robot.random_config(rng);
      if (std::abs(q[5]) < 0.1) continue;  // j4 and j6 nearly collinear (the search skips q5 ~ 0)
      ++tried;
      IkOptions o;
      o.free_value = q[2];
      o.budget = Budget{};
      const auto res = ik.ik_all(robot.tcp(q), q, o);
      for (const auto& s : res.solutions) REQUIRE(std::abs(s[2] - q[2]) < 1e-12);  // j7 stays locked
      recovered += res.ok() && (res.solutions[0] - q).norm() < 1e-6;
    }
    INFO("recovered " << recovered << "/" << tried);
    CHECK(recovered >= tried * 85 / 100);
  }
}
