// SPDX-License-Identifier: MIT
/// @file tests/unit/symbolic/test_symbolic.cpp
/// Task model, successor generator, heuristics, searches, validator and writer on tasks built in C++.
#include <catch2/catch.hpp>

#include <plankton/symbolic.hpp>

#include <unordered_set>

#include "builders.hpp"

using namespace plankton;
using namespace plankton::symbolic;
using plankton::test::TaskBuilder;

namespace {

std::vector<ActionId> brute_applicable(const Task& t, const State& s) {
  std::vector<ActionId> out;
  for (ActionId a = 0; a < t.num_actions(); ++a)
    if (t.actions[a].pre.holds(s)) out.push_back(a);
  return out;
}

// The hand-computed example of the heuristic tests: a -> b -> c, a -> c (expensive), {b, c} -> g.
Task chain_task() {
  TaskBuilder b;
  const auto a = b.atom("a"), bb = b.atom("b"), c = b.atom("c"), g = b.atom("g");
  auto& o1 = b.action("o1", {});
  o1.pre.pos = {a};
  o1.add = {bb};
  auto& o2 = b.action("o2", {});
  o2.pre.pos = {bb};
  o2.add = {c};
  auto& o3 = b.action("o3", {});
  o3.pre.pos = {a};
  o3.add = {c};
  o3.cost = 3;
  auto& o4 = b.action("o4", {});
  o4.pre.pos = {bb, c};
  o4.add = {g};
  b.task.goal.pos = {g};
  b.task.has_costs = true;
  return b.finish({a});
}

const std::vector<std::pair<SearchKind, HeuristicKind>> all_configs = {
    {SearchKind::ff, HeuristicKind::ff},      {SearchKind::ehc, HeuristicKind::ff},
    {SearchKind::gbfs, HeuristicKind::ff},    {SearchKind::gbfs, HeuristicKind::add},
    {SearchKind::gbfs, HeuristicKind::goalcount}, {SearchKind::wastar, HeuristicKind::add},
    {SearchKind::wastar, HeuristicKind::ff},  {SearchKind::astar, HeuristicKind::max},
    {SearchKind::astar, HeuristicKind::blind},
};

}  // namespace

TEST_CASE("State: bit operations, equality, hash", "[symbolic][state]") {
  State s(130);
  CHECK(s.size() == 130);
  CHECK(s.popcount() == 0);
  s.set(0);
  s.set(64);
  s.set(129);
  CHECK(s.test(0));
  CHECK(s.test(129));
  CHECK_FALSE(s.test(1));
  CHECK(s.popcount() == 3);
  CHECK(s.atoms() == std::vector<std::uint32_t>{0, 64, 129});
  State t(130);
  CHECK_FALSE(s == t);
  t.set(129);
  t.set(64);
  t.set(0);
  CHECK(s == t);
  CHECK(s.hash() == t.hash());
  t.reset(64);
  CHECK_FALSE(s == t);
  CHECK(t.popcount() == 2);
  std::unordered_set<State> set{s, t, s};
  CHECK(set.size() == 2);
  CHECK_FALSE(State(3) == State(4));  // different sizes differ
  t.assign(5, true);
  CHECK(t.test(5));
  t.clear();
  CHECK(t.popcount() == 0);
}

