// SPDX-License-Identifier: MIT
/// @file bench/learning/bench_learning.cpp
/// plankton-bench-learning [--envs N] [--queries Q] [--seed S] [--timeout S] [--p P] [--size PX]
/// Held-out narrow-passage environments (wall_gap, rooms, corridor; seeds S, S+1, ...), regions from
/// ground-truth labels (50 traces per environment), queries whose straight workspace line crosses an obstacle.
/// Planners: uniform-rrtconnect, learn-and-link-rrtconnect, learn-and-link-multisource, and with OMPL 1.5
/// ompl-rrtconnect and ompl-prm (same Se2Checker, same discretised motion validator, range 0.2 x extent).
/// CSV to stdout: planner,envs,queries,solved,median_ms,p95_ms,median_states,median_checks
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <plankton/learning.hpp>

#if defined(PLANKTON_BENCH_OMPL)
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#endif

namespace {

using namespace plankton;
using namespace plankton::learning;

struct Run {
  double ms = 0;
  double states = 0, checks = 0;
  bool solved = false;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

bool crosses_obstacle(const Environment& env, const Se2State& a, const Se2State& b) {
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 200.0;
    for (const Rect& r : env.obstacles)
      if (r.contains(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))) return true;
  }
  return false;
}

#if defined(PLANKTON_BENCH_OMPL)
namespace ob = ompl::base;
namespace og = ompl::geometric;

Se2State to_state(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return Se2State(v->values[0], v->values[1], v->values[2]);
}

class OmplValidity : public ob::StateValidityChecker {
 public:
  OmplValidity(const ob::SpaceInformationPtr& si, Se2MotionValidator* v) : ob::StateValidityChecker(si), v_(v) {}
  bool isValid(const ob::State* s) const override { return v_->is_valid(to_state(s)); }

 private:
  Se2MotionValidator* v_;
};

// plankton's discretised motion validator (b first, bisection order), counted by the same checker.
class OmplMotion : public ob::MotionValidator {
 public:
  OmplMotion(const ob::SpaceInformationPtr& si, Se2MotionValidator* v) : ob::MotionValidator(si), v_(v) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = v_->is_motion_valid(to_state(s1), to_state(s2));
    if (ok) ++valid_; else ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    const Se2State a = to_state(s1), b = to_state(s2);
    const std::int64_t n = motion::segment_steps(a, b, v_->resolution());
    for (std::int64_t i = 1; i <= n; ++i) {  // sequential: the last valid state is needed
      const double t = static_cast<double>(i) / static_cast<double>(n);
      if (!v_->is_valid(Se2State(a + (b - a) * t))) {
        const double tv = static_cast<double>(i - 1) / static_cast<double>(n);
        if (last.first) si_->getStateSpace()->interpolate(s1, s2, tv, last.first);
        last.second = tv;
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

 private:
  Se2MotionValidator* v_;
};

Run ompl_solve(const Environment& env, Se2MotionValidator& v, const Se2State& a, const Se2State& b, bool prm, double seconds) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, 0.0);
  bounds.setHigh(0, env.width);
  bounds.setLow(1, 0.0);
  bounds.setHigh(1, env.height);
  bounds.setLow(2, -M_PI);
  bounds.setHigh(2, M_PI);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<OmplValidity>(si, &v));
  si->setMotionValidator(std::make_shared<OmplMotion>(si, &v));
  si->setup();
  ob::ScopedState<> s(space), g(space);
  for (unsigned i = 0; i < 3; ++i) {
    s[i] = a[static_cast<Eigen::Index>(i)];
    g[i] = b[static_cast<Eigen::Index>(i)];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  auto obj = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  obj->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));  // PRM: stop at the first solution
  pdef->setOptimizationObjective(obj);
  ob::PlannerPtr planner;
  if (prm)
    planner = std::make_shared<og::PRM>(si);
  else
    planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const std::uint64_t c0 = v.checks();
  Stopwatch w;
  const ob::PlannerStatus st = planner->solve(ob::timedPlannerTerminationCondition(seconds));
  Run r;
  r.ms = w.seconds() * 1e3;
  r.checks = static_cast<double>(v.checks() - c0);
  r.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
  ob::PlannerData pd(si);
  planner->getPlannerData(pd);
  r.states = static_cast<double>(pd.numVertices());
  return r;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  int n_envs = 9, queries = 100, size = 128;
  std::uint64_t seed = 1000000;
  double timeout = 5.0, prob = 0.5;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--envs") n_envs = std::atoi(argv[i + 1]);
    else if (a == "--queries") queries = std::atoi(argv[i + 1]);
    else if (a == "--seed") seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (a == "--timeout") timeout = std::atof(argv[i + 1]);
    else if (a == "--p") prob = std::atof(argv[i + 1]);
    else if (a == "--size") size = std::atoi(argv[i + 1]);
    else {
      std::cerr << "usage: plankton-bench-learning [--envs N] [--queries Q] [--seed S] [--timeout S] [--p P] [--size PX]\n";
      return 2;
    }
  }
