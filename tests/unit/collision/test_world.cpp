// SPDX-License-Identifier: MIT
// Collision primitives, the world (broadphase + narrowphase) and scene files.
#include <catch2/catch.hpp>
#include <plankton/collision.hpp>

#include <cmath>

using namespace plankton;
using namespace plankton::collision;

namespace {
Pose at(double x, double y, double z) { return translation(x, y, z); }
std::string name(char prefix, int i) {
  std::string s(1, prefix);
  s.append(std::to_string(i));
  return s;
}
std::string error_id(const std::string& text) {
  try {
    (void)parse_scene(text);
  } catch (const InputError& e) {
    return e.id() + " @ " + e.location().field;
  }
  return "no error";
}
}  // namespace

TEST_CASE("boxes: touching, penetrating, separated by 1 mm (analytic and FCL narrowphase)", "[collision][known]") {
  for (auto mode : {Narrowphase::analytic, Narrowphase::fcl}) {
    const Body a(Geometry::box(1, 1, 1), at(0, 0, 0));
    const Body touching(Geometry::box(1, 1, 1), at(1.0, 0, 0));
    const Body penetrating(Geometry::box(1, 1, 1), at(0.9, 0.2, 0));
    const Body gap(Geometry::box(1, 1, 1), at(1.001, 0, 0));
    CHECK(intersect(a, touching, mode));
    CHECK(intersect(a, penetrating, mode));
    CHECK_FALSE(intersect(a, gap, mode));
    CHECK(distance(a, gap, mode).distance == Approx(0.001).margin(1e-6));
    CHECK(distance(a, penetrating, mode).distance <= 0.0);
    // rotated by 45 degrees about z: the corner reaches sqrt(0.5) from the centre
    const Body rotated(Geometry::box(1, 1, 1), at(0.5 + std::sqrt(0.5) + 0.001, 0, 0) * rotation(Vec3::UnitZ(), M_PI / 4));
    CHECK_FALSE(intersect(a, rotated, mode));
    const Body rotated_in(Geometry::box(1, 1, 1), at(0.5 + std::sqrt(0.5) - 0.001, 0, 0) * rotation(Vec3::UnitZ(), M_PI / 4));
    CHECK(intersect(a, rotated_in, mode));
  }
}

TEST_CASE("capsule vs box and capsule vs capsule: known answers", "[collision][known]") {
  const Body table(Geometry::box(1.0, 1.0, 0.1), at(0, 0, -0.05));  // top face at z = 0
  // vertical capsule, radius 0.05, cap centres 0.2 apart: lowest point at z_c - 0.15
  CHECK_FALSE(intersect(table, Body(Geometry::capsule(0.05, 0.2), at(0.2, 0, 0.151))));
  CHECK(intersect(table, Body(Geometry::capsule(0.05, 0.2), at(0.2, 0, 0.149))));
  CHECK(distance(table, Body(Geometry::capsule(0.05, 0.2), at(0.2, 0, 0.16))).distance == Approx(0.01).margin(1e-5));
  // lying capsule (axis along x) just above the table
  const Pose lying = at(0, 0, 0.051) * rotation(Vec3::UnitY(), M_PI / 2);
  CHECK_FALSE(intersect(table, Body(Geometry::capsule(0.05, 0.4), lying)));
  // capsules crossing at right angles, 1 mm apart
  const Body c1(Geometry::capsule(0.05, 0.4), at(0, 0, 0));
  const Body c2(Geometry::capsule(0.05, 0.4), at(0.101, 0, 0) * rotation(Vec3::UnitX(), M_PI / 2));
  const Body c3(Geometry::capsule(0.05, 0.4), at(0.099, 0, 0) * rotation(Vec3::UnitX(), M_PI / 2));
  for (auto mode : {Narrowphase::analytic, Narrowphase::fcl}) {
    CHECK_FALSE(intersect(c1, c2, mode));
    CHECK(intersect(c1, c3, mode));
    CHECK(distance(c1, c2, mode).distance == Approx(0.001).margin(1e-5));
  }
  // sphere vs cap end
  CHECK(intersect(c1, Body(Geometry::sphere(0.1), at(0, 0, 0.349))));
  CHECK_FALSE(intersect(c1, Body(Geometry::sphere(0.1), at(0, 0, 0.351))));
  // cylinder: flat ends (a capsule of the same size would reach further)
  const Body cyl(Geometry::cylinder(0.05, 0.2), at(0, 0, 0));
  CHECK_FALSE(intersect(cyl, Body(Geometry::sphere(0.01), at(0, 0, 0.111))));
  CHECK(intersect(cyl, Body(Geometry::sphere(0.01), at(0, 0, 0.109))));
}