TEST_CASE("Task: finalize sorts, folds unconditional whens, indexes names, rejects misuse", "[symbolic][task]") {
  TaskBuilder b;
  const auto p = b.atom("on", {"a", "b"}), q = b.atom("clear", {"a"}), r = b.atom("handempty");
  auto& act = b.action("unstack", {"a", "b"});
  act.pre.pos = {r, p, q, p};
  act.add = {q};
  act.cond.push_back({{}, {r}, {}});  // unconditional when: folded into add
  b.task.goal.pos = {r};
  Task t = b.finish({p, q, r});
  CHECK(t.finalized());
  CHECK(t.actions[0].pre.pos == std::vector<AtomId>{p, q, r});
  CHECK(t.actions[0].add == std::vector<AtomId>{q, r});
  CHECK(t.actions[0].cond.empty());
  CHECK(t.atom_name(p) == "(on a b)");
  CHECK(t.atom_name(r) == "(handempty)");
  CHECK(t.action_name(0) == "(unstack a b)");
  CHECK(t.find_atom("(clear a)") == q);
  CHECK(t.find_action("(unstack a b)") == ActionId{0});
  CHECK_FALSE(t.find_action("(stack a b)"));
  t.finalize();  // idempotent
  CHECK(t.actions[0].add == std::vector<AtomId>{q, r});

  auto expect_error = [](Task bad, const std::string& id, const std::string& field) {
    try {
      bad.finalize();
      FAIL("finalize accepted a bad task");
    } catch (const InputError& e) {
      CHECK(e.id() == id);
      CHECK(e.location().field == field);
    }
  };
  Task bad = t;
  bad.actions[0].add.push_back(7);
  expect_error(bad, "plankton.symbolic.task.atom_id", "actions[0].add");
  bad = t;
  bad.actions[0].cost = -1;
  expect_error(bad, "plankton.symbolic.task.cost", "actions[0].cost");
  bad = t;
  bad.goal.neg = {3};
  expect_error(bad, "plankton.symbolic.task.atom_id", "goal.neg");
  bad = t;
  bad.init = State(10);
  expect_error(bad, "plankton.symbolic.task.init_size", "init");
  bad = t;
  bad.actions[0].cond.push_back({{{q}, {}}, {9}, {}});
  expect_error(bad, "plankton.symbolic.task.atom_id", "actions[0].cond[0].add");
}

TEST_CASE("Task: PDDL effect semantics (conditions read the predecessor, deletes before adds)", "[symbolic][task]") {
  TaskBuilder b;
  const auto p = b.atom("p"), q = b.atom("q"), r = b.atom("r"), s = b.atom("s");
  auto& a = b.action("a", {});
  a.pre.pos = {p};
  a.add = {q};
  a.del = {p, q};  // q both deleted and added: ends up true
  a.cond.push_back({{{p}, {}}, {r}, {}});    // p held before: fires even though a deletes p
  a.cond.push_back({{{q}, {}}, {s}, {}});    // q did not hold before: does not fire
  a.cond.push_back({{{}, {s}}, {}, {q}});    // s false before: deletes q (then q is re-added)
  Task t = b.finish({p});
  const State n = t.apply(0, t.init);
  CHECK_FALSE(n.test(p));
  CHECK(n.test(q));
  CHECK(n.test(r));
  CHECK_FALSE(n.test(s));
}

TEST_CASE("Successor generator agrees with brute-force applicability on random tasks", "[symbolic][successor]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed);
    const Task t = test::random_task(rng, 6 + static_cast<int>(seed % 20), 10 + static_cast<int>(seed * 7 % 150),
                                     seed % 2 == 0);
    std::vector<ActionId> got;
    for (int k = 0; k < 30; ++k) {
      State s(t.num_atoms());
      for (std::size_t i = 0; i < t.num_atoms(); ++i)
        if (rng.bernoulli(0.5)) s.set(i);
      t.applicable(s, got);
      std::sort(got.begin(), got.end());
      INFO("seed " << seed << " state " << k);
      REQUIRE(got == brute_applicable(t, s));
    }
  }
  // contradictory preconditions never applicable; empty preconditions always
  TaskBuilder b;
  const auto p = b.atom("p");
  b.action("never", {}).pre = {{p}, {p}};
  b.action("always", {});
  Task t = b.finish({p});
  std::vector<ActionId> got;
  t.applicable(t.init, got);
  CHECK(got == std::vector<ActionId>{1});
  CHECK(t.successor_generator().num_nodes() >= 1);
}

