// SPDX-License-Identifier: MIT
// RobotChecker on a small planar arm (SerialChain): world, self-collision, attached objects, counters,
// bisection order, analytic vs FCL narrowphase.
#include <catch2/catch.hpp>
#include <plankton/collision.hpp>
#include <plankton/kinematics/serial_chain.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace plankton;
using namespace plankton::collision;
using kinematics::JointType;
using kinematics::Shape;
using Chain3 = kinematics::SerialChain<3>;

namespace {

// Three revolute z joints at height 0.25 (links 0.4, 0.4, 0.3 along x, capsules r = 0.04), a finger at the TCP,
// a base box, and a fixed "cover" that overlaps the base (a rigid pair the checker must never test).
Chain3 planar_arm() {
  kinematics::ChainSpec s;
  s.base = "base";
  s.joints.push_back(kinematics::make_joint("j1", JointType::revolute, "base", "l1", Vec3(0, 0, 0.25), Vec3::Zero(), Vec3::UnitZ(), -3, 3, 1, 1));
  s.joints.push_back(kinematics::make_joint("j2", JointType::revolute, "l1", "l2", Vec3(0.4, 0, 0), Vec3::Zero(), Vec3::UnitZ(), -3, 3, 1, 1));
  s.joints.push_back(kinematics::make_joint("j3", JointType::revolute, "l2", "l3", Vec3(0.4, 0, 0), Vec3::Zero(), Vec3::UnitZ(), -3, 3, 1, 1));
  s.joints.push_back(kinematics::make_joint("jf", JointType::fixed, "l3", "finger", Vec3(0.3, 0, 0), Vec3::Zero()));
  s.joints.push_back(kinematics::make_joint("jm", JointType::fixed, "base", "mount", Vec3(0, 0, 0.05), Vec3::Zero()));
  s.joints.push_back(kinematics::make_joint("jc", JointType::fixed, "mount", "cover", Vec3(0, 0, 0.05), Vec3::Zero()));
  s.tcp_link = "l3";
  s.tcp_offset = translation(0.3, 0, 0);
  s.shapes.push_back({"base", Shape::box_from_aabb(Vec3(-0.1, -0.1, 0), Vec3(0.1, 0.1, 0.2))});
  s.shapes.push_back({"cover", Shape::sphere_at(Vec3(0, 0, 0), 0.05)});
  s.shapes.push_back({"l1", Shape::capsule_from_segment(Vec3(0, 0, 0), Vec3(0.4, 0, 0), 0.04)});
  s.shapes.push_back({"l2", Shape::capsule_from_segment(Vec3(0, 0, 0), Vec3(0.4, 0, 0), 0.04)});
  s.shapes.push_back({"l3", Shape::capsule_from_segment(Vec3(0, 0, 0), Vec3(0.3, 0, 0), 0.04)});
  s.shapes.push_back({"finger", Shape::sphere_at(Vec3(0, 0, 0), 0.02)});
  s.gripper_links = {"finger"};
  return Chain3(s);
}

World table_world() {
  World w;
  w.add("table", Geometry::box(0.7, 1.0, 0.1), translation(0.85, 0, 0.1));  // top at z = 0.15
  w.add("post", Geometry::cylinder(0.05, 0.3), translation(0.7, 0, 0.35));
  return w;
}

}  // namespace

TEST_CASE("RobotChecker models the motion layer's checker concepts", "[collision][checker]") {
  STATIC_REQUIRE(motion::MotionValidator<RobotChecker<Chain3>, Chain3::Config>);
  STATIC_REQUIRE(motion::CountingChecker<RobotChecker<Chain3>>);
}

