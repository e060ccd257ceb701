// SPDX-License-Identifier: MIT
// The abstract PDDL model: generated, loaded with pddl::load_strings, solved with the symbolic planner,
// validated; failure hooks and stability precedences change the plan.
#include <catch2/catch.hpp>

#include <plankton/keva.hpp>

#include <algorithm>
#include <sstream>

#include "support.hpp"

using namespace plankton::keva;
using plankton::InputError;

namespace {

std::size_t position(const std::vector<std::size_t>& order, std::size_t plank) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), plank) - order.begin());
}

BuildPlan solve(const Structure& s, const ModelOptions& mo = {}, const Hooks& h = {}) {
  const Analysis a = analyse(s);
  return solve_abstract(make_abstract_model(s, a, mo, h), s, a);
}

}  // namespace

TEST_CASE("keva: the generated PDDL has the thesis' abstraction and loads with the pddl module", "[keva][model]") {
  const Structure s = make_structure("pi");
  const Analysis a = analyse(s);
  const AbstractModel m = make_abstract_model(s, a);
  const std::string d = m.domain_text(), p = m.problem_text();
  for (const char* word : {"human_place_plank", "pick_plank", "put_down_on_table", "put_down_on_1", "put_down_on_2",
                           "put_down_on_3", "horizontal vertical sideways - orient", "(obstructs ?q ?p - plank)",
                           "(cannot-place ?g - gripper ?p - plank)", "(must-precede ?q ?p - plank)"})
    CHECK_THAT(d, Catch::Contains(word));
  CHECK_THAT(p, Catch::Contains("(target-on2 p3 p1 p2)") && Catch::Contains("(target-orient p1 vertical)") &&
                    Catch::Contains("(on p3 p1)") && Catch::Contains("g2 - gripper") && Catch::Contains("s2 - station"));
  // strict mode: no quirks, plain PDDL
  plankton::pddl::Options strict;
  strict.strict = true;
  const auto loaded = plankton::pddl::load_strings(d, p, strict);
  CHECK(loaded.warnings.empty());
  CHECK(loaded.task.actions.size() < 100);  // static targets keep grounding small
  // Fetch has one gripper, one station here
  ModelOptions fetch;
  fetch.robot = RobotSpec::fetch();
  fetch.stations = 1;
  const AbstractModel mf = make_abstract_model(s, a, fetch);
  CHECK_THAT(mf.problem_text(), Catch::Contains("g1 - gripper") && !Catch::Contains("g2"));
  CHECK_THROWS_WITH(RobotSpec::from_name("spot"), Catch::Contains("model.unknown_robot"));
}

TEST_CASE("keva: every library structure's abstract problem is solvable and its plan places supports first", "[keva][model]") {
  for (const auto& e : library_entries()) {
    INFO(e.name);
    const Structure s = make_structure(e.name);
    for (const RobotSpec& robot : {RobotSpec::yumi(), RobotSpec::fetch()}) {
      ModelOptions mo;
      mo.robot = robot;
      const BuildPlan bp = solve(s, mo);
      REQUIRE(bp.status == plankton::Status::solved);
      CHECK(bp.valid);
      CHECK(bp.supports_first);
      CHECK(bp.order.size() == s.count());
      // 3 steps per plank: a person delivers it, a gripper picks it, the gripper puts it down
      CHECK(bp.steps.size() == 3 * s.count());
      const Analysis a = analyse(s);
      CHECK(check_order(s, a, bp.order).stable);
      for (int g : bp.gripper) CHECK((g >= 0 && g < robot.grippers));
      // one plank in the air at a time (hands-idle): every pick is followed by its put-down before the next pick
      std::string in_the_air;
      for (const auto& step : bp.steps) {
        std::istringstream is(step.substr(1));
        std::string name, g, p;
        is >> name >> g >> p;
        if (name == "pick_plank") {
          CHECK(in_the_air.empty());
          in_the_air = p;
        } else if (name.rfind("put_down", 0) == 0) {
          CHECK(p == in_the_air);
          in_the_air.clear();
        }
      }
    }
  }
}

