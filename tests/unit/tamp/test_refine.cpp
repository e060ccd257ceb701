// SPDX-License-Identifier: MIT
// Refinement of one transfer on a small structure: success updates the world; failures are classified for
// error-guided replanning (unreachable, obstructed by a named placed plank).
#include <catch2/catch.hpp>

#include <plankton/tamp.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <set>
#include <string>

using namespace plankton;
using namespace plankton::tamp;

namespace {

struct Fixture {
  RobotSetup<kinematics::Fetch> setup = fetch_setup();
  WorkScene scene = default_scene(SceneLayout::fetch());
  RefineSettings settings{};
  RefineWorld<kinematics::Fetch> world{setup, scene, settings};
  keva::PlankSize plank{};

  TransferRequest<kinematics::Fetch> request(const Pose& target) {
    world.add({"p1@station", plank_geometry(plank), scene.stations[0].plank_pose, false});
    TransferRequest<kinematics::Fetch> r;
    r.group = 0;
    r.plank = "p1";
    r.station_item = "p1@station";
    r.station_pose = scene.stations[0].plank_pose;
    r.target = target;
    r.start = setup.groups[0].home;
    r.seed = 3;
    return r;
  }
  Pose table_target(double x, double y) const {
    return Placement{x, y, 0.4}.pose(scene.surface.z) * translation(0, 0, plank.thickness / 2);
  }
};

}  // namespace

TEST_CASE("refine_transfer: a plank from the station to the table", "[tamp][refine]") {
  Fixture f;
  const auto req = f.request(f.table_target(0.62, 0.0));
  BudgetClock clock = Budget::of_seconds(30).start();
  TransferFailure why;
  const auto plan = refine_transfer(f.world, f.setup, f.plank, req, f.settings, clock, why);
  INFO(why.detail);
  REQUIRE(plan);
  REQUIRE(why.kind == TransferFailure::Kind::none);
  for (const auto* path : {&plan->transit, &plan->approach, &plan->lift, &plan->transfer, &plan->down, &plan->retreat})
    REQUIRE(path->size() >= 2);
  // the phases connect
  REQUIRE((plan->transit.front() - req.start).norm() < 1e-12);
  REQUIRE((plan->transit.back() - plan->approach.front()).norm() < 1e-12);
  REQUIRE((plan->approach.back() - plan->lift.front()).norm() < 1e-12);
  REQUIRE((plan->lift.back() - plan->transfer.front()).norm() < 1e-12);
  REQUIRE((plan->transfer.back() - plan->down.front()).norm() < 1e-12);
  REQUIRE((plan->down.back() - plan->retreat.front()).norm() < 1e-12);
  // the plank is held at the station pose and released at its target (modulo the box symmetry)
  const auto& m = f.setup.groups[0].model;
  REQUIRE(translation_distance(held_object_pose(m.tcp(plan->approach.back()), plan->grasp), req.station_pose) < 1e-5);
  const Pose released = held_object_pose(m.tcp(plan->down.back()), plan->grasp);
  REQUIRE(translation_distance(released, req.target) < 1e-5);
  REQUIRE(box_rotation_distance(released, req.target) < 1e-5);
  // world update: off the station, onto the table as an obstacle that can be blamed
  REQUIRE_FALSE(f.world.contains("p1@station"));
  REQUIRE(f.world.contains("p1"));
  bool placed = false;
  for (const auto& it : f.world.items()) placed = placed || (it.id == "p1" && it.placed_plank);
  REQUIRE(placed);
}

TEST_CASE("refine_transfer: failures are classified for the abstract model", "[tamp][refine]") {
  SECTION("a target out of reach is unreachable") {
    Fixture f;
    const auto req = f.request(translation(2.5, 0, 0.75));
    BudgetClock clock = Budget::of_seconds(30).start();
    TransferFailure why;
    REQUIRE_FALSE(refine_transfer(f.world, f.setup, f.plank, req, f.settings, clock, why));
    REQUIRE(why.kind == TransferFailure::Kind::unreachable);
    REQUIRE(f.world.contains("p1@station"));  // nothing changed
    REQUIRE_FALSE(f.world.contains("p1"));
  }
  SECTION("placed planks caging the target obstruct it, and are named") {
    Fixture f;
    const Pose target = f.table_target(0.62, 0.0);
    const keva::PlankSize& P = f.plank;
    // a roof and four walls of placed planks around the target
    auto wall = [&](const std::string& id, double sx, double sy, double sz, const Vec3& at) {
      f.world.add({id, collision::Geometry::box(sx, sy, sz), target * translation(at.x(), at.y(), at.z()), true});
    };
    wall("roof", 0.20, 0.12, 0.006, Vec3(0, 0, P.thickness / 2 + 0.006));
    wall("wall_px", 0.006, 0.12, 0.04, Vec3(P.length / 2 + 0.006, 0, 0.015));
    wall("wall_nx", 0.006, 0.12, 0.04, Vec3(-P.length / 2 - 0.006, 0, 0.015));
    wall("wall_py", 0.20, 0.006, 0.04, Vec3(0, P.width / 2 + 0.006, 0.015));
    wall("wall_ny", 0.20, 0.006, 0.04, Vec3(0, -P.width / 2 - 0.006, 0.015));
    const auto req = f.request(target);
    BudgetClock clock = Budget::of_seconds(30).start();
    TransferFailure why;
    REQUIRE_FALSE(refine_transfer(f.world, f.setup, f.plank, req, f.settings, clock, why));
    INFO(why.detail);
    REQUIRE(why.kind == TransferFailure::Kind::obstructed);
    const std::set<std::string> cage{"roof", "wall_px", "wall_nx", "wall_py", "wall_ny"};
    REQUIRE(cage.count(why.blocker) == 1);
  }
  SECTION("an exhausted budget is reported as such") {
    Fixture f;
    const auto req = f.request(f.table_target(0.62, 0.0));
    BudgetClock clock = Budget::of_seconds(0).start();
    TransferFailure why;
    REQUIRE_FALSE(refine_transfer(f.world, f.setup, f.plank, req, f.settings, clock, why));
    REQUIRE(why.kind == TransferFailure::Kind::budget);
  }
}

