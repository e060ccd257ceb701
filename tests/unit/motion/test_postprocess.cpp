// SPDX-License-Identifier: MIT
// Path simplification, time parameterisation and Cartesian straight-line moves.
#include <catch2/catch.hpp>

#include <plankton/motion.hpp>

#include <cmath>

#include "toy_worlds.hpp"

using namespace plankton;
using namespace plankton::motion;

namespace {

/// Distance from q to the polyline `path` (Euclidean, joint space).
template <class V>
double distance_to_polyline(const std::vector<V>& path, const Eigen::VectorXd& q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd a = path[i - 1], b = path[i];
    const Eigen::VectorXd d = b - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - q).norm());
  }
  if (path.size() == 1) best = (Eigen::VectorXd(path[0]) - q).norm();
  return best;
}

/// Check a trajectory against limits numerically on its samples; returns the worst ratios (v/vmax, a/amax).
template <class V>
std::pair<double, double> limit_ratios(const Trajectory<V>& tr, const V& vmax, const V& amax) {
  double rv = 0.0, ra = 0.0;
  for (std::size_t j = 0; j < tr.size(); ++j) {
    rv = std::max(rv, (tr.velocities[j].cwiseAbs().array() / vmax.array()).maxCoeff());
    // finite differences of the sampled positions must agree with the velocity limit too
    if (j > 0) {
      const V fd = (tr.velocities[j] - tr.velocities[j - 1]) / tr.period;
      ra = std::max(ra, (fd.cwiseAbs().array() / amax.array()).maxCoeff());
      const V fv = (tr.positions[j] - tr.positions[j - 1]) / tr.period;
      rv = std::max(rv, (fv.cwiseAbs().array() / vmax.array()).maxCoeff());
    }
  }
  return {rv, ra};
}

}  // namespace

TEST_CASE("simplify_path keeps validity and never lengthens", "[motion][simplify]") {
  const auto space = test::unit_space<2>();
  using V = Eigen::Vector2d;
  const auto world0 = test::cluttered_2d();
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    auto world = test::inflated(world0, 0.01);
    DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, world, 0.01);
    RrtConnectSettings st;
    st.range = 0.05;
    st.try_direct = false;
    RrtConnect<JointSpace<2>, decltype(checker)> planner(space, checker, st);
    const V a(0.1, 0.1), b(0.9, 0.9);
    auto r = planner.solve(make_problem<V>(a, b), Budget::of_seconds(5), seed);
    REQUIRE(r.ok());
    auto path = r.path;
    const double before = path_length(space, path);
    SimplifySettings ss;
    ss.shortcut_attempts = 200;
    const auto sr = simplify_path(space, checker, path, ss, Budget{}, seed);
    INFO("seed " << seed << " before " << before << " after " << sr.length_after);
    CHECK(sr.length_before == Approx(before));
    CHECK(sr.length_after <= before + 1e-12);
    CHECK(sr.length_after == Approx(path_length(space, path)));
    CHECK(path.front() == a);
    CHECK(path.back() == b);
    CHECK(path.size() <= r.path.size());
    CHECK(sr.motion_checks > 0);
    // valid in the original world at a 10x finer resolution
    auto fine_world = world0;
    DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> fine(space, fine_world, 0.001);
    CHECK(is_path_valid(fine, path));
    // still valid under the planning checker
    CHECK(is_path_valid(checker, path));
    // a second pass cannot lengthen it either
    auto again = path;
    const auto sr2 = simplify_path(space, checker, again, ss, Budget{}, seed + 100);
    CHECK(sr2.length_after <= sr.length_after + 1e-12);
  }
  SECTION("redundant waypoints on a straight line are removed") {
    test::ToyChecker<2> free;
    DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, free, 0.01);
    std::vector<V> p = {V(0.1, 0.1), V(0.3, 0.5), V(0.5, 0.2), V(0.9, 0.9)};
    const auto sr = simplify_path(space, checker, p);
    CHECK(p.size() == 2);
    CHECK(sr.length_after == Approx(space.distance(V(0.1, 0.1), V(0.9, 0.9))));
  }
  SECTION("densify_path bounds the joint step and keeps the waypoints") {
    std::vector<V> p = {V(0.1, 0.1), V(0.5, 0.2), V(0.5, 0.9)};
    const auto d = densify_path(space, p, 0.01);
    for (std::size_t i = 1; i < d.size(); ++i) CHECK((d[i] - d[i - 1]).cwiseAbs().maxCoeff() <= 0.01 + 1e-12);
    CHECK(d.front() == p.front());
    CHECK(d.back() == p.back());
    CHECK(std::find(d.begin(), d.end(), p[1]) != d.end());
  }
}