TEST_CASE("RobotChecker: limits, world and self-collision with names", "[collision][checker]") {
  RobotChecker<Chain3> c(planar_arm(), table_world());
  CHECK(c.body_count() == 6);
  // the rigid base/cover pair overlaps but is never tested; adjacent pairs are allowed
  REQUIRE(c.static_collisions().size() == 1);
  CHECK(c.static_collisions()[0] == std::pair<std::string, std::string>{"base", "cover"});
  CHECK(c.self_pair_count() > 0);

  const Chain3::Config straight(0, 0, 0), sideways(M_PI / 2, 0, 0), folded(0, 2.6, 2.6), outside(3.5, 0, 0);
  CHECK_FALSE(c.is_valid(straight));  // the arm along x runs into the post
  auto r = c.explain(straight);
  CHECK(r.violation == Violation::world);
  CHECK(r.b == "post");
  CHECK(r.describe() == r.a + " vs post");

  CHECK(c.is_valid(sideways));
  CHECK(c.explain(sideways).valid());

  CHECK_FALSE(c.is_valid(folded));  // l3 folds back over l1
  r = c.explain(folded);
  CHECK(r.violation == Violation::self);
  CHECK(((r.a == "l1" && r.b == "l3") || (r.a == "l3" && r.b == "l1") || (r.a == "l1" && r.b == "finger") || (r.a == "finger" && r.b == "l1")));

  CHECK_FALSE(c.is_valid(outside));
  r = c.explain(outside);
  CHECK(r.violation == Violation::joint_limits);
  CHECK(r.a == "j1");

  // remove the post: straight is free; world version changes are seen
  REQUIRE(c.world().remove("post"));
  CHECK(c.is_valid(straight));
  c.world().add("post", Geometry::cylinder(0.05, 0.3), translation(0.7, 0, 0.35));
  CHECK_FALSE(c.is_valid(straight));

  // clearance: sideways, nearest world object and a positive distance
  const auto d = c.clearance(sideways);
  CHECK(d.distance > 0);
  CHECK((d.b == "post" || d.b == "table"));
  CHECK(c.clearance(straight).distance <= 0);
  CHECK(c.self_clearance(sideways).distance > 0);
  CHECK(c.self_clearance(folded).distance <= 0);
}

TEST_CASE("RobotChecker: a static link colliding with the world invalidates every state (cached per world version)",
          "[collision][checker]") {
  RobotChecker<Chain3> c(planar_arm(), World{});
  const Chain3::Config q(M_PI / 2, 0, 0);
  CHECK(c.is_valid(q));
  c.world().add("crate", Geometry::box(0.1, 0.1, 0.1), translation(0.12, 0, 0.1));  // touches the base
  CHECK_FALSE(c.is_valid(q));
  CHECK_FALSE(c.is_valid(q));  // cached answer
  CHECK(c.explain(q).a == "base");
  c.world().set_pose("crate", translation(-1, -1, 0.05));
  CHECK(c.is_valid(q));
}

