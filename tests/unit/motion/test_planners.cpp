// SPDX-License-Identifier: MIT
// Planner law suites (RRT-Connect and BIT*) on toy 2-D/3-D C-space worlds, nearest-neighbour structures
// against brute force, samplers, the discretised motion validator.
#include <catch2/catch.hpp>

#include <plankton/motion.hpp>

#include <algorithm>

#include "toy_worlds.hpp"

using namespace plankton;
using namespace plankton::motion;

namespace {

/// Planner under test: RRT-Connect.
struct RrtcPlanner {
  static constexpr const char* name = "rrt_connect";
  template <class S, class C>
  static PlannerResult<typename S::State> solve(const S& space, C& checker, const Problem<typename S::State>& p,
                                                const Budget& b, std::uint64_t seed) {
    RrtConnectSettings st;
    st.range = 0.1;
    RrtConnect<S, C> planner(space, checker, st);
    return planner.solve(p, b, seed);
  }
  static Budget solvable_budget() { return Budget::of_seconds(5.0); }
};
/// Planner under test: RRT-Connect with lazy edge evaluation.
struct RrtcLazyPlanner {
  static constexpr const char* name = "rrt_connect_lazy";
  template <class S, class C>
  static PlannerResult<typename S::State> solve(const S& space, C& checker, const Problem<typename S::State>& p,
                                                const Budget& b, std::uint64_t seed) {
    RrtConnectSettings st;
    st.range = 0.1;
    st.lazy = true;
    RrtConnect<S, C> planner(space, checker, st);
    return planner.solve(p, b, seed);
  }
  static Budget solvable_budget() { return Budget::of_seconds(5.0); }
};
/// Planner under test: BIT* (stopping at the first solution so the laws test finding, not improving).
struct BitStarPlanner {
  static constexpr const char* name = "bit_star";
  template <class S, class C>
  static PlannerResult<typename S::State> solve(const S& space, C& checker, const Problem<typename S::State>& p,
                                                const Budget& b, std::uint64_t seed) {
    BitStarSettings st;
    st.stop_on_first_solution = true;
    BitStar<S, C> planner(space, checker, st);
    return planner.solve(p, b, seed);
  }
  static Budget solvable_budget() { return Budget::of_seconds(5.0); }
};

/// Re-check a path at a resolution 10x finer than planned (independent validator on the original world;
/// the planner saw the world inflated by its resolution, see test::inflated).
template <int N>
bool valid_fine(const JointSpace<N>& space, test::ToyChecker<N> world, const std::vector<Eigen::Matrix<double, N, 1>>& path,
                double resolution) {
  DiscreteMotionValidator<JointSpace<N>, test::ToyChecker<N>> fine(space, world, resolution / 10.0);
  return is_path_valid(fine, path);
}

}  // namespace

TEMPLATE_TEST_CASE("planner laws: 2-D worlds", "[motion][planner]", RrtcPlanner, RrtcLazyPlanner, BitStarPlanner) {
  const auto space = test::unit_space<2>();
  const double res = 0.01;
  using V = Eigen::Vector2d;
  struct Case {
    const char* name;
    test::ToyChecker<2> world;
    V start, goal;
  };
  std::vector<Case> cases = {
      {"free", test::ToyChecker<2>{}, V(0.1, 0.1), V(0.9, 0.8)},
      {"cluttered", test::cluttered_2d(), V(0.1, 0.1), V(0.9, 0.9)},
      {"narrow passage", test::narrow_passage_2d(0.04), V(0.1, 0.5), V(0.9, 0.2)},
  };
  for (auto& c : cases) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      INFO(TestType::name << " world=" << c.name << " seed=" << seed);
      auto world = test::inflated(c.world, res);
      DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, world, res);
      const auto r = TestType::solve(space, checker, make_problem<V>(c.start, c.goal), TestType::solvable_budget(), seed);
      REQUIRE(r.status == Status::solved);
      REQUIRE(r.path.size() >= 2);
      CHECK(r.path.front() == c.start);  // bit-exact endpoints
      CHECK(r.path.back() == c.goal);
      CHECK(valid_fine(space, c.world, r.path, res));
      CHECK(r.cost == Approx(path_length(space, r.path)));
      CHECK(r.cost >= space.distance(c.start, c.goal) - 1e-12);
      CHECK(r.stats.checks > 0);
      CHECK(r.stats.checks == world.count);  // counted through the checker
      CHECK(r.stats.motion_checks > 0);
      CHECK(r.stats.total_ns > 0);
    }
  }
}