TEST_CASE("time_parameterize respects limits, starts and ends at rest and reproduces the path", "[motion][time]") {
  using V7 = Eigen::Matrix<double, 7, 1>;
  Rng rng(3);
  V7 vmax, amax;
  vmax << 3.14, 3.14, 3.14, 3.14, 6.98, 6.98, 7.0;  // YuMi-like velocity limits (rad/s)
  amax << 8, 8, 10, 10, 12, 15, 20;
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<V7> path;
    const int m = 2 + trial;
    for (int i = 0; i < m; ++i) {
      V7 q;
      for (int j = 0; j < 7; ++j) q[j] = rng.uniform(-2.0, 2.0);
      path.push_back(q);
    }
    TimeParameterizationSettings ts;
    ts.max_deviation = trial % 3 == 0 ? 0.0 : 0.05;
    const auto tr = time_parameterize(path, vmax, amax, ts);
    INFO("trial " << trial << " deviation " << ts.max_deviation << " samples " << tr.size());
    REQUIRE(tr.status == Status::solved);
    REQUIRE(tr.size() >= 2);
    CHECK(tr.period == ts.period);
    CHECK(tr.duration == Approx(ts.period * static_cast<double>(tr.size() - 1)));
    CHECK(tr.duration >= tr.optimal_duration - 1e-12);
    CHECK(tr.positions.front() == path.front());
    CHECK(tr.positions.back() == path.back());
    CHECK(tr.velocities.front().norm() == 0.0);
    CHECK(tr.velocities.back().norm() == 0.0);
    const auto [rv, ra] = limit_ratios(tr, vmax, amax);
    CHECK(rv <= 1.0 + 1e-3);
    CHECK(ra <= 1.0 + 1e-2);
    CHECK(rv >= 0.5);  // and it is not needlessly slow
    CHECK(tr.max_joint_step <= ts.max_joint_step + 1e-12);
    // every sample lies on the geometric path within the blend deviation
    double worst = 0.0;
    for (const auto& q : tr.positions) worst = std::max(worst, distance_to_polyline(path, q));
    CHECK(worst <= ts.max_deviation + 1e-9);
    CHECK(tr.max_deviation <= ts.max_deviation + 1e-12);
    // progress is monotone: the distance to the goal along the samples goes to zero at the end
    CHECK((tr.positions[tr.size() - 2] - path.back()).norm() <= 0.05);
  }
  SECTION("joint step bound caps the speed at a coarse period") {
    std::vector<V7> path = {V7::Zero(), V7::Constant(1.5)};
    TimeParameterizationSettings ts;
    ts.period = 0.05;
    ts.max_joint_step = 0.05;
    const auto tr = time_parameterize(path, vmax, amax, ts);
    REQUIRE(tr.status == Status::solved);
    CHECK(tr.max_joint_step <= 0.05 + 1e-12);
  }
  SECTION("single waypoint: one sample at rest") {
    const auto tr = time_parameterize(std::vector<V7>{V7::Ones()}, vmax, amax);
    REQUIRE(tr.size() == 1);
    CHECK(tr.duration == 0.0);
  }
  SECTION("bad limits are input errors") {
    V7 bad = vmax;
    bad[2] = 0.0;
    CHECK_THROWS_AS(time_parameterize(std::vector<V7>{V7::Zero(), V7::Ones()}, bad, amax), InputError);
    try {
      (void)time_parameterize(std::vector<V7>{}, vmax, amax);
      FAIL("expected an InputError");
    } catch (const InputError& e) {
      CHECK(e.id() == "plankton.motion.time.path");
    }
  }
  SECTION("a straight 1-D move is the trapezoid/triangle profile") {
    using V1 = Eigen::Matrix<double, 1, 1>;
    V1 a0, a1, v, acc;
    a0 << 0.0;
    a1 << 1.0;
    v << 1.0;
    acc << 2.0;
    TimeParameterizationSettings ts;
    ts.period = 0.001;
    ts.max_joint_step = 0.0;
    const auto tr = time_parameterize(std::vector<V1>{a0, a1}, v, acc, ts);
    // trapezoid: accelerate 0.5 s over 0.25, cruise 0.5 m at 1 m/s, decelerate 0.5 s: T = 1.5 s
    CHECK(tr.optimal_duration == Approx(1.5).epsilon(0.01));
  }
}

