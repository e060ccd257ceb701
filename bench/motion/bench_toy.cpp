// SPDX-License-Identifier: MIT
/// @file bench/motion/bench_toy.cpp
/// plankton-bench-motion-toy [--queries N] [--seed S] [--nearest]
///
/// Motion-layer measurements without a robot (moved out of the unit tests, which assert behaviour only):
/// * default: plankton's planners on a 7-D toy world of C-space balls (a cheap analytic checker, 0.02 rad,
///   `DiscreteMotionValidator`), CSV `scenario,planner,queries,solved,median_ms,p95_ms,median_checks,median_length`;
/// * `--nearest`: kd-tree vs brute-force nearest neighbour, CSV `dim,points,insert_ns,kdtree_query_ns,brute_query_ns`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <plankton/core/budget.hpp>
#include <plankton/core/random.hpp>
#include <plankton/motion.hpp>

#include "../../apps/plankton/cli.hpp"
#include "../../tests/unit/motion/toy_worlds.hpp"

namespace {

using namespace plankton;
using namespace plankton::motion;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

/// A 7-D world of random C-space balls (kept away from the corners +-2.5).
test::ToyChecker<7> random_balls(std::size_t count, double radius, std::uint64_t seed) {
  test::ToyChecker<7> w;
  Rng rng(seed);
  while (w.balls.size() < count) {
    Eigen::Matrix<double, 7, 1> c;
    for (int i = 0; i < 7; ++i) c[i] = rng.uniform(-3.0, 3.0);
    const auto corner = Eigen::Matrix<double, 7, 1>::Constant(2.5);
    if ((c - corner).norm() < radius + 0.3 || (c + corner).norm() < radius + 0.3) continue;
    w.balls.push_back({c, radius});
  }
  return w;
}

void planners(int nqueries, std::uint64_t seed) {
  using V = Eigen::Matrix<double, 7, 1>;
  using Space = JointSpace<7>;
  using Checker = DiscreteMotionValidator<Space, test::ToyChecker<7>>;
  const Space space(V::Constant(-3.0), V::Constant(3.0));
  for (std::size_t balls : {60u, 400u}) {
    const auto world0 = random_balls(balls, 1.0, 3);
    const std::string scenario = "toy7d-balls" + std::to_string(balls);
    Rng rng(seed);
    std::vector<std::pair<V, V>> queries;
    auto world_q = world0;
    while (static_cast<int>(queries.size()) < nqueries) {
      V a, b;
      for (int i = 0; i < 7; ++i) {
        a[i] = rng.uniform(-3.0, 3.0);
        b[i] = rng.uniform(-3.0, 3.0);
      }
      if (world_q.is_valid(a) && world_q.is_valid(b)) queries.emplace_back(a, b);
    }
    auto run = [&](const char* name, auto&& solve) {
      std::vector<double> ms, checks, len;
      std::size_t solved = 0;
      for (std::size_t i = 0; i < queries.size(); ++i) {
        auto world = world0;
        Checker checker(space, world, 0.02);
        const auto r = solve(checker, make_problem<V>(queries[i].first, queries[i].second), seed * 1000003u + i);
        if (!r.ok()) continue;
        ++solved;
        ms.push_back(static_cast<double>(r.stats.total_ns) * 1e-6);
        checks.push_back(static_cast<double>(r.stats.checks));
        len.push_back(r.cost);
      }
      std::cout << scenario << "," << name << "," << queries.size() << "," << solved << "," << std::fixed
                << std::setprecision(3) << quantile(ms, 0.5) << "," << quantile(ms, 0.95) << ","
                << std::setprecision(0) << quantile(checks, 0.5) << "," << std::setprecision(3)
                << quantile(len, 0.5) << "\n";
    };
    run("plankton-rrtconnect-bruteforce-nn", [&](Checker& checker, const auto& p, std::uint64_t s) {
      RrtConnect<Space, Checker, UniformSampler<Space>, LinearNeighbors<7>> planner(space, checker);
      return planner.solve(p, Budget::of_seconds(1.0), s);
    });
    run("plankton-rrtconnect", [&](Checker& checker, const auto& p, std::uint64_t s) {
      RrtConnect<Space, Checker> planner(space, checker);
      return planner.solve(p, Budget::of_seconds(1.0), s);
    });
    run("plankton-rrtconnect-lazy", [&](Checker& checker, const auto& p, std::uint64_t s) {
      RrtConnectSettings st;
      st.lazy = true;
      RrtConnect<Space, Checker> planner(space, checker, st);
      return planner.solve(p, Budget::of_seconds(1.0), s);
    });
    run("plankton-bitstar-first", [&](Checker& checker, const auto& p, std::uint64_t s) {
      BitStarSettings st;
      st.stop_on_first_solution = true;
      BitStar<Space, Checker> planner(space, checker, st);
      return planner.solve(p, Budget::of_seconds(1.0), s);
    });
    run("plankton-bitstar-100ms", [&](Checker& checker, const auto& p, std::uint64_t s) {
      BitStar<Space, Checker> planner(space, checker);
      return planner.solve(p, Budget::of_seconds(0.1), s);
    });
  }
}

void nearest(std::uint64_t seed) {
  std::cout << "dim,points,insert_ns,kdtree_query_ns,brute_query_ns\n";
  for (int dim : {7, 8, 14, 16}) {
    for (std::size_t n : {500u, 2000u, 10000u, 50000u}) {
      Rng rng(seed);
      KdTreeNeighbors<> tree;
      LinearNeighbors<> brute;
      tree.reset(dim);
      brute.reset(dim);
      std::vector<double> p(static_cast<std::size_t>(dim));
      const auto t0 = std::chrono::steady_clock::now();
      for (std::size_t i = 0; i < n; ++i) {
        for (auto& v : p) v = rng.uniform(-2.9, 2.9);
        tree.insert(p.data());
      }
      const auto t1 = std::chrono::steady_clock::now();
      Rng rb(seed);
      for (std::size_t i = 0; i < n; ++i) {
        for (auto& v : p) v = rb.uniform(-2.9, 2.9);
        brute.insert(p.data());
      }
      const int queries = 2000;
      std::vector<std::vector<double>> qs(queries, std::vector<double>(static_cast<std::size_t>(dim)));
      for (auto& q : qs)
        for (auto& v : q) v = rng.uniform(-2.9, 2.9);
      std::uint64_t sink = 0;
      const auto t2 = std::chrono::steady_clock::now();
      for (auto& q : qs) sink += tree.nearest(q.data()).id;
      const auto t3 = std::chrono::steady_clock::now();
      for (auto& q : qs) sink += brute.nearest(q.data()).id;
      const auto t4 = std::chrono::steady_clock::now();
      auto ns = [](auto a, auto b) { return std::chrono::duration<double, std::nano>(b - a).count(); };
      std::cout << dim << "," << n << "," << std::fixed << std::setprecision(0) << ns(t0, t1) / static_cast<double>(n)
                << "," << ns(t2, t3) / queries << "," << ns(t3, t4) / queries << "\n";
      if (sink == 1) std::cerr << "";  // keep the query loops
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string queries_s, seed_s;
  bool nn = false;
  cli::Parser p("plankton-bench-motion-toy", "Motion-layer benchmarks on toy C-space worlds and nearest neighbours (CSV).");
  p.option("--queries", "N", "random valid queries per toy world (default 100)", &queries_s)
      .option("--seed", "S", "seed (default 1)", &seed_s)
      .flag("--nearest", "kd-tree vs brute-force nearest-neighbour timings instead", &nn);
  int queries = 100;
  std::uint64_t seed = 1;
  try {
    if (!p.parse(std::vector<std::string>(argv + 1, argv + argc))) return 0;
    if (!queries_s.empty()) queries = static_cast<int>(cli::parse_int(queries_s).value_or(100));
    if (!seed_s.empty()) seed = static_cast<std::uint64_t>(cli::parse_int(seed_s).value_or(1));
  } catch (const cli::UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  if (nn) {
    nearest(seed);
    return 0;
  }
  std::cout << "scenario,planner,queries,solved,median_ms,p95_ms,median_checks,median_length\n";
  planners(queries, seed);
  return 0;
}
