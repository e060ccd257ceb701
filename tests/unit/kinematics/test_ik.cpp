// SPDX-License-Identifier: MIT
// IK law suites over the robot models (Catch2 TEMPLATE_TEST_CASE): IK(FK(q)) finds a matching solution,
// every solution is within limits and FK-verified, sorted by distance to the seed, distinct, deterministic.
// Budgets are iteration/grid bounded (no wall-time limit), so the results do not depend on machine load.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include <plankton/kinematics.hpp>

using namespace plankton;
using namespace plankton::kinematics;

namespace {

struct FetchCase {
  using Robot = Fetch;
  using Solver = FetchIk;
  static constexpr const char* name = "fetch";
  static constexpr double required_rate = 0.999;
  static Robot make() { return Fetch(); }
  static IkOptions options() {
    IkOptions o;
    o.budget = Budget{};  // the closed form is bounded by its (torso, pan) grid
    return o;
  }
  static bool regular(const Robot& r, const Robot::Config& q) {
    (void)r;  // away from the elbow-stretched and wrist-flex-zero sets of the closed form
    return std::abs(std::sin(q[4])) > 0.05 && std::abs(std::sin(q[6])) > 0.05;
  }
};

template <Arm A>
struct YumiCase {
  using Robot = YumiArm;
  using Solver = YumiIk;
  static constexpr const char* name = A == Arm::left ? "yumi_left" : "yumi_right";
  static constexpr double required_rate = 0.995;
  static Robot make() { return YumiArm(A); }
  static IkOptions options() {
    IkOptions o;
    o.budget = Budget::of_iterations(400);  // restarts bounded by count, not by time
    return o;
  }
  static bool regular(const Robot& r, const Robot::Config& q) {
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 7>> svd(r.jacobian(q));
    return svd.singularValues()[5] > 1e-2;
  }
};
using YumiLeft = YumiCase<Arm::left>;
using YumiRight = YumiCase<Arm::right>;

template <class R>
void check_solutions(const R& r, const Pose& target, const IkResult<R::dof>& res, const typename R::Config& seed) {
  double last = -1;
  for (std::size_t i = 0; i < res.solutions.size(); ++i) {
    const auto& s = res.solutions[i];
    REQUIRE(r.within_limits(s, 1e-12));
    const Pose T = r.tcp(s);
    REQUIRE(translation_distance(T, target) <= 1e-6);
    REQUIRE(rotation_distance(T, target) <= 1e-6);
    const double d = (s - seed).norm();
    REQUIRE(d >= last);  // sorted by distance to the seed
    last = d;
    for (std::size_t j = 0; j < i; ++j) REQUIRE((res.solutions[j] - s).cwiseAbs().maxCoeff() >= 1e-5);
  }
}

}  // namespace

TEMPLATE_TEST_CASE("IK(FK(q)) finds a verified solution (solve-rate law)", "[kinematics][ik][law]", FetchCase,
                   YumiLeft, YumiRight) {
  const auto robot = TestType::make();
  const typename TestType::Solver ik(robot);
  Rng rng(2024);
  const typename TestType::Robot::Config seed = (robot.lower() + robot.upper()) / 2;
  const IkOptions o = TestType::options();
  int tried = 0, solved = 0;
  while (tried < 10000) {
    const auto q = robot.random_config(rng);
    if (!TestType::regular(robot, q)) continue;
    ++tried;
    const Pose target = robot.tcp(q);
    const auto res = ik.ik_near(target, seed, o);
    REQUIRE(res.solutions.size() <= 1);
    if (res.ok()) {
      ++solved;
      REQUIRE(res.status == Status::solved);
      check_solutions(robot, target, res, seed);
    } else {
      REQUIRE(res.status != Status::solved);
    }
  }
  const double rate = static_cast<double>(solved) / tried;
  INFO(TestType::name << " solve rate " << rate << " (" << solved << "/" << tried << ")");
  REQUIRE(rate >= TestType::required_rate);
}

