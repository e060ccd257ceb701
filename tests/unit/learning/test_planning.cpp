// SPDX-License-Identifier: MIT
// Learn-and-Link planning: the critical-region sampler (share of critical samples, completeness share,
// determinism), RRT-Connect with it and the multi-source variant.
#include <catch2/catch.hpp>

#include <plankton/learning.hpp>

using namespace plankton;
using namespace plankton::learning;

namespace {
Environment corridor() { return generate_environment(EnvironmentKind::corridor, 2); }
// Ground-truth-like regions: the free pixels of the corridor block (where the obstacles' bounding box is).
CriticalRegions corridor_regions(const Environment& e, const PixelGrid& g, const Image& occ) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const Rect& r : e.obstacles) {
    x0 = std::min(x0, r.x0), y0 = std::min(y0, r.y0), x1 = std::max(x1, r.x1), y1 = std::max(y1, r.y1);
  }
  Image m(g.columns, g.rows, 0.0f);
  for (int j = 0; j < g.rows; ++j)
    for (int i = 0; i < g.columns; ++i)
      if (occ.at(i, j) > 0.5f && Rect{x0, y0, x1, y1}.contains(g.center_x(i), g.center_y(j))) m.at(i, j) = 1.0f;
  return regions_from_mask(g, m);
}
}  // namespace

TEST_CASE("critical-region sampler: share p from the regions, uniform otherwise, deterministic", "[learning][sampler]") {
  Environment e;
  const Se2Space space = make_se2_space(e);
  const PixelGrid g = grid_of(e, 10);  // 1 m pixels
  Image m(10, 10, 0.0f);
  m.at(2, 7) = 1.0f;  // x in [2, 3), y in [7, 8)
  auto s = make_se2_critical_sampler(space, regions_from_mask(g, m), 0.3);
  Rng rng(4);
  Se2State q;
  int inside = 0, n = 20000;
  double theta_sum = 0.0;
  for (int k = 0; k < n; ++k) {
    s.sample(rng, q);
    CHECK(space.satisfies_bounds(q));
    if (q[0] >= 2 && q[0] < 3 && q[1] >= 7 && q[1] < 8) ++inside;
    theta_sum += q[2];
  }
  // P(inside) = p + (1 - p) * area share = 0.3 + 0.7 * 0.01
  CHECK(static_cast<double>(inside) / n == Approx(0.307).margin(0.015));
  CHECK(static_cast<double>(s.critical_draws()) / n == Approx(0.3).margin(0.015));
  // completeness share: uniform draws keep 1 - p of the samples
  CHECK(static_cast<double>(s.uniform_draws()) / n == Approx(0.7).margin(0.015));
  CHECK(std::abs(theta_sum / n) < 0.05);  // orientation uniform in [-pi, pi]
  // same seed, same samples
  auto s1 = make_se2_critical_sampler(space, regions_from_mask(g, m), 0.3), s2 = s1;
  Rng r1(9), r2(9);
  Se2State a, b;
  for (int k = 0; k < 100; ++k) {
    s1.sample(r1, a);
    s2.sample(r2, b);
    REQUIRE(a == b);
  }
  // no regions: purely uniform; bad p rejected with a stable id
  auto u = make_se2_critical_sampler(space, CriticalRegions{g, {}}, 0.9);
  u.sample(rng, q);
  CHECK(u.uniform_draws() == 1);
  try {
    (void)make_se2_critical_sampler(space, CriticalRegions{g, {}}, 1.5);
    FAIL("expected an InputError");
  } catch (const InputError& err) {
    CHECK(err.id() == "plankton.learning.sampler.probability");
  }
  CHECK_THROWS_AS(regions_from_mask(g, Image(5, 5)), InputError);
}

TEST_CASE("Learn-and-Link RRT-Connect and the multi-source variant solve a corridor, same seed same path", "[learning][planner]") {
  const Environment e = corridor();
  const Se2Space space = make_se2_space(e);
  Se2Checker checker(e);
  Se2MotionValidator v(space, checker, default_se2_resolution);
  const PixelGrid g = grid_of(e, 64);
  const Image occ = rasterize(e, g);
  const CriticalRegions regions = corridor_regions(e, g, occ);
  REQUIRE_FALSE(regions.empty());
  // start and goal on either side of the block
  Rng rng(3);
  Se2State a, b;
  const bool vertical = e.obstacles.front().y1 - e.obstacles.front().y0 > e.obstacles.front().x1 - e.obstacles.front().x0;
  do REQUIRE(random_valid_state(space, checker, rng, a)); while (vertical ? a[0] > 2.5 : a[1] > 2.5);
  do REQUIRE(random_valid_state(space, checker, rng, b)); while (vertical ? b[0] < 7.5 : b[1] < 7.5);
  const auto problem = motion::make_problem(a, b);
  Budget budget;
  budget.iterations = 200000;
  motion::RrtConnect<Se2Space, Se2MotionValidator, Se2CriticalSampler> lal(space, v, make_se2_critical_sampler(space, regions, 0.5));
  const auto r1 = lal.solve(problem, budget, 5);
  REQUIRE(r1.status == Status::solved);
  CHECK(motion::is_path_valid(v, r1.path));
  CHECK(r1.path.front() == a);
  CHECK(r1.path.back() == b);
  CHECK(lal.sampler().critical_draws() > 0);
  const auto r1b = lal.solve(problem, budget, 5);
  CHECK(r1b.path == r1.path);

  MultiSourceRrtConnect<Se2Space, Se2MotionValidator, Se2CriticalSampler> ms(space, v, make_se2_critical_sampler(space, regions, 0.5));
  const auto r2 = ms.solve(problem, budget, 5);
  REQUIRE(r2.status == Status::solved);
  CHECK(ms.tree_count() > 2);
  CHECK(motion::is_path_valid(v, r2.path));
  CHECK(r2.path.front() == a);
  CHECK(r2.path.back() == b);
  CHECK(r2.stats.states > 0);
  CHECK(r2.stats.checks > 0);
  CHECK(ms.solve(problem, budget, 5).path == r2.path);
  // invalid start / exhausted budget are reported, not thrown
  CHECK(ms.solve(motion::make_problem(Se2State(-1, 0, 0), b), budget, 1).status == Status::invalid_start);
  CHECK(ms.solve(problem, Budget::of_iterations(1), 1).status == Status::budget_exhausted);
}