#if defined(PLANKTON_BENCH_OMPL)
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const int planners = 5;
#else
  const int planners = 3;
#endif
  const char* names[5] = {"uniform-rrtconnect", "learn-and-link-rrtconnect", "learn-and-link-multisource", "ompl-rrtconnect",
                          "ompl-prm"};
  std::vector<Run> runs[5];
  const EnvironmentKind kinds[3] = {EnvironmentKind::wall_gap, EnvironmentKind::rooms, EnvironmentKind::corridor};
  for (int k = 0; k < n_envs; ++k) {
    const Environment env = generate_environment(kinds[k % 3], seed + static_cast<std::uint64_t>(k));
    const PixelGrid g = grid_of(env, size);
    PipelineSettings ps;
    ps.resolution = size;
    ps.heldout_queries = 0;
    const CriticalRegions regions = regions_from_clusters(g, connected_clusters(make_sample(env, ps, env.seed).label, 4));
    const Se2Space space = make_se2_space(env);
    Se2Checker checker(env);
    Se2MotionValidator v(space, checker, default_se2_resolution);
    motion::RrtConnect<Se2Space, Se2MotionValidator> uni(space, v);
    motion::RrtConnect<Se2Space, Se2MotionValidator, Se2CriticalSampler> lal(space, v, make_se2_critical_sampler(space, regions, prob));
    MultiSourceRrtConnect<Se2Space, Se2MotionValidator, Se2CriticalSampler> ms(space, v, make_se2_critical_sampler(space, regions, prob));
    Rng rng(env.seed ^ 0xBE7C4ULL);  // the same queries as `plankton learn bench`
    for (int q = 0; q < queries;) {
      Se2State a, b;
      if (!random_valid_state(space, checker, rng, a) || !random_valid_state(space, checker, rng, b)) break;
      if (!crosses_obstacle(env, a, b)) continue;
      ++q;
      const auto problem = motion::make_problem(a, b);
      const std::uint64_t qs = rng();
      const Budget budget = Budget::of_seconds(timeout);
      auto record = [&](int w, const motion::PlannerResult<Se2State>& r) {
        runs[w].push_back({static_cast<double>(r.stats.total_ns) * 1e-6, static_cast<double>(r.stats.states),
                           static_cast<double>(r.stats.checks), r.status == Status::solved});
      };
      record(0, uni.solve(problem, budget, qs));
      record(1, lal.solve(problem, budget, qs));
      record(2, ms.solve(problem, budget, qs));
#if defined(PLANKTON_BENCH_OMPL)
      ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(qs & 0x7fffffff) + 1);
      runs[3].push_back(ompl_solve(env, v, a, b, false, timeout));
      ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(qs & 0x7fffffff) + 1);
      runs[4].push_back(ompl_solve(env, v, a, b, true, timeout));
#endif
    }
  }
  std::cout << "planner,envs,queries,solved,median_ms,p95_ms,median_states,median_checks\n";
  for (int w = 0; w < planners; ++w) {
    std::vector<double> t, s, c;
    std::size_t solved = 0;
    for (const Run& r : runs[w]) {
      t.push_back(r.ms);
      s.push_back(r.states);
      c.push_back(r.checks);
      solved += r.solved;
    }
    std::cout << names[w] << "," << n_envs << "," << runs[w].size() << "," << solved << "," << std::fixed << std::setprecision(3)
              << quantile(t, 0.5) << "," << quantile(t, 0.95) << "," << std::setprecision(0) << quantile(s, 0.5) << ","
              << quantile(c, 0.5) << "\n";
  }
  return 0;
}