// Issue 17: in MuJoCo a carried plank that passes a placed plank closer than the planner checked pushes it (the
// carried plank is driven rigidly): spiral-tower:24 on Fetch, seed 1, knocked p5 by 2.30 mm when the transfer was
// checked with the held plank 0.5 mm *smaller* per side (`plank_margin`, meant for the touching contacts of a
// put-down). The transfer motion must keep the carried plank clear of placed planks. The test plans a transfer in
// free space, puts a placed block 0.2 mm into the carried plank's sweep (under its lowest corner in the middle of
// the longest transfer segment), plans again with the same seed, and measures the new transfer's closest approach
// to it at a resolution five times finer than the planner's, with the plank at its full size. A transfer checked
// with the shrunk plank keeps the old path and overlaps by 0.2 mm.
namespace {

/// Closest approach of the full-size carried plank to `placed` along `path` (checked every `step` rad).
template <class M>
double carried_clearance(const M& m, const std::vector<typename M::Config>& path, const BoxGrasp& grasp,
                         const keva::PlankSize& plank, const collision::World& placed, double step) {
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const auto n = std::max<std::int64_t>(1, motion::segment_steps(path[i], path[i + 1], step));
    for (std::int64_t k = 0; k <= n; ++k) {
      const auto q = (path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / static_cast<double>(n))).eval();
      const collision::Body carried(plank_geometry(plank), held_object_pose(m.tcp(q), grasp));
      closest = std::min(closest, placed.distance(carried, "p1").distance);
    }
  }
  return closest;
}

}  // namespace

TEST_CASE("refine_transfer: the carried plank keeps clear of placed planks in the transfer (issue 17)", "[tamp][refine]") {
  Fixture free_space;
  const Pose target = free_space.table_target(0.62, 0.0);
  BudgetClock clock = Budget::of_seconds(30).start();
  TransferFailure why;
  const auto first = refine_transfer(free_space.world, free_space.setup, free_space.plank, free_space.request(target),
                                     free_space.settings, clock, why);
  INFO(why.detail);
  REQUIRE(first);
  // the lowest corner of the carried plank in the middle of the longest transfer segment
  const auto& m = free_space.setup.groups[0].model;
  const auto& tr = first->transfer;
  std::size_t longest = 0;
  for (std::size_t i = 0; i + 1 < tr.size(); ++i)
    if ((tr[i + 1] - tr[i]).norm() > (tr[longest + 1] - tr[longest]).norm()) longest = i;
  const auto mid = ((tr[longest] + tr[longest + 1]) / 2).eval();
  const Pose carried = held_object_pose(m.tcp(mid), first->grasp);
  const keva::PlankSize& P = free_space.plank;
  Vec3 low(0, 0, std::numeric_limits<double>::infinity());
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner = carried * Vec3((c & 1 ? 0.5 : -0.5) * P.length, (c & 2 ? 0.5 : -0.5) * P.width, (c & 4 ? 0.5 : -0.5) * P.thickness);
    if (corner.z() < low.z()) low = corner;
  }
  // a placed block (10 mm cube: it reaches only that corner, not the fingers) whose top is 0.2 mm above it
  const collision::Geometry obstacle = collision::Geometry::box(0.01, 0.01, 0.01);
  const Pose obstacle_pose = translation(low.x(), low.y(), low.z() + 0.0002 - 0.005);
  collision::World placed;
  placed.add("p0", obstacle, obstacle_pose);
  REQUIRE(carried_clearance(m, tr, first->grasp, P, placed, free_space.settings.resolution / 5) <= 0);

  Fixture f;
  f.world.add({"p0", obstacle, obstacle_pose, true});
  const auto plan = refine_transfer(f.world, f.setup, f.plank, f.request(target), f.settings, clock, why);
  REQUIRE(plan);
  const double closest = carried_clearance(m, plan->transfer, plan->grasp, P, placed, f.settings.resolution / 5);
  INFO("closest approach of the carried plank to the placed one: " << closest * 1e3 << " mm");
  // the planner keeps obstacle_margin (1 mm) at its check points; between them the plank may come a little closer
  CHECK(closest > 0.5 * f.settings.obstacle_margin);
}
