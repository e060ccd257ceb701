// SPDX-License-Identifier: MIT
// The collision layer on the shipped robots: YuMi self-collision (both arms), allowed pairs, Fetch, and an
// end-to-end plan (RRT-Connect + shortcutting) whose path re-checks valid at a finer resolution.
#include <catch2/catch.hpp>
#include <plankton/collision.hpp>
#include <plankton/kinematics/fetch.hpp>
#include <plankton/kinematics/yumi.hpp>
#include <plankton/motion/path_simplify.hpp>
#include <plankton/motion/rrt_connect.hpp>
#include <plankton/motion/space.hpp>

#include <string>

using namespace plankton;
using namespace plankton::collision;
using kinematics::Arm;
using kinematics::Yumi;
using kinematics::YumiArm;

namespace {
bool is_left(const std::string& s) { return s.size() > 2 && (s.substr(s.size() - 2) == "_l" || s.find("gripper_l") == 0); }
bool is_right(const std::string& s) { return s.size() > 2 && (s.substr(s.size() - 2) == "_r" || s.find("gripper_r") == 0); }
Yumi::Config whole(const Eigen::Matrix<double, 7, 1>& l, const Eigen::Matrix<double, 7, 1>& r) {
  Yumi::Config q = Yumi::Config::Zero();
  q.head<7>() = l;
  q.segment<7>(7) = r;
  return q;
}
}  // namespace

TEST_CASE("YuMi: the two arms collide at a constructed configuration, not at the tuck pose", "[collision][yumi]") {
  RobotChecker<Yumi> c(Yumi{}, World{}, yumi_checker_settings());
  const auto tl = yumi_tuck_pose(Arm::left), tr = yumi_tuck_pose(Arm::right);
  CHECK(c.is_valid(whole(tl, tr)));
  CHECK(c.self_clearance(whole(tl, tr)).distance > 0);
  // the left arm swung across to the right side (joint 1 = -1.7, joint 2 raised): its gripper meets the right arm
  Eigen::Matrix<double, 7, 1> across;
  across << -1.7, 0.75, 0.0, 0.4, 0.0, 0.7, 0.0;
  const auto r = c.explain(whole(across, tr));
  CHECK(r.violation == Violation::self);
  CHECK(((is_left(r.a) && is_right(r.b)) || (is_right(r.a) && is_left(r.b))));
  INFO(r.describe());
  // the same left-arm configuration with the right arm out of the way (stretched to the right) is free of the arm
  // pair; whatever remains is not a left-right pair
  Eigen::Matrix<double, 7, 1> away = tr;
  away[0] = 1.2;
  const auto r2 = c.explain(whole(across, away));
  CHECK_FALSE(((is_left(r2.a) && is_right(r2.b)) || (is_right(r2.a) && is_left(r2.b))));

  // the single-arm view sees the tucked arm too: same collision, named the same way
  auto arm = yumi_checker(Arm::left, World{});
  CHECK(arm.is_valid(tl));
  const auto r3 = arm.explain(across);
  CHECK(r3.violation == Violation::self);
  CHECK(((r3.a == r.a && r3.b == r.b) || (r3.a == r.b && r3.b == r.a)));
}

TEST_CASE("YuMi and Fetch: the hot path (static-partner trees, witnesses) answers as explain() does on random states",
          "[collision][yumi][fetch]") {
  // explain() tests every pair in its fixed order, without the hot path's trees and witness shortcuts
  World w;
  w.add("work_table", Geometry::box(0.8, 1.2, 0.05), translation(0.55, 0, -0.125));
  auto yumi = yumi_checker(Arm::left, w);
  auto fetch = fetch_checker(w);
  Rng rng(17);
  int invalid_self = 0, n = 0;
  for (int k = 0; k < 3000; ++k) {
    YumiArm::Config q;
    for (int i = 0; i < 7; ++i) q[i] = rng.uniform(yumi.robot().lower()[i], yumi.robot().upper()[i]);
    const auto r = yumi.explain(q);
    INFO(r.describe());
    REQUIRE(yumi.is_valid(q) == r.valid());
    invalid_self += r.violation == Violation::self;
    kinematics::Fetch::Config f;
    for (int i = 0; i < 8; ++i) f[i] = rng.uniform(fetch.robot().lower()[i], fetch.robot().upper()[i]);
    const auto rf = fetch.explain(f);
    INFO(rf.describe());
    REQUIRE(fetch.is_valid(f) == rf.valid());
    ++n;
  }
  CHECK(invalid_self > 100);  // the sample reaches self-collisions (both with the body and within the arm)
  CHECK(n == 3000);
}