TEST_CASE("RobotChecker: link padding keeps a clearance from the world, held objects and static links stay unpadded",
          "[collision][checker][padding]") {
  // the arm straight along -y at the post's height: l1..l3 capsules (r = 0.04) end at y = -1.1 - 0.04 (finger
  // sphere: -1.1 - 0.02); a box whose face is 5 mm beyond the arm's end
  const Chain3::Config q(-M_PI / 2, 0, 0);
  World w;
  w.add("wall", Geometry::box(0.2, 0.1, 0.2), translation(0, -1.14 - 0.005 - 0.05, 0.25));
  RobotChecker<Chain3> plain(planar_arm(), w);
  CHECK(plain.is_valid(q));
  CheckerSettings pad;
  pad.link_padding = 0.006;  // more than the 5 mm gap
  RobotChecker<Chain3> padded(planar_arm(), w, pad);
  CHECK_FALSE(padded.is_valid(q));
  CHECK(padded.explain(q).b == "wall");
  CHECK(padded.clearance(q).distance <= 0);
  CHECK(plain.clearance(q).distance == Approx(0.005).margin(1e-6));
  // self-collision uses the unpadded shapes: same pairs, same answers
  CHECK(padded.self_pair_count() == plain.self_pair_count());
  CHECK(padded.self_clearance(q).distance == Approx(plain.self_clearance(q).distance));
  pad.link_padding = 0.004;  // less than the gap
  RobotChecker<Chain3> padded4(planar_arm(), w, pad);
  CHECK(padded4.is_valid(q));
  // the base never moves: not padded (a crate 2 mm from it does not invalidate states)
  pad.link_padding = 0.006;
  RobotChecker<Chain3> base_check(planar_arm(), World{}, pad);
  base_check.world().add("crate", Geometry::box(0.1, 0.1, 0.1), translation(0.152, 0, 0.05));
  CHECK(base_check.is_valid(Chain3::Config(M_PI / 2, 0, 0)));
  // a held object is checked as it is: a plank 2 mm above the table stays valid with 6 mm of link padding
  RobotChecker<Chain3> held(planar_arm(), World{}, pad);
  held.world().add("table", Geometry::box(0.2, 0.2, 0.1), translation(0, -1.0, 0.05));  // top at z = 0.1
  const Pose tcp = held.tcp_pose(q);
  held.attach("plank", Geometry::box(0.05, 0.05, 0.02), tcp.inverse() * translation(0, -1.0, 0.1 + 0.002 + 0.01));
  CHECK(held.is_valid(q));
  held.remove_attached("plank");
  held.attach("plank", Geometry::box(0.05, 0.05, 0.02), tcp.inverse() * translation(0, -1.0, 0.1 - 0.002 + 0.01));
  CHECK_FALSE(held.is_valid(q));
  // bad padding is an input error
  pad.link_padding = -0.001;
  CHECK_THROWS_AS(RobotChecker<Chain3>(planar_arm(), World{}, pad), InputError);
}

TEST_CASE("Geometry::inflated grows every primitive by the margin (and shrinks with a negative one)", "[collision][geometry]") {
  const Geometry b = Geometry::box(0.2, 0.1, 0.05).inflated(0.01);
  CHECK(b.half_extents.isApprox(Vec3(0.11, 0.06, 0.035)));
  CHECK(Geometry::sphere(0.1).inflated(0.01).radius == Approx(0.11));
  const Geometry c = Geometry::capsule(0.02, 0.3).inflated(0.005);
  CHECK(c.radius == Approx(0.025));
  CHECK(c.length == Approx(0.3));  // cap centres stay put
  const Geometry y = Geometry::cylinder(0.02, 0.3).inflated(0.005);
  CHECK(y.radius == Approx(0.025));
  CHECK(y.length == Approx(0.31));
  CHECK(Geometry::box(0.01, 0.01, 0.01).inflated(-0.01).half_extents.isZero());  // clamped at 0
}