TEST_CASE("Heuristics: hand-computed h_max, h_add, h_FF, goal count, blind", "[symbolic][heuristic]") {
  const Task t = chain_task();
  // h_max: b = 1, c = min(1 + 1, 3) = 2, g = max(1, 2) + 1 = 3
  CHECK(Heuristic(t, HeuristicKind::max).evaluate(t.init) == 3.0);
  // h_add: b = 1, c = 2, g = 1 + 2 + 1 = 4
  CHECK(Heuristic(t, HeuristicKind::add).evaluate(t.init) == 4.0);
  // h_FF: layers {a} | o1,o3 -> {b,c} | o2,o4 -> {g}; g needs o4 (layer 1), whose b and c are layer-1 goals,
  // achieved at layer 0 by o1 and o3 (o2 is at layer 1). Relaxed plan {o4, o1, o3}: cost 1 + 1 + 3 = 5.
  Heuristic ff(t, HeuristicKind::ff);
  std::vector<ActionId> pref;
  CHECK(ff.evaluate(t.init, &pref) == 5.0);
  CHECK(pref == std::vector<ActionId>{0, 2});  // helpful actions: achievers of G1 = {b, c} at layer 0
  auto rp = ff.last_relaxed_plan();
  std::sort(rp.begin(), rp.end());
  CHECK(rp == std::vector<ActionId>{0, 2, 3});
  Task unit = t;  // without action costs h_FF counts actions
  unit.has_costs = false;
  CHECK(Heuristic(unit, HeuristicKind::ff).evaluate(unit.init) == 3.0);
  CHECK(Heuristic(t, HeuristicKind::goalcount).evaluate(t.init) == 1.0);
  CHECK(Heuristic(t, HeuristicKind::blind).evaluate(t.init) == 1.0);
  // at a goal state every heuristic is 0
  State goal(t.num_atoms());
  goal.set(3);
  for (auto k : {HeuristicKind::ff, HeuristicKind::add, HeuristicKind::max, HeuristicKind::goalcount,
                 HeuristicKind::blind})
    CHECK(Heuristic(t, k).evaluate(goal) == 0.0);
  // from {b}: h_max(g) = max(0, 1) + 1 = 2; h_add = 0 + 1 + 1 = 2; h_FF plan {o4, o2} = 2
  State sb(t.num_atoms());
  sb.set(1);
  CHECK(Heuristic(t, HeuristicKind::max).evaluate(sb) == 2.0);
  CHECK(Heuristic(t, HeuristicKind::add).evaluate(sb) == 2.0);
  CHECK(Heuristic(t, HeuristicKind::ff).evaluate(sb) == 2.0);
  // from {c}: g unreachable (b has no achiever without a): dead end for every relaxed heuristic
  State sc(t.num_atoms());
  sc.set(2);
  for (auto k : {HeuristicKind::ff, HeuristicKind::add, HeuristicKind::max})
    CHECK(Heuristic(t, k).evaluate(sc) == infinite_h);
}

TEST_CASE("Heuristics: conditional effects are relaxed as separate operators", "[symbolic][heuristic]") {
  TaskBuilder b;
  const auto a = b.atom("a"), c = b.atom("c"), g = b.atom("g"), x = b.atom("x");
  auto& act = b.action("act", {});
  act.pre.pos = {a};
  act.add = {x};
  act.cond.push_back({{{c}, {}}, {g}, {}});
  auto& mk = b.action("make-c", {});
  mk.pre.pos = {x};
  mk.add = {c};
  b.task.goal.pos = {g};
  const Task t = b.finish({a});
  // g needs act's effect (pre a + cond c); c needs make-c (pre x), x needs act: h_add = 1 + 1 + 1 = 3,
  // h_max = 3, h_FF relaxed plan {act, make-c} = 2 actions (act counted once for both of its operators)
  CHECK(Heuristic(t, HeuristicKind::add).evaluate(t.init) == 3.0);
  CHECK(Heuristic(t, HeuristicKind::max).evaluate(t.init) == 3.0);
  CHECK(Heuristic(t, HeuristicKind::ff).evaluate(t.init) == 2.0);
  const auto r = plan(t);
  REQUIRE(r.status == Status::solved);
  CHECK(r.plan.size() == 3);  // act, make-c, act
  CHECK(validate(t, r.plan).valid);
}

TEST_CASE("Every search solves blocksworld and gripper, plans validate", "[symbolic][search]") {
  Rng rng(7);
  std::vector<Task> tasks;
  tasks.push_back(test::blocksworld(3, {{2, 0}, {1}}, {{2, 1, 0}}));  // b0 on b2, goal b0 on b1 on b2
  tasks.push_back(test::blocksworld(6, test::random_towers(6, rng), test::random_towers(6, rng)));
  tasks.push_back(test::gripper(4));
  for (const auto& t : tasks)
    for (const auto& [sk, hk] : all_configs) {
      SearchOptions o;
      o.search = sk;
      o.heuristic = hk;
      o.budget = Budget::of_seconds(30);
      const auto r = plan(t, o);
      INFO(t.problem_name << " " << to_string(sk) << "/" << to_string(hk));
      REQUIRE(r.status == Status::solved);
      const auto v = validate(t, r.plan);
      CHECK(v.valid);
      CHECK(r.cost == v.cost);
      CHECK(r.stats.expanded > 0);
    }
  // optimal costs: the 3-block task 6, gripper-4: 4 picks + 4 drops + 3 moves = 11
  for (auto hk : {HeuristicKind::max, HeuristicKind::blind}) {
    SearchOptions o;
    o.search = SearchKind::astar;
    o.heuristic = hk;
    CHECK(plan(tasks[0], o).cost == 6.0);
    CHECK(plan(tasks[2], o).cost == 11.0);
  }
}

