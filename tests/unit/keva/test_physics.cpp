// SPDX-License-Identifier: MIT
// Contacts, supports, settling, interpenetration and static stability (COM test + GLPK LP), build orders.
#include <catch2/catch.hpp>

#include <plankton/keva.hpp>

#include "support.hpp"

using namespace plankton::keva;
using plankton::InputError;
using plankton::Vec3;

namespace {

const PlankSize P = PlankSize::lab();
const double T = P.thickness, L = P.length;

/// A flat base plank S on the table, a flat plank X on it shifted along x by `shift` (its far end overhangs).
Structure cantilever(double shift) {
  Structure s;
  s.name = "cantilever";
  s.add("base", Orientation::horizontal, 0.0, {0, 0, T / 2});
  s.add("arm", Orientation::horizontal, 0.0, {shift, 0, 1.5 * T});
  return s;
}

/// The arm (COM over the base) with a load on its far end and, optionally, a counterweight on its near end.
Structure loaded_arm(bool counterweight) {
  Structure s = cantilever(0.05);
  s.add("load", Orientation::horizontal, 1.5707963267948966, {0.1, 0, 2.5 * T});
  if (counterweight) s.add("counter", Orientation::horizontal, 1.5707963267948966, {0.0, 0, 2.5 * T});
  return s;
}

}  // namespace

TEST_CASE("keva: contact polygons and supports", "[keva][physics]") {
  const Structure pi = make_structure("pi");
  const Analysis a = analyse(pi);
  int table = 0, planks = 0;
  for (const auto& c : a.contacts) {
    if (c.below < 0) {
      ++table;
      CHECK(c.area == Approx(P.width * P.thickness));  // a leg stands on its end face
    } else {
      ++planks;
      CHECK(c.above == 2);
      CHECK(c.area == Approx(P.width * P.thickness));  // the top rests on the legs' end faces
      CHECK(c.z == Approx(P.length));
    }
  }
  CHECK(table == 2);
  CHECK(planks == 2);
  // a crossing in the spiral tower is a parallelogram, not an axis-aligned rectangle
  const Structure sp = make_structure("spiral-tower:4:20deg");
  const Analysis as = analyse(sp);
  for (const auto& c : as.contacts)
    if (c.below >= 0) {
      CHECK(c.polygon.size() == 4);
      CHECK(c.area == Approx(P.thickness * P.thickness / std::sin((90.0 + 20.0) * 3.14159265358979323846 / 180.0)).epsilon(1e-6));
    }
}

TEST_CASE("keva: settling bridges gaps, reports them and rests on z = 0", "[keva][physics]") {
  Structure s = make_structure("tower:6");
  // lift everything 20 mm, open a 1 mm gap under layer 2 and 0.8 mm under layer 3 (and keep the tilt small)
  for (std::size_t i = 0; i < s.count(); ++i) {
    double dz = 0.02;
    if (i >= 2) dz += 0.001;
    if (i >= 4) dz += 0.0008;
    s.planks[i].pose.translation().z() += dz;
  }
  CHECK_THROWS_WITH(analyse(s), Catch::Contains("structure.floating"));
  const SettleReport r = settle(s);
  CHECK(r.shift == Approx(-0.02));
  REQUIRE(r.gaps.size() == 4);
  for (const auto& g : r.gaps) CHECK((g.gap == Approx(0.001) || g.gap == Approx(0.0008)));
  const Analysis a = analyse(s);
  CHECK(a.gaps.empty());
  CHECK(a.layers.size() == 3);
  // a 2 mm gap exceeds the default 1.5 mm tolerance, but not a 3 mm one
  Structure f = make_structure("tower:4");
  for (std::size_t i = 2; i < 4; ++i) f.planks[i].pose.translation().z() += 0.002;
  CHECK_THROWS_WITH(settle(f), Catch::Contains("'p3' floats") || Catch::Contains("'p4' floats"));
  ValidationOptions loose;
  loose.gap_tolerance = 0.003;
  Structure g = f;
  CHECK_NOTHROW(settle(g, loose));
  CHECK(analyse(f, loose).gaps.size() == 4);  // unsettled: both planks bridged onto both supports
}

TEST_CASE("keva: interpenetration tolerance", "[keva][physics]") {
  Structure s;
  s.add("a", Orientation::sideways, 0.0, {0, 0, P.width / 2});
  s.add("b", Orientation::sideways, 0.0, {0, T - 0.00005, P.width / 2});  // 0.05 mm overlap side by side
  CHECK_NOTHROW(analyse(s));
  ValidationOptions strict;
  strict.penetration_tolerance = 0.00001;
  try {
    (void)analyse(s, strict);
    FAIL("no overlap reported");
  } catch (const InputError& e) {
    CHECK(e.id() == "plankton.keva.structure.overlap");
    CHECK_THAT(e.message(), Catch::Contains("'a' and 'b'") && Catch::Contains("0.050 mm"));
  }
}