TEST_CASE("RobotChecker: attached plank vs table, robot and gripper, attach/detach as a plan proceeds",
          "[collision][checker][attached]") {
  World w = table_world();
  REQUIRE(w.remove("post"));
  RobotChecker<Chain3> c(planar_arm(), std::move(w));
  const Chain3::Config over_table(0, 0, 0), sideways(M_PI / 2, 0, 0);
  REQUIRE(c.is_valid(over_table));
  REQUIRE(c.is_valid(sideways));

  // a plank hanging 9 cm below the TCP: its bottom at z = 0.14, 1 cm into the table top when over it
  c.attach("plank", Geometry::box(0.2, 0.04, 0.04), translation(0, 0, -0.09));
  CHECK_FALSE(c.is_valid(over_table));
  auto r = c.explain(over_table);
  CHECK(r.violation == Violation::attached);
  CHECK(r.a == "plank");
  CHECK(r.b == "table");
  CHECK(c.is_valid(sideways));
  CHECK(c.clearance(over_table).distance <= 1e-9);

  // ignoring the table for this plank (lifting it off its support)
  CHECK(c.remove_attached("plank"));
  c.attach("plank", Geometry::box(0.2, 0.04, 0.04), translation(0, 0, -0.09), {"table"});
  CHECK(c.is_valid(over_table));
  CHECK(c.remove_attached("plank"));

  // a plank through the gripper (finger + TCP link) is fine; one long enough to reach l2 is not
  c.attach("short", Geometry::box(0.2, 0.04, 0.04), Pose::Identity());
  CHECK(c.is_valid(sideways));
  CHECK(c.remove_attached("short"));
  c.attach("long", Geometry::box(0.9, 0.04, 0.04), Pose::Identity());
  r = c.explain(sideways);
  CHECK(r.violation == Violation::attached);
  CHECK(r.a == "long");
  CHECK(r.b == "l2");
  CHECK_THROWS_AS(c.attach("long", Geometry::sphere(0.1), Pose::Identity()), InputError);
  CHECK(c.remove_attached("long"));
  CHECK_FALSE(c.remove_attached("long"));

  // pick a world plank up at one configuration, carry it, release it: it becomes an obstacle
  const Pose tcp = c.tcp_pose(sideways);
  c.world().add("p1", Geometry::box(0.2, 0.04, 0.04), tcp * translation(0, 0, -0.05));
  CHECK_FALSE(c.is_valid(sideways));  // the plank sits in the gripper and touches l3... no: l3 is above it
  CHECK(c.explain(sideways).b == "p1");
  c.attach_from_world("p1", sideways);
  CHECK_FALSE(c.world().contains("p1"));
  REQUIRE(c.attached().size() == 1);
  CHECK(c.attached()[0].tcp_T_object.isApprox(translation(0, 0, -0.05), 1e-9));
  CHECK(c.is_valid(sideways));
  const Chain3::Config place(M_PI / 2 + 0.6, 0, 0);
  CHECK(c.is_valid(place));
  CHECK(c.detach("p1", place));
  CHECK(c.world().contains("p1"));
  CHECK(c.attached().empty());
  CHECK_FALSE(c.is_valid(place));  // the released plank is where the gripper is
  CHECK(c.world().find("p1")->body.pose().isApprox(c.tcp_pose(place) * translation(0, 0, -0.05), 1e-9));
  CHECK_THROWS_AS(c.attach_from_world("nope", place), InputError);
  CHECK_FALSE(c.detach("nope", place));
}

TEST_CASE("RobotChecker: motion checks count states and visit them in bisection order", "[collision][checker][motion]") {
  World w;
  w.add("ball", Geometry::sphere(0.02), translation(0, 0.8, 0.25));  // on the arm when it points along +y
  CheckerSettings s;
  s.resolution = 0.01;
  RobotChecker<Chain3> c(planar_arm(), std::move(w), s);
  const Chain3::Config a(M_PI / 2 - 0.5, 0, 0), b(M_PI / 2 + 0.5, 0, 0);
  REQUIRE(c.is_valid(a));
  REQUIRE(c.is_valid(b));
  const std::int64_t n = motion::segment_steps(a, b, s.resolution);
  REQUIRE(n == 100);
  // which interior states collide (brute force), and where the first of them is in bisection order
  std::vector<bool> bad(static_cast<std::size_t>(n), false);
  for (std::int64_t i = 1; i < n; ++i) bad[static_cast<std::size_t>(i)] = !c.is_valid(a + (b - a) * (double(i) / double(n)));
  std::int64_t first_linear = 0;
  for (std::int64_t i = 1; i < n && !first_linear; ++i)
    if (bad[static_cast<std::size_t>(i)]) first_linear = i;
  REQUIRE(first_linear > 0);
  std::int64_t visited = 0;
  (void)motion::for_each_bisection_index(n, [&](std::int64_t i) {
    ++visited;
    return !bad[static_cast<std::size_t>(i)];
  });
  c.reset_counters();
  CHECK_FALSE(c.is_motion_valid(a, b));
  CHECK(c.counters().motions == 1);
  CHECK(c.counters().motion_rejections == 1);
  CHECK(c.checks() == static_cast<std::uint64_t>(1 + visited));  // b first, then bisection order
  CHECK(c.checks() < static_cast<std::uint64_t>(1 + first_linear));  // finds it sooner than a linear sweep
  // a free segment checks b and all n - 1 interior states
  c.reset_counters();
  const Chain3::Config a2(-M_PI / 2 - 0.3, 0, 0), b2(-M_PI / 2 + 0.3, 0, 0);
  CHECK(c.is_motion_valid(a2, b2));
  CHECK(c.checks() == static_cast<std::uint64_t>(motion::segment_steps(a2, b2, s.resolution)));
  CHECK(c.counters().motion_rejections == 0);
  // coarser resolution: fewer checks
  c.set_resolution(0.1);
  c.reset_counters();
  CHECK(c.is_motion_valid(a2, b2));
  CHECK(c.checks() == static_cast<std::uint64_t>(motion::segment_steps(a2, b2, 0.1)));
  CHECK(c.checks() < 10);
}