TEST_CASE("A* with h_max is optimal on random tasks with costs (agrees with uniform-cost search)", "[symbolic][search]") {
  int solved = 0;
  for (std::uint64_t seed = 100; seed < 160; ++seed) {
    Rng rng(seed);
    const Task t = test::random_task(rng, 8, 25, seed % 3 == 0);
    SearchOptions hmax, blind;
    hmax.search = blind.search = SearchKind::astar;
    hmax.heuristic = HeuristicKind::max;
    blind.heuristic = HeuristicKind::blind;
    const auto a = plan(t, hmax), u = plan(t, blind);
    INFO("seed " << seed);
    REQUIRE(a.status == u.status);
    if (a.status == Status::solved) {
      ++solved;
      CHECK(a.cost == u.cost);
      CHECK(validate(t, a.plan).valid);
    }
    // every complete configuration agrees on solvability
    for (const auto& [sk, hk] : all_configs) {
      if (sk == SearchKind::ehc) continue;
      SearchOptions o;
      o.search = sk;
      o.heuristic = hk;
      const auto r = plan(t, o);
      CHECK(r.status == a.status);
      if (r.status == Status::solved) CHECK(validate(t, r.plan).valid);
    }
  }
  CHECK(solved > 10);
}

TEST_CASE("Unsolvable tasks are proven unsolvable", "[symbolic][search]") {
  // relaxed-reachable but unsolvable: a on b and b on a
  Task cyc = test::blocksworld(3, {{0}, {1}, {2}}, {});
  cyc.goal.pos = {*cyc.find_atom("(on b0 b1)"), *cyc.find_atom("(on b1 b0)")};
  cyc.finalize();
  for (const auto& [sk, hk] : all_configs) {
    SearchOptions o;
    o.search = sk;
    o.heuristic = hk;
    const auto r = plan(cyc, o);
    INFO(to_string(sk) << "/" << to_string(hk));
    if (sk == SearchKind::ehc)
      CHECK(r.status == Status::failed);  // incomplete: no proof
    else
      CHECK(r.status == Status::unsolvable);
    CHECK(r.plan.empty());
  }
  // relaxed-unreachable goal: proven at the initial state
  TaskBuilder b;
  const auto p = b.atom("p"), q = b.atom("q");
  b.action("noop", {}).pre.pos = {p};
  b.task.goal.pos = {q};
  const Task t = b.finish({p});
  const auto r = plan(t);
  CHECK(r.status == Status::unsolvable);
  CHECK(r.stats.initial_h == infinite_h);
}

TEST_CASE("Budgets: expansion limit, time limit and cancellation are respected", "[symbolic][search]") {
  Rng rng(3);
  const Task t = test::blocksworld(12, test::random_towers(12, rng), test::random_towers(12, rng));
  for (auto sk : {SearchKind::ff, SearchKind::gbfs, SearchKind::astar}) {
    SearchOptions o;
    o.search = sk;
    o.budget = Budget::of_iterations(5);
    const auto r = plan(t, o);
    CHECK(r.status == Status::budget_exhausted);
    CHECK(r.stats.expanded <= 5);
  }
  SearchOptions o;
  o.search = SearchKind::astar;
  o.heuristic = HeuristicKind::blind;
  o.budget = Budget::of_seconds(0.0);
  CHECK(plan(t, o).status == Status::budget_exhausted);
  o.budget = Budget{};
  o.budget.token.cancel();
  CHECK(plan(t, o).status == Status::cancelled);
}