TEST_CASE("keva: one_in_the_air off lets both YuMi arms hold a plank", "[keva][model]") {
  const Structure s = make_structure("pi");
  const Analysis a = analyse(s);
  ModelOptions mo;
  mo.robot = RobotSpec::yumi();
  CHECK(make_abstract_model(s, a, mo).domain_text().find("(hands-idle)") != std::string::npos);
  mo.one_in_the_air = false;
  CHECK(make_abstract_model(s, a, mo).domain_text().find("hands-idle") == std::string::npos);
  const BuildPlan bp = solve(s, mo);
  REQUIRE(bp.status == plankton::Status::solved);
  CHECK(bp.valid);
}

TEST_CASE("keva: the lab's structures give solvable abstract problems", "[keva][model][shared]") {
  PLANKTON_REQUIRE_SHARED("keva/dae");
  for (const char* f : {"keva_pi_structure.dae", "keva_tower_12_structure.dae", "keva_24_plank_spiral_tower_structure.dae", "keva_bridge_11.dae"}) {
    INFO(f);
    const Loaded l = load_collada_file((plankton::test::shared_dir() / "keva/dae" / f).string());
    const BuildPlan bp = solve(l.structure);
    CHECK(bp.status == plankton::Status::solved);
    CHECK(bp.valid);
    CHECK(bp.supports_first);
  }
}

TEST_CASE("keva: failure hooks in the initial state change the plan", "[keva][model][hooks]") {
  const Structure s = make_structure("pi");  // legs 0, 1; top 2
  const BuildPlan base = solve(s);
  REQUIRE(base.status == plankton::Status::solved);
  const std::size_t first = base.order[0], second = base.order[1];
  REQUIRE(first != 2);
  SECTION("obstructs: the leg placed first now obstructs the other, so the other goes first") {
    Hooks h;
    h.obstructs.emplace_back(first, second);
    const BuildPlan bp = solve(s, {}, h);
    REQUIRE(bp.status == plankton::Status::solved);
    CHECK(bp.valid);
    CHECK(position(bp.order, second) < position(bp.order, first));
    CHECK(bp.steps != base.steps);
  }
  SECTION("cannot-place: the gripper that placed the top cannot; the other one does") {
    const int g = base.gripper[2];
    Hooks h;
    h.cannot_place.emplace_back(g, 2);
    const BuildPlan bp = solve(s, {}, h);
    REQUIRE(bp.status == plankton::Status::solved);
    CHECK(bp.gripper[2] == 1 - g);
    // with one gripper that cannot place the top, there is no plan
    ModelOptions fetch;
    fetch.robot = RobotSpec::fetch();
    Hooks hf;
    hf.cannot_place.emplace_back(0, 2);
    CHECK_FALSE(plankton::has_solution(solve(s, fetch, hf).status));
  }
  SECTION("cannot-pick: a gripper that reaches no station leaves all the work to the other") {
    Hooks h;
    h.cannot_pick = {{0, 0}, {0, 1}};
    const BuildPlan bp = solve(s, {}, h);
    REQUIRE(bp.status == plankton::Status::solved);
    for (int g : bp.gripper) CHECK(g == 1);
  }
  SECTION("contradictory obstructions make the problem unsolvable") {
    Hooks h;
    h.obstructs = {{0, 1}, {1, 0}};
    CHECK_FALSE(plankton::has_solution(solve(s, {}, h).status));
  }
  SECTION("bad hooks are input errors") {
    Hooks h;
    h.obstructs = {{0, 7}};
    CHECK_THROWS_WITH(solve(s, {}, h), Catch::Contains("model.bad_hook"));
  }
}