TEST_CASE("YuMi: allowed pairs are respected (robot ACM, SRDF pairs, runtime additions)", "[collision][yumi]") {
  const YumiArm y = yumi_planning_arm(Arm::left);
  auto c = yumi_checker(Arm::left, World{});
  const int body = y.link_index("yumi_body"), l1 = y.link_index("yumi_link_1_l"), l2 = y.link_index("yumi_link_2_l");
  REQUIRE(body >= 0);
  CHECK(y.allowed_collision(body, l1));   // adjacent
  CHECK_FALSE(y.allowed_collision(body, l2));
  // with the preset the wrist flange (link 7) is never reported against the fork (link 5); without it, it is
  // (the one pair the fits cannot separate, collision/presets.hpp)
  RobotChecker<YumiArm> strict(y, World{});
  Rng rng(11);
  int strict_body_l2 = 0, preset_body_l2 = 0;
  for (int k = 0; k < 300; ++k) {
    YumiArm::Config q;
    for (int i = 0; i < 7; ++i) q[i] = rng.uniform(y.lower()[i], y.upper()[i]);
    const auto a = strict.explain(q), b = c.explain(q);
    strict_body_l2 += a.violation == Violation::self && ((a.a == "yumi_link_5_l" && a.b == "yumi_link_7_l") || (a.b == "yumi_link_5_l" && a.a == "yumi_link_7_l"));
    preset_body_l2 += b.violation == Violation::self && ((b.a == "yumi_link_5_l" && b.b == "yumi_link_7_l") || (b.b == "yumi_link_5_l" && b.a == "yumi_link_7_l"));
    // an SRDF-disabled pair is never the reason
    for (const auto* rep : {&a, &b})
      CHECK_FALSE(((rep->a == "yumi_link_1_l" && rep->b == "yumi_link_3_l") || (rep->a == "yumi_link_3_l" && rep->b == "yumi_link_1_l")));
  }
  CHECK(strict_body_l2 > 0);
  CHECK(preset_body_l2 == 0);
  CHECK(c.self_pair_count() < strict.self_pair_count());
  CheckerSettings bad;
  bad.allowed_pairs.emplace_back("yumi_body", "no_such_link");
  CHECK_THROWS_AS(RobotChecker<YumiArm>(y, World{}, bad), InputError);
}

TEST_CASE("YuMi: attached plank vs the work table, released plank becomes an obstacle", "[collision][yumi][attached]") {
  World w;
  // YuMi stands on the table: the body's base plate reaches 0.1 m below yumi_body, so the top is at z = -0.1
  w.add("work_table", Geometry::box(0.8, 1.2, 0.05), translation(0.55, 0, -0.125));
  auto c = yumi_checker(Arm::left, std::move(w));
  // a reaching configuration found on a grid: TCP in front of the robot above the table
  Rng rng(5);
  YumiArm::Config q = yumi_tuck_pose(Arm::left);
  Pose tcp = Pose::Identity();
  bool found = false;
  for (int k = 0; k < 20000 && !found; ++k) {
    for (int i = 0; i < 7; ++i) q[i] = rng.uniform(c.robot().lower()[i], c.robot().upper()[i]);
    tcp = c.tcp_pose(q);
    found = c.is_valid(q) && tcp.translation().z() > -0.05 && tcp.translation().z() < 0.15 && tcp.translation().x() > 0.3 &&
            c.clearance(q).distance > 0.01;
  }
  REQUIRE(found);
  // a Keva plank (117 x 23.4 x 7.8 mm) held below the TCP so that its bottom is 1 cm under the table top
  const Pose plank_world = translation(tcp.translation().x(), tcp.translation().y(), -0.11 + 0.0039);
  c.attach("plank_0", Geometry::box(0.117, 0.0234, 0.0078), tcp.inverse() * plank_world);
  auto r = c.explain(q);
  CHECK(r.violation == Violation::attached);
  CHECK(r.a == "plank_0");
  CHECK(r.b == "work_table");
  CHECK_FALSE(c.is_valid(q));
  CHECK(c.remove_attached("plank_0"));
  CHECK(c.is_valid(q));
  // held between the fingers (TCP frame): touches only the gripper, which is ignored for held objects
  c.attach("plank_1", Geometry::box(0.117, 0.0234, 0.0078), Pose::Identity());
  CHECK(c.explain(q).describe() == "valid");
  CHECK(c.detach("plank_1", q));
  CHECK(c.world().contains("plank_1"));
  CHECK_FALSE(c.is_valid(q));  // released, the plank is an obstacle sitting in the gripper
  CHECK(c.explain(q).b == "plank_1");
}

