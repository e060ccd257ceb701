// SPDX-License-Identifier: MIT
/// @file tests/unit/symbolic/test_lama.cpp
/// LAMA's lazy search with h_FF and landmarks, the anytime mode (costs never increase) and the default portfolio.
#include <catch2/catch.hpp>

#include <plankton/symbolic.hpp>

#include "builders.hpp"

using namespace plankton;
using namespace plankton::symbolic;

TEST_CASE("LAMA and the portfolio solve blocksworld and gripper, plans validate, results are deterministic",
          "[symbolic][lama]") {
  Rng rng(7);
  std::vector<Task> tasks;
  for (int n : {6, 10, 14}) tasks.push_back(test::blocksworld(n, test::random_towers(n, rng), test::random_towers(n, rng)));
  tasks.push_back(test::gripper(12));
  for (SearchKind k : {SearchKind::lama, SearchKind::portfolio}) {
    for (const Task& t : tasks) {
      SearchOptions o;
      o.search = k;
      const auto r = plan(t, o), again = plan(t, o);
      INFO(to_string(k) << " " << t.problem_name);
      REQUIRE(r.status == Status::solved);
      CHECK(validate(t, r.plan).valid);
      CHECK(r.plan == again.plan);
      if (k == SearchKind::lama) CHECK(r.stats.landmarks > 0);
    }
  }
  // the landmark count alone (lazy greedy) and lazy weighted A* with it
  for (SearchKind k : {SearchKind::gbfs, SearchKind::wastar}) {
    SearchOptions o;
    o.search = k;
    o.heuristic = HeuristicKind::lmcount;
    const auto r = plan(tasks[1], o);
    REQUIRE(r.status == Status::solved);
    CHECK(validate(tasks[1], r.plan).valid);
  }
}

TEST_CASE("LAMA anytime: every reported plan is cheaper than the one before, the last is the answer",
          "[symbolic][lama][anytime]") {
  int improved = 0, optimal = 0;
  for (std::uint64_t seed = 900; seed < 960; ++seed) {
    Rng rng(seed);
    const Task t = test::random_task(rng, 10, 30, seed % 2 == 0);
    SearchOptions o;
    o.search = SearchKind::lama;
    o.anytime = true;
    o.budget = Budget::of_seconds(30);  // finite: the last weight (1) repeats until it proves no cheaper plan
    std::vector<double> seen;
    o.on_plan = [&](const SearchResult& r) {
      CHECK(validate(t, r.plan).valid);
      seen.push_back(r.cost);
    };
    const auto r = plan(t, o);
    INFO("seed " << seed);
    if (r.status != Status::solved) continue;
    REQUIRE(!seen.empty());
    REQUIRE(seen.size() == r.improvements.size());
    for (std::size_t i = 1; i < seen.size(); ++i) CHECK(seen[i] < seen[i - 1]);
    CHECK(r.cost == seen.back());
    CHECK(validate(t, r.plan).valid);
    improved += seen.size() > 1 ? 1 : 0;
    // the search stopped because weight 1 found nothing cheaper: the plan is optimal
    SearchOptions a;
    a.search = SearchKind::astar;
    a.heuristic = HeuristicKind::blind;
    const auto best = plan(t, a);
    REQUIRE(best.status == Status::solved);
    CHECK(r.cost == Approx(best.cost));
    optimal += r.cost == best.cost ? 1 : 0;
  }
  CHECK(improved > 3);
  CHECK(optimal > 10);
}

TEST_CASE("EvaluationRace: the lane that ends with fewer evaluations wins, lane 0 on ties", "[symbolic][portfolio]") {
  EvaluationRace race;
  CHECK(race.winner() == -1);
  CHECK_FALSE(race.beaten(0, 100));
  CHECK_FALSE(race.beaten(1, 100));
  race.finish(1, 50);
  CHECK_FALSE(race.beaten(0, 50));  // lane 0 wins a tie: it may still end at 50
  CHECK(race.beaten(0, 51));
  CHECK(race.winner() == 1);
  race.finish(0, 50);
  CHECK(race.winner() == 0);
  CHECK(race.beaten(1, 50));
  EvaluationRace late;
  late.finish(0, 80);
  late.finish(1, 79);
  CHECK(late.winner() == 1);
}

namespace {
/// One lane's search alone, with its work counted as in the race (evaluations + landmark explorations).
std::pair<SearchResult, std::uint64_t> lane_alone(const Task& t, SearchKind k) {
  EvaluationRace race;
  symbolic::detail::RaceLane lane{&race, k == SearchKind::ff ? 0 : 1, 0};
  const symbolic::detail::RaceLaneScope scope(lane);
  SearchOptions o;
  o.search = k;
  SearchResult r = plan(t, o);
  return {std::move(r), lane.evaluated};
}
}  // namespace

TEST_CASE("The raced portfolio returns the plan of the lane ending with less work, FF's on ties",
          "[symbolic][portfolio]") {
  Rng rng(11);
  std::vector<Task> tasks;
  for (int n : {5, 9, 13}) tasks.push_back(test::blocksworld(n, test::random_towers(n, rng), test::random_towers(n, rng)));
  tasks.push_back(test::gripper(10));
  for (std::uint64_t seed = 300; seed < 340; ++seed) {
    Rng r(seed);
    tasks.push_back(test::random_task(r, 10, 30, seed % 2 == 0));
  }
  int ff_won = 0, lama_won = 0;
  for (const Task& t : tasks) {
    INFO(t.problem_name);
    const auto [rf, wf] = lane_alone(t, SearchKind::ff);
    const auto [rl, wl] = lane_alone(t, SearchKind::lama);
    const auto rp = plan(t), again = plan(t);
    CHECK(wf == rf.stats.evaluated);
    CHECK(wl >= rl.stats.evaluated);  // + the landmark explorations
    const bool ff_wins = wf <= wl;
    const SearchResult& expected = ff_wins ? rf : rl;
    (ff_wins ? ff_won : lama_won) += 1;
    CHECK(rp.status == expected.status);
    CHECK(rp.plan == expected.plan);
    CHECK(rp.stats.evaluated == expected.stats.evaluated);
    CHECK(again.plan == rp.plan);
    if (rp.status == Status::solved) CHECK(validate(t, rp.plan).valid);
  }
  CHECK(ff_won > 0);
  CHECK(lama_won > 0);
}