TEST_CASE("keva: a lone cantilever tips, its counterweight holds it", "[keva][physics][stability]") {
  // arm shifted by 70 mm: its centre lies 11 mm beyond the base's end
  const Structure lone = cantilever(0.07);
  const Analysis al = analyse(lone);
  const StabilityResult r = check_stability(lone, al);
  CHECK_FALSE(r.stable);
  CHECK(r.reason == Instability::com_outside);
  REQUIRE(r.plank);
  CHECK(lone.planks[*r.plank].name == "arm");
  CHECK(r.com_excess == Approx(0.07 - L / 2).margin(1e-9));
  // the LP alone reaches the same verdict
  StabilityOptions lp_only;
  lp_only.com_check = false;
  const StabilityResult r2 = check_stability(lone, al, lp_only);
  CHECK_FALSE(r2.stable);
  CHECK(r2.reason == Instability::no_equilibrium);
  // a counterweight on the arm's back end brings the centre of mass back over the base
  Structure held = lone;
  held.add("counter", Orientation::horizontal, 1.5707963267948966, {0.07 - L / 2 + P.width / 2, 0, 2.5 * T});
  const Analysis ah = analyse(held);
  CHECK(check_stability(held, ah).stable);
  CHECK(check_stability(held, ah, lp_only).stable);
  // an arm whose centre is over the base stands alone
  CHECK(check_stability(cantilever(0.05), analyse(cantilever(0.05))).stable);
}

TEST_CASE("keva: intermediate stages of a build order, repair puts the counterweight first", "[keva][physics][stability]") {
  const Structure tipping = loaded_arm(false);
  CHECK_FALSE(check_stability(tipping, analyse(tipping)).stable);
  const Structure s = loaded_arm(true);  // base 0, arm 1, load 2, counter 3
  const Analysis a = analyse(s);
  REQUIRE(check_stability(s, a).stable);
  const OrderCheck bad = check_order(s, a, {0, 1, 2, 3});
  CHECK_FALSE(bad.stable);
  REQUIRE(bad.first_unstable);
  CHECK(*bad.first_unstable == 2);  // the load before its counterweight
  CHECK_FALSE(bad.result.message.empty());
  CHECK(check_order(s, a, {0, 1, 3, 2}).stable);
  // an order out of support order is reported too
  const OrderCheck unsup = check_order(s, a, {1, 0, 2, 3});
  REQUIRE(unsup.first_unstable);
  CHECK(*unsup.first_unstable == 0);
  CHECK(unsup.result.reason == Instability::unsupported);
  const auto fixed = repair_order(s, a, {0, 1, 2, 3});
  REQUIRE(fixed);
  CHECK(*fixed == std::vector<std::size_t>{0, 1, 3, 2});
  // the incremental checker agrees with independent LPs at every stage
  StageChecker sc(s, a);
  std::vector<char> present(4, 0);
  for (std::size_t k : {0, 1, 3, 2}) {
    present[k] = 1;
    CHECK(sc.add(k).stable == check_stability(s, a, present).stable);
  }
}

TEST_CASE("keva: library structures are stable at every stage of the layer order, long corbels are not", "[keva][physics][stability]") {
  for (const char* name : {"tower:12", "pi", "double-pi", "triple-pi", "spiral-tower:24", "bridge:11", "wall:3:4", "house", "stairs:4", "pyramid:3"}) {
    INFO(name);
    const Structure s = make_structure(name);
    const Analysis a = analyse(s);
    CHECK(check_order(s, a, layer_order(a)).stable);
  }
  // a 21-plank corbel bridge steps 15 mm per layer for ten layers: its piers tip inwards
  const Structure far = make_structure("bridge:21");
  CHECK_FALSE(check_stability(far, analyse(far)).stable);
  // friction matters: a sideways plank leaning on nothing but a tilted... (not modelled): instead, zero
  // friction still holds a stack that needs no horizontal force
  StabilityOptions frictionless;
  frictionless.friction = 0.0;
  const Structure t = make_structure("tower:6");
  CHECK(check_stability(t, analyse(t), frictionless).stable);
}

TEST_CASE("keva: the lab's reference structures are stable", "[keva][physics][shared]") {
  PLANKTON_REQUIRE_SHARED("keva/dae");
  for (const char* f : {"keva_pi_structure.dae", "keva_tower_12_structure.dae", "keva_24_plank_spiral_tower_structure.dae", "keva_bridge_11.dae"}) {
    INFO(f);
    const Loaded l = load_collada_file((plankton::test::shared_dir() / "keva/dae" / f).string());
    const Analysis a = analyse(l.structure);
    CHECK(check_stability(l.structure, a).stable);
    CHECK(check_order(l.structure, a, layer_order(a)).stable);
  }
}