TEST_CASE("Fetch: valid at zero, torso first, collides with a table through the base", "[collision][fetch]") {
  auto c = fetch_checker(World{});
  const kinematics::Fetch::Config zero = kinematics::Fetch::Config::Zero();
  CHECK(c.is_valid(zero));
  CHECK(c.robot().joint_names()[0] == "torso_lift_joint");
  c.world().add("table", Geometry::box(0.6, 1.0, 0.7), translation(0.1, 0, 0.35));  // overlaps the base footprint
  const auto r = c.explain(zero);
  CHECK(r.violation == Violation::world);
  CHECK(r.b == "table");
}

TEST_CASE("end to end: RRT-Connect + shortcutting with the YuMi checker, the path re-checks at 4x finer resolution",
          "[collision][plan]") {
  World w;
  w.add("work_table", Geometry::box(0.8, 1.2, 0.05), translation(0.55, 0, -0.125));
  w.add("tower", Geometry::box(0.08, 0.08, 0.3), translation(0.4, 0.15, 0.05));
  CheckerSettings s;
  s.resolution = 0.05;
  auto c = yumi_checker(Arm::left, w, s);
  const motion::JointSpace<7> space(c.robot().lower(), c.robot().upper());
  // two valid configurations on either side of the tower, drawn with a fixed seed
  Rng rng(21);
  auto draw = [&](double ymin, double ymax) {
    for (int attempt = 0; attempt < 200000; ++attempt) {
      YumiArm::Config q;
      for (int i = 0; i < 7; ++i) q[i] = rng.uniform(c.robot().lower()[i], c.robot().upper()[i]);
      const Vec3 p = c.tcp_pose(q).translation();
      if (p.x() > 0.25 && p.z() > -0.05 && p.z() < 0.25 && p.y() > ymin && p.y() < ymax && c.is_valid(q)) return q;
    }
    FAIL("no valid configuration in the region");
    return YumiArm::Config(YumiArm::Config::Zero());
  };
  const YumiArm::Config start = draw(0.25, 0.5), goal = draw(-0.1, 0.05);
  motion::RrtConnect<motion::JointSpace<7>, RobotChecker<YumiArm>> planner(space, c);
  c.reset_counters();
  auto res = planner.solve(motion::make_problem(start, goal), Budget::of_seconds(20.0), 7);
  REQUIRE(res.status == Status::solved);
  REQUIRE(res.path.size() >= 2);
  CHECK(res.path.front() == start);
  CHECK(res.path.back() == goal);
  CHECK(res.stats.checks > 0);
  CHECK(res.stats.checks == c.checks());
  motion::SimplifySettings ss;
  (void)motion::simplify_path(space, c, res.path, ss);
  CHECK(res.path.front() == start);
  CHECK(res.path.back() == goal);
  // independent checker at a quarter of the resolution, FCL narrowphase (the reference)
  CheckerSettings fine = s;
  fine.resolution = s.resolution / 4;
  fine.narrowphase = Narrowphase::fcl;
  auto check = yumi_checker(Arm::left, w, fine);
  CHECK(motion::is_path_valid(check, res.path));
  // and the same seed gives the same path
  auto c2 = yumi_checker(Arm::left, w, s);
  motion::RrtConnect<motion::JointSpace<7>, RobotChecker<YumiArm>> planner2(space, c2);
  auto res2 = planner2.solve(motion::make_problem(start, goal), Budget::of_seconds(20.0), 7);
  REQUIRE(res2.status == Status::solved);
  (void)motion::simplify_path(space, c2, res2.path, ss);
  CHECK(res2.path == res.path);
}