namespace {

/// Toy serial chain of revolute joints (for the Cartesian tests): joint i rotates about `axes[i]` after
/// the fixed offset `offsets[i]`; the TCP sits at `tool` after the last joint.
template <int N>
struct ToyChain {
  using Config = Eigen::Matrix<double, N, 1>;
  std::array<Eigen::Vector3d, N> axes;
  std::array<Eigen::Vector3d, N> offsets;
  Eigen::Vector3d tool;
  Config lo = Config::Constant(-3.0), hi = Config::Constant(3.0);
  void frames(const Config& q, std::array<Pose, N>& joint, Pose& tcp) const {
    Pose T = Pose::Identity();
    for (int i = 0; i < N; ++i) {
      T = T * translation(offsets[i].x(), offsets[i].y(), offsets[i].z());
      joint[i] = T;
      T = T * rotation(axes[i], q[i]);
    }
    tcp = T * translation(tool.x(), tool.y(), tool.z());
  }
  Pose tcp(const Config& q) const {
    std::array<Pose, N> j;
    Pose t;
    frames(q, j, t);
    return t;
  }
  Eigen::Matrix<double, 6, N> jacobian(const Config& q) const {
    std::array<Pose, N> j;
    Pose t;
    frames(q, j, t);
    Eigen::Matrix<double, 6, N> J;
    for (int i = 0; i < N; ++i) {
      const Eigen::Vector3d w = j[i].linear() * axes[i];
      J.template block<3, 1>(0, i) = w.cross(t.translation() - j[i].translation());
      J.template block<3, 1>(3, i) = w;
    }
    return J;
  }
  Config lower() const { return lo; }
  Config upper() const { return hi; }
};

ToyChain<6> spatial_arm() {
  ToyChain<6> c;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(), Z = Eigen::Vector3d::UnitZ();
  c.axes = {Z, Y, Y, Z, Y, Z};
  c.offsets = {Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0.4),
               Eigen::Vector3d(0, 0, 0.35), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0.05)};
  c.tool = Eigen::Vector3d(0, 0, 0.1);
  (void)X;
  return c;
}

ToyChain<3> planar_arm() {
  ToyChain<3> c;
  const Eigen::Vector3d Z = Eigen::Vector3d::UnitZ();
  c.axes = {Z, Z, Z};
  c.offsets = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(0.4, 0, 0)};
  c.tool = Eigen::Vector3d(0.2, 0, 0);
  return c;
}

/// Distance of point p from the segment a-b.
double point_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

/// Checker over a toy chain: the TCP must stay above z >= floor.
struct FloorChecker {
  const ToyChain<6>* arm;
  double floor;
  bool is_valid(const ToyChain<6>::Config& q) { return arm->tcp(q).translation().z() >= floor; }
  bool is_motion_valid(const ToyChain<6>::Config&, const ToyChain<6>::Config& b) { return is_valid(b); }
};

}  // namespace