TEST_CASE("analytic swept-sphere narrowphase agrees with FCL on random pairs", "[collision][analytic]") {
  Rng rng(42);
  int hits = 0, disagreements = 0;
  for (int i = 0; i < 3000; ++i) {
    auto random_pose = [&] {
      const Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
      return pose_from_translation_quat(Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)), q);
    };
    auto random_geom = [&] {
      return rng.bernoulli(0.3) ? Geometry::sphere(rng.uniform(0.02, 0.1))
                                : Geometry::capsule(rng.uniform(0.02, 0.1), rng.uniform(0.0, 0.4));
    };
    const Body a(random_geom(), random_pose()), b(random_geom(), random_pose());
    const double d = distance(a, b, Narrowphase::analytic).distance;
    if (std::abs(d) < 1e-4) continue;  // too close to call for GJK's tolerance
    const bool ana = intersect(a, b, Narrowphase::analytic), ref = intersect(a, b, Narrowphase::fcl);
    hits += ana;
    disagreements += ana != ref;
    CHECK(ana == (d <= 0));
    if (d > 1e-3) CHECK(distance(a, b, Narrowphase::fcl).distance == Approx(d).margin(1e-4));
  }
  CHECK(disagreements == 0);
  CHECK(hits > 200);  // the sample covers both outcomes
}

TEST_CASE("cylinder pairs: the capsule bounds agree with FCL and decide most pairs", "[collision][analytic][cylinder]") {
  Rng rng(44);
  int hits = 0, decided = 0, disagreements = 0, n = 0;
  for (int i = 0; i < 4000; ++i) {
    auto random_pose = [&] {
      const Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
      return pose_from_translation_quat(Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)), q);
    };
    auto random_geom = [&](bool cylinder) {
      if (cylinder) return Geometry::cylinder(rng.uniform(0.02, 0.08), rng.uniform(0.02, 0.4));
      switch (rng.below(3)) {
        case 0: return Geometry::sphere(rng.uniform(0.02, 0.1));
        case 1: return Geometry::capsule(rng.uniform(0.02, 0.1), rng.uniform(0.0, 0.4));
        default: return Geometry::box(rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3));
      }
    };
    const Body a(random_geom(true), random_pose()), b(random_geom(rng.bernoulli(0.4)), random_pose());
    // the reference: FCL's distance (GJK); skip pairs too close to call for its tolerance
    const double d = distance(a, b, Narrowphase::fcl).distance;
    const bool ref = intersect(a, b, Narrowphase::fcl);
    if (ref ? false : d < 1e-4) continue;
    ++n;
    const int bound = collision::detail::cylinder_bounds(a, b);
    decided += bound >= 0;
    if (bound >= 0) CHECK((bound == 1) == ref);
    const bool ana = intersect(a, b, Narrowphase::analytic);
    CHECK(intersect(b, a, Narrowphase::analytic) == ana);  // symmetric
    hits += ana;
    disagreements += ana != ref;
  }
  CHECK(disagreements == 0);
  CHECK(hits > 200);               // both outcomes are covered
  CHECK(decided > n * 3 / 4);      // the bounds settle most pairs without GJK
}