TEMPLATE_TEST_CASE("planner laws: 3-D plate with a hole", "[motion][planner]", RrtcPlanner, RrtcLazyPlanner, BitStarPlanner) {
  const auto space = test::unit_space<3>();
  using V = Eigen::Vector3d;
  const auto world0 = test::plate_with_hole_3d(0.1);
  for (std::uint64_t seed : {7u, 8u}) {
    auto world = test::inflated(world0, 0.01);
    DiscreteMotionValidator<JointSpace<3>, test::ToyChecker<3>> checker(space, world, 0.01);
    const V a(0.2, 0.3, 0.1), b(0.8, 0.7, 0.9);
    const auto r = TestType::solve(space, checker, make_problem<V>(a, b), TestType::solvable_budget(), seed);
    INFO(TestType::name << " seed=" << seed);
    REQUIRE(r.status == Status::solved);
    CHECK(r.path.front() == a);
    CHECK(r.path.back() == b);
    CHECK(valid_fine(space, world0, r.path, 0.01));
  }
}

TEMPLATE_TEST_CASE("planner laws: invalid start and goal are reported", "[motion][planner]", RrtcPlanner, RrtcLazyPlanner,
                   BitStarPlanner) {
  const auto space = test::unit_space<2>();
  using V = Eigen::Vector2d;
  auto world = test::cluttered_2d();
  DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, world, 0.01);
  const auto b = Budget::of_seconds(1.0);
  // in collision
  CHECK(TestType::solve(space, checker, make_problem<V>(V(0.5, 0.5), V(0.9, 0.9)), b, 1).status == Status::invalid_start);
  CHECK(TestType::solve(space, checker, make_problem<V>(V(0.1, 0.1), V(0.5, 0.5)), b, 1).status == Status::invalid_goal);
  // out of bounds
  CHECK(TestType::solve(space, checker, make_problem<V>(V(-0.1, 0.1), V(0.9, 0.9)), b, 1).status == Status::invalid_start);
  CHECK(TestType::solve(space, checker, make_problem<V>(V(0.1, 0.1), V(0.9, 1.2)), b, 1).status == Status::invalid_goal);
  // empty goal
  Problem<V> p{V(0.1, 0.1), Goal<V>{}};
  const auto r = TestType::solve(space, checker, p, b, 1);
  CHECK(r.status == Status::invalid_goal);
  CHECK(r.path.empty());
}

TEMPLATE_TEST_CASE("planner laws: an unsolvable query exhausts the budget, no wrong path", "[motion][planner]",
                   RrtcPlanner, RrtcLazyPlanner, BitStarPlanner) {
  const auto space = test::unit_space<2>();
  using V = Eigen::Vector2d;
  auto world = test::narrow_passage_2d(0.0);  // closed wall
  DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, world, 0.01);
  const auto r = TestType::solve(space, checker, make_problem<V>(V(0.1, 0.5), V(0.9, 0.5)), Budget::of_seconds(0.2), 3);
  CHECK(r.status == Status::budget_exhausted);
  CHECK(r.path.empty());
  CHECK_FALSE(r.ok());
  CHECK(r.stats.iterations > 0);
  // the same with an iteration budget
  const auto r2 = TestType::solve(space, checker, make_problem<V>(V(0.1, 0.5), V(0.9, 0.5)), Budget::of_iterations(2000), 3);
  CHECK(r2.status == Status::budget_exhausted);
  // a cancelled budget stops at once
  Budget cb = Budget::of_seconds(10.0);
  cb.token.cancel();
  const auto r3 = TestType::solve(space, checker, make_problem<V>(V(0.1, 0.5), V(0.9, 0.5)), cb, 3);
  CHECK(r3.status == Status::cancelled);
}