TEMPLATE_TEST_CASE("ik_all: every solution is in limits, FK-verified, distinct and sorted", "[kinematics][ik][law]",
                   FetchCase, YumiLeft, YumiRight) {
  const auto robot = TestType::make();
  const typename TestType::Solver ik(robot);
  Rng rng(99);
  IkOptions o = TestType::options();
  o.max_solutions = 32;
  int with_many = 0;
  for (int k = 0; k < 40; ++k) {
    const auto q = robot.random_config(rng);
    const auto seed = robot.random_config(rng);
    const Pose target = robot.tcp(q);
    const auto res = ik.ik_all(target, seed, o);
    REQUIRE(res.ok());
    REQUIRE(res.solutions.size() <= o.max_solutions);
    check_solutions(robot, target, res, seed);
    with_many += res.solutions.size() > 1;
  }
  CHECK(with_many >= 30);  // redundant arms: several solutions per pose
}

TEMPLATE_TEST_CASE("IK is deterministic and rejects bad or unreachable targets", "[kinematics][ik][law]", FetchCase,
                   YumiLeft, YumiRight) {
  const auto robot = TestType::make();
  const typename TestType::Solver ik(robot);
  Rng rng(5);
  const auto q = robot.random_config(rng);
  const Pose target = robot.tcp(q);
  IkOptions o = TestType::options();
  o.max_solutions = 8;
  const auto a = ik.ik_all(target, o);
  const auto b = ik.ik_all(target, o);
  REQUIRE(a.solutions.size() == b.solutions.size());
  for (std::size_t i = 0; i < a.solutions.size(); ++i) CHECK(a.solutions[i] == b.solutions[i]);
  Pose far = target;
  far.translation() += Vec3(5, 0, 0);
  IkOptions quick = o;
  quick.budget = Budget::of_iterations(20);
  const auto none = ik.ik_all(far, quick);
  CHECK(!none.ok());
  CHECK(none.status != Status::solved);
  Pose nan = target;
  nan.translation().x() = std::numeric_limits<double>::quiet_NaN();
  CHECK(ik.ik_all(nan, o).status == Status::invalid_goal);
  // The seed itself is returned (first) when it already solves the target.
  const auto near = ik.ik_near(target, q, o);
  REQUIRE(near.ok());
  CHECK((near.solutions[0] - q).norm() < 1e-6);
}

TEST_CASE("Fetch closed form: all solutions of a (torso, pan) cell include the original configuration",
          "[kinematics][ik][fetch]") {
  const Fetch robot;
  const FetchIk ik(robot);
  Rng rng(17);
  int cells = 0;
  for (int k = 0; k < 500; ++k) {
    const auto q = robot.random_config(rng);
    if (std::abs(std::sin(q[4])) < 0.05 || std::abs(std::sin(q[6])) < 0.05) continue;
    IkOptions o;
    o.torso = q[0];
    o.free_value = q[1];
    const auto res = ik.ik_all(robot.tcp(q), q, o);
    REQUIRE(res.ok());
    CHECK(res.solutions.size() <= 8);
    CHECK((res.solutions[0] - q).norm() < 1e-8);  // nearest to the seed = the original
    ++cells;
  }
  CHECK(cells > 400);
  // Wider continuous range: the 2 pi multiples inside it are returned too.
  Fetch wide;
  wide.set_limits(7, -2 * M_PI, 2 * M_PI);
  const FetchIk wik(wide);
  Fetch::Config q;
  q << 0.1, 0.3, 0.2, 0.4, 1.0, -0.5, 1.1, 0.7;
  IkOptions o;
  o.torso = q[0];
  o.free_value = q[1];
  const auto narrow_res = ik.ik_all(robot.tcp(q), q, o);
  const auto wide_res = wik.ik_all(wide.tcp(q), q, o);
  CHECK(wide_res.solutions.size() == 2 * narrow_res.solutions.size());
}