TEST_CASE("analytic swept-sphere vs box agrees with FCL on random pairs", "[collision][analytic]") {
  Rng rng(43);
  int hits = 0, compared = 0;
  for (int i = 0; i < 4000; ++i) {
    auto random_pose = [&] {
      const Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
      return pose_from_translation_quat(Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)), q);
    };
    const Geometry g = rng.bernoulli(0.3) ? Geometry::sphere(rng.uniform(0.02, 0.1))
                                          : Geometry::capsule(rng.uniform(0.02, 0.1), rng.uniform(0.0, 0.4));
    const Body a(g, random_pose());
    const Body box(Geometry::box(rng.uniform(0.02, 0.4), rng.uniform(0.02, 0.4), rng.uniform(0.02, 0.4)), random_pose());
    const Pose inv = box.pose().inverse();
    const double seg = std::sqrt(collision::detail::segment_box_dist2(inv * a.segment_start(), inv * a.segment_end(),
                                                           box.geometry().half_extents));
    if (std::abs(seg - a.radius()) < 1e-4) continue;
    ++compared;
    const bool ana = intersect(a, box, Narrowphase::analytic), ref = intersect(a, box, Narrowphase::fcl);
    CHECK(ana == ref);
    CHECK(intersect(box, a, Narrowphase::analytic) == ana);  // symmetric
    hits += ana;
    // FCL (libccd GJK) distances carry ~1e-4 m of solver tolerance; the closed form is exact
    if (!ref) CHECK(seg - a.radius() == Approx(distance(a, box, Narrowphase::fcl).distance).margin(1e-3));
  }
  CHECK(compared > 3900);
  CHECK(hits > 300);
  CHECK(hits < compared - 300);
  // segment crossing a box face-to-face, parallel to an edge, and a point in a corner region
  CHECK(collision::detail::segment_box_dist2(Vec3(-2, 0, 0), Vec3(2, 0, 0), Vec3(1, 1, 1)) == 0.0);
  CHECK(collision::detail::segment_box_dist2(Vec3(-2, 2, 0), Vec3(2, 2, 0), Vec3(1, 1, 1)) == Approx(1.0));
  CHECK(collision::detail::segment_box_dist2(Vec3(2, 2, 2), Vec3(2, 2, 2), Vec3(1, 1, 1)) == Approx(3.0));
}

TEST_CASE("analytic box-box separating-axis test agrees with FCL on random pairs", "[collision][analytic]") {
  Rng rng(44);
  int hits = 0, compared = 0;
  for (int i = 0; i < 4000; ++i) {
    auto random_pose = [&] {
      const Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
      return pose_from_translation_quat(Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)), q);
    };
    const Body a(Geometry::box(rng.uniform(0.02, 0.4), rng.uniform(0.02, 0.4), rng.uniform(0.02, 0.4)), random_pose());
    const Body b(Geometry::box(rng.uniform(0.02, 0.4), rng.uniform(0.02, 0.4), rng.uniform(0.02, 0.4)), random_pose());
    const bool ref = intersect(a, b, Narrowphase::fcl);
    if (!ref && distance(a, b, Narrowphase::fcl).distance < 1e-4) continue;  // too close to call
    ++compared;
    CHECK(intersect(a, b, Narrowphase::analytic) == ref);
    hits += ref;
  }
  CHECK(compared > 3800);
  CHECK(hits > 300);
  CHECK(hits < compared - 300);
}