TEMPLATE_TEST_CASE("planner laws: same seed, same result", "[motion][planner]", RrtcPlanner, RrtcLazyPlanner, BitStarPlanner) {
  const auto space = test::unit_space<2>();
  using V = Eigen::Vector2d;
  auto run = [&](std::uint64_t seed) {
    auto world = test::narrow_passage_2d(0.05);
    DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, world, 0.01);
    return TestType::solve(space, checker, make_problem<V>(V(0.1, 0.5), V(0.9, 0.3)), Budget::of_seconds(5.0), seed);
  };
  const auto a = run(42), b = run(42), c = run(43);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  REQUIRE(c.ok());
  CHECK(a.path == b.path);
  CHECK(a.stats.checks == b.stats.checks);
  CHECK(a.stats.iterations == b.stats.iterations);
  CHECK(a.path != c.path);  // and the seed matters
}

TEMPLATE_TEST_CASE("planner laws: goal sets and goal samplers", "[motion][planner]", RrtcPlanner, RrtcLazyPlanner, BitStarPlanner) {
  const auto space = test::unit_space<2>();
  using V = Eigen::Vector2d;
  auto world = test::inflated(test::narrow_passage_2d(0.05), 0.01);
  DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, world, 0.01);
  // goal set: one goal inside the wall (skipped), two reachable ones
  const std::vector<V> goals = {V(0.5, 0.2), V(0.9, 0.9), V(0.8, 0.1)};
  const auto r = TestType::solve(space, checker, Problem<V>{V(0.1, 0.5), Goal<V>::states(goals)}, Budget::of_seconds(5.0), 5);
  REQUIRE(r.ok());
  REQUIRE(r.goal_index < goals.size());
  CHECK(r.goal_index != 0);
  CHECK(r.path.back() == goals[r.goal_index]);
  // all goals invalid
  const auto bad = TestType::solve(space, checker, Problem<V>{V(0.1, 0.5), Goal<V>::states({V(0.5, 0.1), V(0.5, 0.9)})},
                                   Budget::of_seconds(1.0), 5);
  CHECK(bad.status == Status::invalid_goal);
  // goal sampler: any point on the segment x = 0.9, y in [0.1, 0.9]
  auto sampler = Goal<V>::sampler(
      [](Rng& rng, V& out) {
        out = V(0.9, rng.uniform(0.1, 0.9));
        return true;
      },
      50);
  const auto rs = TestType::solve(space, checker, Problem<V>{V(0.1, 0.5), sampler}, Budget::of_seconds(5.0), 5);
  REQUIRE(rs.ok());
  CHECK(rs.stats.goal_samples > 0);
  CHECK(rs.path.back().x() == 0.9);
  CHECK(valid_fine(space, test::narrow_passage_2d(0.05), rs.path, 0.01));
}

TEST_CASE("rrt_connect: free space is solved by the direct connection, approximate solutions", "[motion][rrt_connect]") {
  const auto space = test::unit_space<2>();
  using V = Eigen::Vector2d;
  test::ToyChecker<2> world;
  DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, world, 0.01);
  const auto r = rrt_connect(space, checker, make_problem<V>(V(0.1, 0.1), V(0.9, 0.9)), Budget::of_seconds(1), 1);
  REQUIRE(r.status == Status::solved);
  CHECK(r.path.size() == 2);
  CHECK(r.cost == Approx(space.distance(V(0.1, 0.1), V(0.9, 0.9))));

  auto closed = test::narrow_passage_2d(0.0);
  DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> cc(space, closed, 0.01);
  RrtConnectSettings st;
  st.approximate_solutions = true;
  st.range = 0.05;
  RrtConnect<JointSpace<2>, decltype(cc)> planner(space, cc, st);
  const auto ra = planner.solve(make_problem<V>(V(0.1, 0.5), V(0.9, 0.5)), Budget::of_iterations(3000), 1);
  REQUIRE(ra.status == Status::approximate);
  CHECK(ra.path.front() == V(0.1, 0.5));
  CHECK(ra.path.back().x() < 0.45);  // ends in front of the wall, closest to the goal
  CHECK(ra.path.back().x() > 0.3);
  CHECK(valid_fine(space, test::narrow_passage_2d(0.0), ra.path, 0.01));
}