TEST_CASE("numeric fallback solves a chain plankton has no closed form for", "[kinematics][ik][numeric]") {
  ChainSpec s;
  s.base = "base";
  s.joints = {make_joint("j1", JointType::revolute, "base", "l1", {0, 0, 0.3}, {0, 0, 0}, {0, 0, 1}, -3, 3),
              make_joint("j2", JointType::revolute, "l1", "l2", {0, 0, 0.1}, {M_PI / 2, 0, 0}, {0, 0, 1}, -2, 2),
              make_joint("j3", JointType::revolute, "l2", "l3", {0.4, 0, 0}, {0, 0, 0}, {0, 0, 1}, -2.5, 2.5),
              make_joint("j4", JointType::revolute, "l3", "l4", {0.3, 0, 0}, {0, M_PI / 2, 0}, {0, 0, 1}, -3, 3),
              make_joint("j5", JointType::revolute, "l4", "l5", {0, 0, 0}, {-M_PI / 2, 0, 0}, {0, 0, 1}, -2, 2),
              make_joint("j6", JointType::revolute, "l5", "l6", {0, 0, 0.1}, {M_PI / 2, 0, 0}, {0, 0, 1}, -3, 3)};
  const SerialChain<Eigen::Dynamic> arm(s);
  const auto ik = make_ik(arm);
  Rng rng(8);
  IkOptions o;
  o.budget = Budget::of_iterations(200);
  int solved = 0;
  for (int k = 0; k < 300; ++k) {
    const auto q = arm.random_config(rng);
    const Pose target = arm.tcp(q);
    const auto res = ik.ik_near(target, Eigen::VectorXd::Zero(6), o);
    if (res.ok()) {
      ++solved;
      check_solutions(arm, target, res, Eigen::VectorXd::Zero(6));
    }
  }
  CHECK(solved >= 297);
}

TEST_CASE("YumiIk: both methods (subproblem search, previous LM sweep) solve and agree on the laws",
          "[kinematics][ik][yumi]") {
  const YumiArm robot(Arm::right);
  for (YumiIkMethod m : {YumiIkMethod::subproblem, YumiIkMethod::lm_sweep}) {
    const YumiIk ik(robot, m);
    CHECK(ik.method() == m);
    Rng rng(31);
    IkOptions o;
    o.budget = Budget::of_iterations(400);
    o.max_solutions = 16;
    int solved = 0;
    for (int k = 0; k < 200; ++k) {
      const auto q = robot.random_config(rng);
      const auto seed = robot.random_config(rng);
      const Pose target = robot.tcp(q);
      const auto near = ik.ik_near(target, seed, o);
      REQUIRE(near.solutions.size() <= 1);
      solved += near.ok();
      check_solutions(robot, target, near, seed);
      if (k % 10 == 0) {
        const auto all = ik.ik_all(target, seed, o);
        REQUIRE(all.ok());
        check_solutions(robot, target, all, seed);
      }
    }
    CHECK(solved >= 198);
  }
}

TEST_CASE("YumiIk: fallback_attempts caps the numeric restarts after a complete j7 sweep", "[kinematics][ik][yumi]") {
  const YumiArm robot(Arm::left);
  const YumiIk ik(robot);
  Rng rng(12);
  const auto q = robot.random_config(rng);
  Pose far = robot.tcp(q);
  far.translation() += Vec3(3, 0, 0);  // out of reach: the sweep finds nothing
  IkOptions o;
  o.budget = Budget::of_iterations(200);
  const auto full = ik.ik_all(far, q, o);  // default: restarts for the rest of the budget
  CHECK(full.status == Status::budget_exhausted);
  CHECK(full.stats.attempts == 200);
  o.fallback_attempts = 0;
  const auto none = ik.ik_all(far, q, o);
  CHECK(none.status == Status::failed);  // the search ended, not the budget
  CHECK(none.stats.attempts < 100);      // the j7 sweep's cells only
  o.fallback_attempts = 10;
  const auto ten = ik.ik_all(far, q, o);
  CHECK(ten.status == Status::failed);
  CHECK(ten.stats.attempts == none.stats.attempts + 10);
  // reachable targets are unaffected: the sweep solves them before any restart
  for (int k = 0; k < 20; ++k) {
    const auto qk = robot.random_config(rng);
    o.fallback_attempts = 0;
    const auto capped = ik.ik_all(robot.tcp(qk), q, o);
    o.fallback_attempts = std::numeric_limits<std::uint64_t>::max();
    const auto free = ik.ik_all(robot.tcp(qk), q, o);
    REQUIRE(capped.solutions.size() == free.solutions.size());
    for (std::size_t i = 0; i < capped.solutions.size(); ++i) CHECK(capped.solutions[i] == free.solutions[i]);
  }
}