TEST_CASE("world: add, remove, take, set_pose, copy, distance with ids", "[collision][world]") {
  World w;
  w.add("table", Geometry::box(1.0, 1.0, 0.1), at(0, 0, -0.05));
  w.add("post", Geometry::cylinder(0.05, 0.5), at(0.4, 0.4, 0.25));
  w.add("ball", Geometry::sphere(0.05), at(-0.4, 0.4, 0.05));
  REQUIRE(w.size() == 3);
  CHECK_THROWS_AS(w.add("post", Geometry::sphere(1), Pose::Identity()), InputError);
  CHECK_THROWS_AS(w.add("bad", Geometry::box(0, 1, 1), Pose::Identity()), InputError);
  try {
    w.add("bad", Geometry::sphere(-1), Pose::Identity());
  } catch (const InputError& e) {
    CHECK(e.id() == "plankton.collision.invalid_geometry");
  }

  Body probe(Geometry::sphere(0.02), at(0.4, 0.4, 0.6));
  CHECK(w.first_hit(probe) == nullptr);
  probe.set_pose(at(0.4, 0.4, 0.51));
  REQUIRE(w.first_hit(probe) != nullptr);
  CHECK(w.first_hit(probe)->id == "post");
  probe.set_pose(at(0.0, 0.0, 0.01));
  REQUIRE(w.first_hit(probe) != nullptr);
  CHECK(w.first_hit(probe)->id == "table");

  probe.set_pose(at(0.0, 0.0, 0.3));
  const auto d = w.distance(probe, "probe");
  CHECK(d.b == "table");
  CHECK(d.a == "probe");
  CHECK(d.distance == Approx(0.28).margin(1e-5));

  // move the post under the probe, then take it away
  w.set_pose("post", at(0.0, 0.0, 0.25));
  REQUIRE(w.first_hit(probe) != nullptr);
  CHECK(w.first_hit(probe)->id == "post");
  CHECK_THROWS_AS(w.set_pose("nope", Pose::Identity()), InputError);

  World copy = w;  // independent: removing from the copy leaves w intact
  CHECK(copy.remove("post"));
  CHECK_FALSE(copy.remove("post"));
  CHECK(copy.first_hit(probe) == nullptr);
  CHECK(w.first_hit(probe) != nullptr);

  auto taken = w.take("post");
  REQUIRE(taken.has_value());
  CHECK(taken->id == "post");
  CHECK(w.first_hit(probe) == nullptr);
  w.add("post_again", std::move(taken->body));
  CHECK(w.first_hit(probe) != nullptr);
  CHECK(w.all_hits(probe) == std::vector<std::string>{"post_again"});

  World moved = std::move(w);
  CHECK(moved.first_hit(probe) != nullptr);
  CHECK(moved.ids() == std::vector<std::string>{"table", "ball", "post_again"});
}

TEST_CASE("world: broadphase finds the same hits as an exhaustive scan", "[collision][world]") {
  Rng rng(7);
  World w;
  for (int i = 0; i < 60; ++i) {
    const Pose p = at(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1)) * rotation(Vec3(rng.normal(), rng.normal(), rng.normal()), rng.uniform(0, 3));
    if (i % 3 == 0) w.add(name('b', i), Geometry::box(rng.uniform(0.02, 0.2), rng.uniform(0.02, 0.2), rng.uniform(0.02, 0.2)), p);
    else if (i % 3 == 1) w.add(name('c', i), Geometry::capsule(rng.uniform(0.01, 0.05), rng.uniform(0.05, 0.3)), p);
    else w.add(name('s', i), Geometry::sphere(rng.uniform(0.01, 0.1)), p);
  }
  int hit = 0;
  for (int k = 0; k < 500; ++k) {
    Body q(Geometry::capsule(0.03, 0.2), at(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1)) * rotation(Vec3(rng.normal(), rng.normal(), rng.normal()), 1.0));
    const bool broad = w.first_hit(q) != nullptr;
    const bool scan = !w.all_hits(q).empty();
    CHECK(broad == scan);
    hit += broad;
  }
  CHECK(hit > 20);
  CHECK(hit < 480);
}

TEST_CASE("scene JSON: round trip and known objects", "[collision][scene]") {
  const std::string text = R"({"objects": [
    {"id": "table", "shape": "box", "size": [1.2, 0.8, 0.05], "pose": [0.4, 0, -0.025, 0, 0, 0, 1]},
    {"id": "post", "shape": "cylinder", "radius": 0.03, "length": 0.4, "pose": [0.5, 0.3, 0.2, 0, 0, 0, 2]},
    {"id": "rod", "shape": "capsule", "radius": 0.02, "length": 0.3, "pose": [0.5, -0.3, 0.2, 0.7071068, 0, 0, 0.7071068]},
    {"id": "ball", "shape": "sphere", "radius": 0.05, "pose": [0.3, 0, 0.3, 0, 0, 0, 1]}]})";
  const Scene s = parse_scene(text);
  REQUIRE(s.objects.size() == 4);
  CHECK(s.objects[0].geometry.kind == ShapeKind::box);
  CHECK(s.objects[0].geometry.half_extents.isApprox(Vec3(0.6, 0.4, 0.025)));
  CHECK(s.objects[1].pose.linear().isApprox(Eigen::Matrix3d::Identity()));  // quaternion normalised
  CHECK(s.objects[2].geometry.kind == ShapeKind::capsule);
  CHECK(s.objects[2].pose.linear().col(2).isApprox(Vec3(0, -1, 0), 1e-6));  // rotated about x by 90 degrees
  const World w = s.to_world();
  CHECK(w.size() == 4);
  const Scene back = parse_scene(scene_to_json(scene_of(w)));
  REQUIRE(back.objects.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(back.objects[i].id == s.objects[i].id);
    CHECK(back.objects[i].pose.isApprox(s.objects[i].pose, 1e-9));
    CHECK(back.objects[i].geometry.radius == s.objects[i].geometry.radius);
  }
}