TEST_CASE("keva: stability precedences put the counterweight before the load", "[keva][model][stability]") {
  const double T = PlankSize::lab().thickness;
  Structure s;
  s.add("base", Orientation::horizontal, 0.0, {0, 0, T / 2});
  s.add("arm", Orientation::horizontal, 0.0, {0.05, 0, 1.5 * T});
  s.add("load", Orientation::horizontal, 1.5707963267948966, {0.1, 0, 2.5 * T});
  s.add("counter", Orientation::horizontal, 1.5707963267948966, {0.0, 0, 2.5 * T});
  const Analysis a = analyse(s);
  const AbstractModel m = make_abstract_model(s, a);
  REQUIRE(m.must_precede.size() == 1);
  CHECK(m.must_precede[0] == std::pair<std::size_t, std::size_t>{3, 2});
  CHECK(m.unbuildable.empty());
  CHECK_THAT(m.problem_text(), Catch::Contains("(must-precede counter load)"));
  const BuildPlan bp = solve_abstract(m, s, a);
  REQUIRE(bp.status == plankton::Status::solved);
  CHECK(bp.valid);
  CHECK(bp.stability.stable);  // encoded: the planner's own order is stable, no repair needed
  CHECK_FALSE(bp.repaired);
  CHECK(position(bp.order, 3) < position(bp.order, 2));
  // without the stability facts, a plan may put the load first; if so the order is repaired
  ModelOptions off;
  off.stability_order = false;
  const AbstractModel m2 = make_abstract_model(s, a, off);
  CHECK(m2.must_precede.empty());
  const BuildPlan bp2 = solve_abstract(m2, s, a);
  REQUIRE(bp2.status == plankton::Status::solved);
  CHECK(check_order(s, a, bp2.order).stable);  // produced order (repaired if needed) is stable
  // a plank resting only on an arm that tips without it cannot be placed one at a time
  Structure t;
  t.add("base", Orientation::horizontal, 0.0, {0, 0, T / 2});
  t.add("arm", Orientation::horizontal, 0.0, {0.07, 0, 1.5 * T});
  t.add("counter", Orientation::horizontal, 1.5707963267948966, {0.07 - 0.05884 + 0.01162, 0, 2.5 * T});
  const Analysis at = analyse(t);
  const AbstractModel mt = make_abstract_model(t, at);
  CHECK(mt.unbuildable == std::vector<std::size_t>{1});
}

TEST_CASE("keva: structures the abstraction cannot express are input errors", "[keva][model][errors]") {
  const Structure p4 = make_structure("pyramid:4");  // level-1 planks rest on four planks
  CHECK_THROWS_WITH(make_abstract_model(p4, analyse(p4)), Catch::Contains("model.too_many_supports"));
  Structure wide;  // four planks side by side across one plank
  wide.add("floor", Orientation::horizontal, 0.0, {0, 0, 0.003875});
  for (int k = 0; k < 4; ++k)
    wide.add("q" + std::to_string(k), Orientation::horizontal, 1.5707963267948966, {-0.045 + 0.03 * k, 0, 3 * 0.003875});
  const Analysis aw = analyse(wide);
  try {
    (void)make_abstract_model(wide, aw);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.id() == "plankton.keva.model.too_many_on_plank");
    CHECK(e.location().field == "floor");
  }
  ModelOptions roomy;
  roomy.plank_capacity = 4;
  CHECK(solve(wide, roomy).status == plankton::Status::solved);
  ModelOptions none;
  none.stations = 0;
  CHECK_THROWS_WITH(make_abstract_model(wide, aw, none), Catch::Contains("model.bad_option"));
}

TEST_CASE("keva: a 100-plank structure grounds small and solves", "[keva][model]") {
  const Structure s = make_structure("wall:10:10");
  const Analysis a = analyse(s);
  ModelOptions mo;
  mo.stability_order = true;
  const AbstractModel m = make_abstract_model(s, a, mo);
  const BuildPlan bp = solve_abstract(m, s, a, {}, {}, /*check_stages=*/false);
  REQUIRE(bp.status == plankton::Status::solved);
  CHECK(bp.valid);
  CHECK(bp.supports_first);
  CHECK(bp.order.size() == 100);
  CHECK(bp.actions < 5000);  // linear in the planks: static targets prune the grounding
}