TEST_CASE("Searches are deterministic", "[symbolic][search]") {
  Rng rng(11);
  const Task big = test::blocksworld(10, test::random_towers(10, rng), test::random_towers(10, rng));
  const Task small = test::blocksworld(5, test::random_towers(5, rng), test::random_towers(5, rng));
  for (const auto& [sk, hk] : all_configs) {
    const Task& t = sk == SearchKind::astar ? small : big;  // A* is exponential on 10 blocks
    SearchOptions o;
    o.search = sk;
    o.heuristic = hk;
    const auto a = plan(t, o), b = plan(t, o);
    CHECK(a.plan == b.plan);
    CHECK(a.stats.expanded == b.stats.expanded);
  }
}

TEST_CASE("Validator: names the failing step and precondition, and unmet goals", "[symbolic][validate]") {
  const Task t = test::blocksworld(3, {{2, 0}, {1}}, {{2, 1, 0}});
  const auto r = plan(t);
  REQUIRE(r.status == Status::solved);
  auto v = validate(t, r.plan);
  CHECK(v.valid);
  CHECK(v.failed_step == ValidationResult::npos);
  CHECK(v.message.find("plan valid") == 0);
  // a broken plan: (stack b1 b0) at step 2 without holding b1
  Plan broken{*t.find_action("(unstack b0 b2)"), *t.find_action("(stack b1 b0)")};
  v = validate(t, broken);
  CHECK_FALSE(v.valid);
  CHECK(v.failed_step == 1);
  CHECK(v.missing == std::vector<AtomId>{*t.find_atom("(clear b0)"), *t.find_atom("(holding b1)")});
  CHECK(v.message ==
        "step 2 (stack b1 b0) is not applicable: precondition (clear b0) is false; precondition (holding b1) is false");
  // applicable but goal not reached
  Plan prefix(r.plan.begin(), r.plan.end() - 1);
  v = validate(t, prefix);
  CHECK_FALSE(v.valid);
  CHECK(v.failed_step == ValidationResult::npos);
  CHECK_FALSE(v.goal_reached);
  CHECK(v.unmet_goals.size() == 1);
  // text round trip and errors
  std::string text;
  for (ActionId a : r.plan) text += t.action_name(a) + "\n";
  CHECK(parse_plan(t, "; comment\n" + text + "\n") == r.plan);
  CHECK(parse_plan(t, "(UNSTACK  b0 b2 )") == Plan{*t.find_action("(unstack b0 b2)")});
  try {
    (void)parse_plan(t, "(pick-up b0)\n  (fly b0)\n", "p.txt");
    FAIL("unknown action accepted");
  } catch (const InputError& e) {
    CHECK(e.id() == "plankton.symbolic.plan.unknown_action");
    CHECK(e.location().line == 2);
    CHECK(e.location().column == 3);
  }
  CHECK_THROWS_AS(parse_plan(t, "pick-up b0"), InputError);
}

TEST_CASE("PDDL writer: propositional domain and problem", "[symbolic][writer]") {
  Task t = chain_task();
  t.actions[0].cond.push_back({{{0}, {2}}, {3}, {1}});
  t.goal.neg = {2};
  t.finalize();
  const auto text = write_pddl(t);
  CHECK(text.domain.find("(:requirements :strips :negative-preconditions :conditional-effects :action-costs)") !=
        std::string::npos);
  CHECK(text.domain.find("(:action o3\n    :parameters ()\n    :precondition (and (a))") != std::string::npos);
  CHECK(text.domain.find("(increase (total-cost) 3)") != std::string::npos);
  CHECK(text.domain.find("(when (and (a) (not (c))) (and (g) (not (b))))") != std::string::npos);
  CHECK(text.problem.find("(:goal (and (g) (not (c))))") != std::string::npos);
  CHECK(text.problem.find("(:metric minimize (total-cost))") != std::string::npos);
  const Task bw = test::blocksworld(2, {{0, 1}}, {{1, 0}});
  const auto w = write_pddl(bw);
  CHECK(w.domain.find("(:constants b0 b1)") != std::string::npos);
  CHECK(w.domain.find("(:action stack_b0_b1") != std::string::npos);
  CHECK(w.domain.find("(on ?x0 ?x1)") != std::string::npos);
  CHECK(w.problem.find("(on b1 b0)") != std::string::npos);
  CHECK(w.action_names.size() == bw.num_actions());
}