TEST_CASE("scene JSON: every malformed input names the field and a stable id", "[collision][scene]") {
  const std::string box = R"("shape": "box", "size": [1, 1, 1], "pose": [0, 0, 0, 0, 0, 0, 1])";
  CHECK(error_id("{\"objects\": [") == "plankton.scene.parse @ ");
  CHECK(error_id("[]") == "plankton.scene.type @ ");
  CHECK(error_id("{}") == "plankton.scene.missing_field @ .objects");
  CHECK(error_id(R"({"objects": 3})") == "plankton.scene.type @ objects");
  CHECK(error_id(R"({"objects": [], "extra": 1})") == "plankton.scene.unknown_field @ extra");
  CHECK(error_id(R"({"objects": [4]})") == "plankton.scene.type @ objects[0]");
  CHECK(error_id(R"({"objects": [{)" + box + "}]}") == "plankton.scene.missing_field @ objects[0].id");
  CHECK(error_id(R"({"objects": [{"id": 5, )" + box + "}]}") == "plankton.scene.type @ objects[0].id");
  CHECK(error_id(R"({"objects": [{"id": "a", )" + box + R"(}, {"id": "a", )" + box + "}]}") ==
        "plankton.scene.duplicate_id @ objects[1].id");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "cone", "pose": [0,0,0,0,0,0,1]}]})") ==
        "plankton.scene.unknown_shape @ objects[0].shape");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "box", "pose": [0,0,0,0,0,0,1]}]})") ==
        "plankton.scene.missing_field @ objects[0].size");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "box", "size": [1, 1], "pose": [0,0,0,0,0,0,1]}]})") ==
        "plankton.scene.type @ objects[0].size");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "box", "size": [1, -1, 1], "pose": [0,0,0,0,0,0,1]}]})") ==
        "plankton.scene.value @ objects[0].size[1]");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "box", "size": [1, "x", 1], "pose": [0,0,0,0,0,0,1]}]})") ==
        "plankton.scene.type @ objects[0].size[1]");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "sphere", "radius": 0, "pose": [0,0,0,0,0,0,1]}]})") ==
        "plankton.scene.value @ objects[0].radius");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "capsule", "radius": 0.1, "pose": [0,0,0,0,0,0,1]}]})") ==
        "plankton.scene.missing_field @ objects[0].length");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "cylinder", "radius": 0.1, "length": 0, "pose": [0,0,0,0,0,0,1]}]})") ==
        "plankton.scene.value @ objects[0].length");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "sphere", "radius": 0.1, "pose": [0,0,0,0,0,0]}]})") ==
        "plankton.scene.type @ objects[0].pose");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "sphere", "radius": 0.1, "pose": [0,0,0,0,0,0,0]}]})") ==
        "plankton.scene.value @ objects[0].pose");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "sphere", "radius": 0.1}]})") ==
        "plankton.scene.missing_field @ objects[0].pose");
  CHECK(error_id(R"({"objects": [{"id": "a", "shape": "sphere", "radius": 0.1, "size": [1,1,1], "pose": [0,0,0,0,0,0,1]}]})") ==
        "plankton.scene.unknown_field @ objects[0].size");
  // parse errors carry line and column
  try {
    (void)parse_scene("{\"objects\": [\n  {\"id\": \"a\",, }]}", "s.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.location().file == "s.json");
    CHECK(e.location().line == 2);
    CHECK(e.location().column > 1);
    CHECK(std::string(e.what()).rfind("s.json:2:", 0) == 0);
  }
  CHECK_THROWS_AS(load_scene("/nonexistent/scene.json"), InputError);
}