TEST_CASE("cartesian_line follows straight lines and fails clearly", "[motion][cartesian]") {
  static_assert(CartesianRobot<ToyChain<6>>);
  static_assert(CartesianRobot<ToyChain<3>>);
  const auto arm = spatial_arm();
  ToyChain<6>::Config q0;
  q0 << 0.1, 0.5, 1.0, 0.2, 0.8, -0.3;
  AlwaysValid free;
  SECTION("the Jacobian of the toy chain matches finite differences") {
    const auto J = arm.jacobian(q0);
    for (int i = 0; i < 6; ++i) {
      auto qp = q0;
      qp[i] += 1e-6;
      const Eigen::Vector3d dp = (arm.tcp(qp).translation() - arm.tcp(q0).translation()) / 1e-6;
      CHECK((dp - J.block<3, 1>(0, i)).norm() < 1e-5);
    }
  }
  SECTION("a reachable line: lift, approach and rotate") {
    const Pose T0 = arm.tcp(q0);
    for (const Eigen::Vector3d& d : {Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(0.08, -0.05, 0.0),
                                    Eigen::Vector3d(-0.05, 0.05, -0.05)}) {
      const auto r = cartesian_translate(arm, free, q0, d);
      INFO("delta " << d.transpose() << " failure " << to_string(r.failure));
      REQUIRE(r.ok());
      CHECK(r.fraction == 1.0);
      CHECK(r.path.front() == q0);
      CHECK(r.path.size() == r.steps + 1);
      // every waypoint's TCP is on the line with the start orientation; the end is the target
      for (const auto& q : r.path) {
        const Pose T = arm.tcp(q);
        CHECK(point_segment(T.translation(), T0.translation(), T0.translation() + d) < 2e-4);
        CHECK(rotation_distance(T, T0) < 2e-3);
      }
      CHECK((arm.tcp(r.path.back()).translation() - (T0.translation() + d)).norm() < 1e-4);
      // joint continuity between steps, and midpoints of joint segments stay close to the line
      for (std::size_t i = 1; i < r.path.size(); ++i) {
        CHECK((r.path[i] - r.path[i - 1]).cwiseAbs().maxCoeff() <= 0.1);
        const ToyChain<6>::Config mid = 0.5 * (r.path[i] + r.path[i - 1]);
        CHECK(point_segment(arm.tcp(mid).translation(), T0.translation(), T0.translation() + d) < 1e-3);
      }
      CHECK(r.max_position_error <= 1e-4);
    }
    // a rotation about the tool axis while moving
    Pose target = T0;
    target.translation() += Eigen::Vector3d(0.0, 0.05, 0.02);
    target.linear() = T0.linear() * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const auto r = cartesian_line(arm, free, q0, target);
    REQUIRE(r.ok());
    CHECK(rotation_distance(arm.tcp(r.path.back()), target) < 2e-3);
  }
  SECTION("an unreachable line fails with a clear status and a valid prefix") {
    const auto r = cartesian_translate(arm, free, q0, Eigen::Vector3d(2.0, 0, 0));  // beyond the 1.2 m reach
    CHECK(r.status == Status::failed);
    CHECK((r.failure == CartesianFailure::unreachable || r.failure == CartesianFailure::joint_limit ||
           r.failure == CartesianFailure::joint_jump));
    CHECK(r.fraction < 0.5);
    CHECK(r.fraction > 0.0);
    CHECK(r.path.size() == r.failed_step);
  }
  SECTION("joint limits and the checker stop the line") {
    auto tight = arm;
    tight.lo = (q0.array() - 0.02).matrix();
    tight.hi = (q0.array() + 0.02).matrix();
    const auto r = cartesian_translate(tight, free, q0, Eigen::Vector3d(0, 0, 0.2));
    CHECK(r.status == Status::failed);
    CHECK(r.failure == CartesianFailure::joint_limit);
    FloorChecker floor{&arm, arm.tcp(q0).translation().z() - 0.05};
    const auto rc = cartesian_translate(arm, floor, q0, Eigen::Vector3d(0, 0, -0.1));
    CHECK(rc.status == Status::failed);
    CHECK(rc.failure == CartesianFailure::collision);
    CHECK(rc.fraction == Approx(0.5).margin(0.06));
    auto out = q0;
    out[0] = 5.0;
    CHECK(cartesian_translate(arm, free, out, Eigen::Vector3d(0, 0, 0.1)).failure == CartesianFailure::invalid_start);
  }
  SECTION("a planar chain moves its TCP along a line in its plane") {
    const auto p = planar_arm();
    ToyChain<3>::Config qp(0.3, 0.8, -0.6);
    const Pose T0 = p.tcp(qp);
    const auto r = cartesian_translate(p, free, qp, Eigen::Vector3d(-0.15, 0.1, 0));
    INFO("failure " << to_string(r.failure) << " at step " << r.failed_step << " of " << r.steps);
    REQUIRE(r.ok());
    for (const auto& q : r.path)
      CHECK(point_segment(p.tcp(q).translation(), T0.translation(), T0.translation() + Eigen::Vector3d(-0.15, 0.1, 0)) < 2e-4);
  }
}

TEST_CASE("TOPP-RA's closed-form one-step set matches bisection on the LP", "[motion][time]") {
  // random stage constraints alpha u + beta x in [-a, a] (7 joints, both ends) and x_{k+1} in [0, hi]
  Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<motion::detail::StageConstraint> cons;
    for (int i = 0; i < 14; ++i) {
      const double alpha = rng.uniform(-1.0, 1.0) * (trial % 5 == 0 && i == 3 ? 1e-14 : 1.0);  // some without u
      cons.push_back({alpha, rng.uniform(-2.0, 2.0), rng.uniform(0.1, 3.0)});
    }
    const double delta = rng.uniform(0.001, 0.01), hi = rng.uniform(0.0, 5.0), cap = rng.uniform(1.0, 20.0);
    const double exact = motion::detail::max_controllable_x(cons.data(), cons.data() + cons.size(), delta, hi, cap);
    double lo = 0.0, up = cap, ulo, uhi;
    if (motion::detail::u_interval(cons.data(), cons.data() + cons.size(), cap, delta, hi, ulo, uhi)) {
      lo = cap;
    } else {
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + up);
        (motion::detail::u_interval(cons.data(), cons.data() + cons.size(), mid, delta, hi, ulo, uhi) ? lo : up) = mid;
      }
    }
    REQUIRE(exact >= 0.0);  // x = 0 with u = 0 is always feasible here
    CHECK(exact == Approx(lo).epsilon(1e-9).margin(1e-12));
    CHECK(motion::detail::u_interval(cons.data(), cons.data() + cons.size(), exact * (1 - 1e-12), delta, hi, ulo, uhi));
  }
}