TEST_CASE("rrt_connect lazy: invalid tree edges are found and removed, approximate paths are validated",
          "[motion][rrt_connect]") {
  const auto space = test::unit_space<2>();
  using V = Eigen::Vector2d;
  // a wall with a narrow gap: lazy CONNECT steps jump over the wall (their end states are valid), so the first
  // candidate paths must contain invalid edges
  auto world = test::inflated(test::narrow_passage_2d(0.05), 0.01);
  DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, world, 0.01);
  RrtConnectSettings st;
  st.lazy = true;
  st.range = 0.3;
  RrtConnect<JointSpace<2>, decltype(checker)> planner(space, checker, st);
  const auto r = planner.solve(make_problem<V>(V(0.1, 0.2), V(0.9, 0.8)), Budget::of_seconds(5), 3);
  REQUIRE(r.status == Status::solved);
  CHECK(r.stats.candidate_paths >= 2);
  CHECK(r.stats.invalid_edges >= 1);
  CHECK(r.path.front() == V(0.1, 0.2));
  CHECK(r.path.back() == V(0.9, 0.8));
  CHECK(valid_fine(space, test::narrow_passage_2d(0.05), r.path, 0.01));
  // eager mode never builds candidate paths
  st.lazy = false;
  planner.set_settings(st);
  const auto e = planner.solve(make_problem<V>(V(0.1, 0.2), V(0.9, 0.8)), Budget::of_seconds(5), 3);
  REQUIRE(e.status == Status::solved);
  CHECK(e.stats.candidate_paths == 0);
  CHECK(e.stats.invalid_edges == 0);

  // closed wall, approximate solutions: the returned prefix is valid although the tree grew lazily
  auto closed = test::inflated(test::narrow_passage_2d(0.0), 0.01);
  DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> cc(space, closed, 0.01);
  st.lazy = true;
  st.approximate_solutions = true;
  st.range = 0.05;
  RrtConnect<JointSpace<2>, decltype(cc)> ap(space, cc, st);
  const auto ra = ap.solve(make_problem<V>(V(0.1, 0.5), V(0.9, 0.5)), Budget::of_iterations(3000), 1);
  REQUIRE(ra.status == Status::approximate);
  CHECK(ra.path.front() == V(0.1, 0.5));
  CHECK(ra.path.back().x() < 0.45);
  CHECK(valid_fine(space, test::narrow_passage_2d(0.0), ra.path, 0.01));
}