TEST_CASE("RobotChecker: analytic and FCL narrowphase agree on random configurations", "[collision][checker][analytic]") {
  World w = table_world();
  w.add("ball", Geometry::sphere(0.05), translation(-0.5, 0.3, 0.25));
  w.add("rod", Geometry::capsule(0.03, 0.4), translation(0.2, -0.6, 0.25) * rotation(Vec3::UnitX(), M_PI / 2));
  RobotChecker<Chain3> ana(planar_arm(), w);
  CheckerSettings fs;
  fs.narrowphase = Narrowphase::fcl;
  RobotChecker<Chain3> ref(planar_arm(), w, fs);
  Rng rng(3);
  int valid = 0, compared = 0;
  for (int k = 0; k < 2000; ++k) {
    const Chain3::Config q(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    // signed where analytic (swept spheres), 0 for FCL pairs in contact: skip near-contact and FCL-contact cases
    const double margin = std::min(std::abs(ana.clearance(q).distance), std::abs(ana.self_clearance(q).distance));
    if (margin < 1e-4) continue;
    ++compared;
    const bool va = ana.is_valid(q), vr = ref.is_valid(q);
    CHECK(va == vr);
    valid += va;
  }
  CHECK(compared > 1000);
  CHECK(valid > 100);
  CHECK(valid < compared - 100);
  // a copy is independent of the original
  RobotChecker<Chain3> copy = ana;
  copy.world().clear();
  CHECK(copy.is_valid(Chain3::Config(0, 0, 0)));
  CHECK_FALSE(ana.is_valid(Chain3::Config(0, 0, 0)));
}

TEST_CASE("RobotChecker: the hot path (last-witness test, flat world AABBs) answers as explain() does, also after world edits",
          "[collision][checker]") {
  RobotChecker<Chain3> c(planar_arm(), table_world());
  Rng rng(21);
  int invalid = 0, compared = 0;
  auto sweep = [&](int n) {
    Chain3::Config q(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    for (int k = 0; k < n; ++k) {
      // small steps (a witness pair stays relevant) with an occasional jump
      const double step = k % 17 == 0 ? 3.0 : 0.15;
      for (int i = 0; i < 3; ++i) q[i] = std::clamp(q[i] + rng.uniform(-step, step), -3.0, 3.0);
      const bool hot = c.is_valid(q);
      const StateReport r = c.explain(q);
      INFO(r.describe());
      CHECK(hot == r.valid());
      invalid += !hot;
      ++compared;
    }
  };
  sweep(600);
  c.world().remove("post");  // a witness may point at it
  sweep(300);
  c.world().add("post2", Geometry::cylinder(0.06, 0.4), translation(0.5, 0.3, 0.35));
  c.world().set_pose("table", translation(0.85, 0, 0.05));
  sweep(300);
  World many;  // more objects than World::linear_threshold: the FCL tree path
  for (int i = 0; i < 40; ++i)
    many.add(std::to_string(100 + i), Geometry::sphere(0.05), translation(rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), 0.25));
  c.world() = many;  // assignment: cached world data must be dropped
  sweep(600);
  c.world() = World{};
  sweep(100);
  CHECK(invalid > 100);
  CHECK(invalid < compared - 100);
}