TEST_CASE("bit_star: anytime cost is non-increasing and converges toward the optimum", "[motion][bit_star]") {
  using V = Eigen::Vector2d;
  const auto space = test::unit_space<2>();
  SECTION("free space: straight-line optimum") {
    test::ToyChecker<2> world;
    DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, world, 0.01);
    const V a(0.1, 0.2), b(0.9, 0.7);
    const auto r = bit_star(space, checker, make_problem<V>(a, b), Budget::of_iterations(20000), 11);
    REQUIRE(r.status == Status::solved);
    REQUIRE(!r.trace.empty());
    for (std::size_t i = 1; i < r.trace.size(); ++i) {
      CHECK(r.trace[i].cost <= r.trace[i - 1].cost);
      CHECK(r.trace[i].seconds >= r.trace[i - 1].seconds);
    }
    CHECK(r.cost <= 1.01 * space.distance(a, b));
    CHECK(r.cost == Approx(r.trace.back().cost));
  }
  SECTION("around a wall: improves on its first solution") {
    auto world = test::inflated(test::narrow_passage_2d(0.1), 0.01);
    DiscreteMotionValidator<JointSpace<2>, test::ToyChecker<2>> checker(space, world, 0.01);
    const V a(0.1, 0.9), b(0.9, 0.85);
    BitStarSettings st;
    st.samples_per_batch = 50;
    BitStar<JointSpace<2>, decltype(checker)> planner(space, checker, st);
    const auto r = planner.solve(make_problem<V>(a, b), Budget::of_iterations(30000), 4);
    REQUIRE(r.status == Status::solved);
    REQUIRE(r.trace.size() >= 2);
    for (std::size_t i = 1; i < r.trace.size(); ++i) CHECK(r.trace[i].cost <= r.trace[i - 1].cost);
    CHECK(r.trace.back().cost < r.trace.front().cost);
    // optimum: over the corners of the (inflated) gap, (0.44, 0.54) and (0.56, 0.54)
    const double via = space.distance(a, V(0.44, 0.54)) + 0.12 + space.distance(V(0.56, 0.54), b);
    CHECK(r.cost <= 1.05 * via);
    CHECK(valid_fine(space, test::narrow_passage_2d(0.1), r.path, 0.01));
    CHECK(r.stats.batches >= 2);
  }
}

namespace {
/// A 7-D world of random C-space balls (kept away from the two query corners).
template <int N>
test::ToyChecker<N> random_balls(std::size_t count, double radius, std::uint64_t seed, int dim) {
  test::ToyChecker<N> w;
  Rng rng(seed);
  while (w.balls.size() < count) {
    Eigen::Matrix<double, N, 1> c(dim);
    for (int i = 0; i < dim; ++i) c[i] = rng.uniform(-3.0, 3.0);
    const auto corner = Eigen::Matrix<double, N, 1>::Constant(dim, 2.5);
    if ((c - corner).norm() < radius + 0.3 || (c + corner).norm() < radius + 0.3) continue;  // keep the corners free
    w.balls.push_back({c, radius});
  }
  return w;
}
}  // namespace

TEMPLATE_TEST_CASE("planner laws: 7-D, static and dynamic size", "[motion][planner]", RrtcPlanner, RrtcLazyPlanner, BitStarPlanner) {
  const double res = 0.05;
  SECTION("JointSpace<7>") {
    using V = Eigen::Matrix<double, 7, 1>;
    const JointSpace<7> space(V::Constant(-3.0), V::Constant(3.0));
    const auto world0 = random_balls<7>(40, 1.0, 3, 7);
    for (std::uint64_t seed : {1u, 2u}) {
      auto world = test::inflated(world0, res);
      DiscreteMotionValidator<JointSpace<7>, test::ToyChecker<7>> checker(space, world, res);
      const V a = V::Constant(-2.5), b = V::Constant(2.5);
      const auto r = TestType::solve(space, checker, make_problem<V>(a, b), Budget::of_seconds(10), seed);
      REQUIRE(r.ok());
      CHECK(r.path.front() == a);
      CHECK(r.path.back() == b);
      CHECK(valid_fine(space, world0, r.path, res));
    }
  }
  SECTION("JointSpace<Eigen::Dynamic>") {
    using V = Eigen::VectorXd;
    const DynamicJointSpace space(V::Constant(7, -3.0), V::Constant(7, 3.0));
    const auto world0 = random_balls<Eigen::Dynamic>(40, 1.0, 3, 7);
    auto world = test::inflated(world0, res);
    DiscreteMotionValidator<DynamicJointSpace, test::ToyChecker<Eigen::Dynamic>> checker(space, world, res);
    const V a = V::Constant(7, -2.5), b = V::Constant(7, 2.5);
    const auto r = TestType::solve(space, checker, make_problem<V>(a, b), Budget::of_seconds(10), 1);
    REQUIRE(r.ok());
    CHECK(r.path.front() == a);
    CHECK(r.path.back() == b);
    DiscreteMotionValidator<DynamicJointSpace, test::ToyChecker<Eigen::Dynamic>> fine(space, world, res / 10);
    CHECK(is_path_valid(fine, r.path));
  }
}
