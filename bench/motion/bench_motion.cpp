// SPDX-License-Identifier: MIT
/// @file bench/motion/bench_motion.cpp
/// plankton-bench-motion [--queries N] [--seed S] [--scenario NAME] [--bitstar-time S] [--rrt-time S]
///
/// Random valid queries per scenario; for each query plankton's RRT-Connect and BIT*, and (when built with OMPL)
/// OMPL 1.5's RRTConnect and BITstar, all with the *same* collision checker (collision::RobotChecker, same
/// resolution, same motion validator: OMPL's StateValidityChecker / MotionValidator wrap it). Raw planner output
/// (no shortcutting). CSV on stdout:
/// scenario,planner,queries,solved,median_ms,p95_ms,median_checks,median_length
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <plankton/collision.hpp>
#include <plankton/core/budget.hpp>
#include <plankton/core/random.hpp>
#include <plankton/core/stopwatch.hpp>
#include <plankton/kinematics/fetch.hpp>
#include <plankton/kinematics/yumi.hpp>
#include <plankton/motion/bit_star.hpp>
#include <plankton/motion/rrt_connect.hpp>
#include <plankton/motion/space.hpp>

#include "../../apps/plankton/cli.hpp"

#if defined(PLANKTON_BENCH_OMPL)
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#endif

namespace {

using namespace plankton;
using collision::Geometry;
using collision::World;

struct Sample {
  bool solved = false;
  double ms = 0;
  std::uint64_t checks = 0;
  double length = 0;
  std::uint64_t path_checks = 0;  ///< state checks needed to verify the returned path once at the resolution
};

/// State checks that verifying `path` once costs at joint resolution `res` (interior states + end state per edge).
template <class Path>
std::uint64_t path_checks(const Path& path, double res) {
  std::uint64_t n = 0;
  for (std::size_t i = 1; i < path.size(); ++i) n += static_cast<std::uint64_t>(motion::segment_steps(path[i - 1], path[i], res));
  return n;
}

struct Row {
  std::string scenario, planner;
  std::vector<Sample> samples;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

void print(const Row& r) {
  std::vector<double> ms, checks, length;
  int solved = 0;
  for (const auto& s : r.samples) {
    if (!s.solved) continue;
    ++solved;
    ms.push_back(s.ms);
    checks.push_back(static_cast<double>(s.checks));
    length.push_back(s.length);
  }
  std::cout << r.scenario << "," << r.planner << "," << r.samples.size() << "," << solved << "," << std::fixed
            << std::setprecision(3) << quantile(ms, 0.5) << "," << quantile(ms, 0.95) << "," << std::setprecision(0)
            << quantile(checks, 0.5) << "," << std::setprecision(3) << quantile(length, 0.5) << "\n";
  // stderr: how much of the work was verifying the returned path (a floor for any planner returning it)
  std::vector<double> share, pchecks;
  for (const auto& s : r.samples)
    if (s.solved && s.checks > 0) {
      share.push_back(static_cast<double>(s.path_checks) / static_cast<double>(s.checks));
      pchecks.push_back(static_cast<double>(s.path_checks));
    }
  std::cerr << "# " << r.scenario << "," << r.planner << ": median path checks " << std::fixed << std::setprecision(0)
            << quantile(pchecks, 0.5) << ", median path checks / all checks " << std::setprecision(2)
            << quantile(share, 0.5) << "\n";
}

/// A scenario: a checker factory, a region test for start and goal TCP positions.
template <class Checker>
struct Scenario {
  std::string name;
  std::function<Checker()> make;
  std::function<bool(const Vec3&)> start_region, goal_region;
};

template <class Checker, class Config>
Config draw(Checker& c, Rng& rng, const std::function<bool(const Vec3&)>& region) {
  const Config lo = c.robot().lower(), hi = c.robot().upper();
  for (;;) {
    Config q = lo;
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = rng.uniform(lo[i], hi[i]);
    if (region(c.tcp_pose(q).translation()) && c.is_valid(q)) return q;
  }
}

#if defined(PLANKTON_BENCH_OMPL)
namespace ob = ompl::base;
namespace og = ompl::geometric;

template <class Checker, class Config>
class OmplValidity : public ob::StateValidityChecker {
 public:
  OmplValidity(const ob::SpaceInformationPtr& si, Checker* c) : ob::StateValidityChecker(si), c_(c) {}
  bool isValid(const ob::State* s) const override {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (Eigen::Index i = 0; i < q_.size(); ++i) q_[i] = v->values[i];
    return c_->is_valid(q_);
  }

 private:
  Checker* c_;
  mutable Config q_;
};

// The same motion validator as plankton's planners use: RobotChecker::is_motion_valid (b first, bisection order).
template <class Checker, class Config>
class OmplMotion : public ob::MotionValidator {
 public:
  OmplMotion(const ob::SpaceInformationPtr& si, Checker* c) : ob::MotionValidator(si), c_(c) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    copy(s1, a_);
    copy(s2, b_);
    const bool ok = c_->is_motion_valid(a_, b_);
    if (ok) ++valid_; else ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    copy(s1, a_);
    copy(s2, b_);
    const std::int64_t n = motion::segment_steps(a_, b_, c_->settings().resolution);
    for (std::int64_t i = 1; i <= n; ++i) {  // sequential: the last valid state is needed
      const double t = static_cast<double>(i) / static_cast<double>(n);
      Config q = a_ + (b_ - a_) * t;
      if (!c_->is_valid(q)) {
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
  static void copy(const ob::State* s, Config& q) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = v->values[i];
  }
  Checker* c_;
  mutable Config a_, b_;
};

template <class Checker, class Config>
Sample ompl_solve(Checker& c, const Config& start, const Config& goal, bool bitstar, double seconds) {
  const int n = static_cast<int>(start.size());
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds b(static_cast<unsigned>(n));
  for (int i = 0; i < n; ++i) {
    b.setLow(static_cast<unsigned>(i), c.robot().lower()[i]);
    b.setHigh(static_cast<unsigned>(i), c.robot().upper()[i]);
  }
  space->setBounds(b);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<OmplValidity<Checker, Config>>(si, &c));
  si->setMotionValidator(std::make_shared<OmplMotion<Checker, Config>>(si, &c));
  si->setup();
  ob::ScopedState<> s(space), g(space);
  for (int i = 0; i < n; ++i) {
    s[static_cast<unsigned>(i)] = start[i];
    g[static_cast<unsigned>(i)] = goal[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  ob::PlannerPtr planner;
  if (bitstar)
    planner = std::make_shared<og::BITstar>(si);
  else
    planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  c.reset_counters();
  Stopwatch w;
  const ob::PlannerStatus st = planner->solve(ob::timedPlannerTerminationCondition(seconds));
  Sample out;
  out.ms = w.seconds() * 1e3;
  out.checks = c.checks();
  out.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
  if (out.solved) {
    const auto* pg = pdef->getSolutionPath()->as<og::PathGeometric>();
    out.length = pg->length();
    std::vector<Config> path;
    for (std::size_t i = 0; i < pg->getStateCount(); ++i) {
      const auto* v = pg->getState(static_cast<unsigned>(i))->as<ob::RealVectorStateSpace::StateType>();
      Config q = start;
      for (int d = 0; d < n; ++d) q[d] = v->values[d];
      path.push_back(q);
    }
    out.path_checks = path_checks(path, c.settings().resolution);
  }
  return out;
}
#endif

struct Options {
  int queries = 100;
  std::uint64_t seed = 1;
  std::string scenario;
  double bitstar_time = 0.2, rrt_time = 5.0;
  bool checker_cost = false;
};

/// --checker-cost: per-state cost of the scenario's checker on uniformly random configurations (what the planners'
/// samples and segment states look like) and of the FK call it makes, best of 5 rounds of 20000 states.
template <class Checker>
void checker_cost(const Scenario<Checker>& sc, const Options& o) {
  using Config = typename Checker::Config;
  Checker c = sc.make();
  Rng rng(o.seed);
  const Config lo = c.robot().lower(), hi = c.robot().upper();
  std::vector<Config> qs(20000, lo);
  for (auto& q : qs)
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = rng.uniform(lo[i], hi[i]);
  double best_check = 1e300, best_fk = 1e300;
  std::size_t valid = 0;
  double sink = 0;
  for (int round = 0; round < 5; ++round) {
    valid = 0;
    Stopwatch w;
    for (const auto& q : qs) valid += c.is_valid(q);
    best_check = std::min(best_check, w.seconds() * 1e9 / static_cast<double>(qs.size()));
    Stopwatch f;
    for (const auto& q : qs) sink += c.tcp_pose(q).translation().x();
    best_fk = std::min(best_fk, f.seconds() * 1e9 / static_cast<double>(qs.size()));
  }
  std::cout << sc.name << "," << qs.size() << "," << std::setprecision(3) << std::fixed
            << static_cast<double>(valid) / static_cast<double>(qs.size()) << "," << std::setprecision(1) << best_check
            << "," << best_fk << "\n";
  if (sink == 12345.678) std::cout << "";  // keep the FK loop
}

template <class Checker>
void run(const Scenario<Checker>& sc, const Options& o) {
  using Config = typename Checker::Config;
  Checker c = sc.make();
  const motion::JointSpace<Config::RowsAtCompileTime> space(c.robot().lower(), c.robot().upper());
  Rng rng(o.seed);
  std::vector<std::pair<Config, Config>> qs;
  for (int k = 0; k < o.queries; ++k) {
    Config a = draw<Checker, Config>(c, rng, sc.start_region);
    Config b = draw<Checker, Config>(c, rng, sc.goal_region);
    if (c.is_motion_valid(a, b)) {  // keep only queries a straight line does not solve
      --k;
      continue;
    }
    qs.emplace_back(a, b);
  }
  Row rrt{sc.name, "plankton-rrtconnect", {}}, bit{sc.name, "plankton-bitstar", {}};
  Row lazy{sc.name, "plankton-rrtconnect-lazy", {}};
  Row ortt{sc.name, "ompl-rrtconnect", {}}, obit{sc.name, "ompl-bitstar", {}};
  motion::RrtConnect<decltype(space), Checker> rrt_planner(space, c);
  motion::RrtConnectSettings lazy_settings;
  lazy_settings.lazy = true;
  motion::RrtConnect<decltype(space), Checker> lazy_planner(space, c, lazy_settings);
  motion::BitStar<decltype(space), Checker> bit_planner(space, c);
  for (std::size_t k = 0; k < qs.size(); ++k) {
    const auto problem = motion::make_problem(qs[k].first, qs[k].second);
    const std::uint64_t seed = o.seed * 1000003u + k;
    {
      c.reset_counters();
      Stopwatch w;
      auto r = rrt_planner.solve(problem, Budget::of_seconds(o.rrt_time), seed);
      rrt.samples.push_back({r.status == Status::solved, w.seconds() * 1e3, c.checks(), r.cost,
                          path_checks(r.path, c.settings().resolution)});
    }
    {
      c.reset_counters();
      Stopwatch w;
      auto r = lazy_planner.solve(problem, Budget::of_seconds(o.rrt_time), seed);
      lazy.samples.push_back({r.status == Status::solved, w.seconds() * 1e3, c.checks(), r.cost,
                          path_checks(r.path, c.settings().resolution)});
    }
    {
      c.reset_counters();
      Stopwatch w;
      auto r = bit_planner.solve(problem, Budget::of_seconds(o.bitstar_time), seed);
      bit.samples.push_back({r.status == Status::solved, w.seconds() * 1e3, c.checks(), r.cost,
                          path_checks(r.path, c.settings().resolution)});
    }
#if defined(PLANKTON_BENCH_OMPL)
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed & 0x7fffffff) + 1);
    ortt.samples.push_back(ompl_solve(c, qs[k].first, qs[k].second, false, o.rrt_time));
    obit.samples.push_back(ompl_solve(c, qs[k].first, qs[k].second, true, o.bitstar_time));
#endif
  }
  print(rrt);
  print(lazy);
#if defined(PLANKTON_BENCH_OMPL)
  print(ortt);
#endif
  print(bit);
#if defined(PLANKTON_BENCH_OMPL)
  print(obit);
  // paired comparison: path costs of the queries *both* BIT* implementations solved (medians over different
  // solved sets can mislead when the solve rates differ)
  std::vector<double> ratio;
  int plankton_lower = 0;
  for (std::size_t k = 0; k < bit.samples.size(); ++k) {
    if (!bit.samples[k].solved || !obit.samples[k].solved) continue;
    ratio.push_back(bit.samples[k].length / obit.samples[k].length);
    plankton_lower += bit.samples[k].length <= obit.samples[k].length;
  }
  if (!ratio.empty()) {
    std::sort(ratio.begin(), ratio.end());
    std::cerr << sc.name << ": bitstar paired on " << ratio.size() << " queries solved by both: median cost ratio plankton/ompl "
              << std::setprecision(3) << std::fixed << ratio[ratio.size() / 2] << ", plankton cost <= ompl in "
              << plankton_lower << "\n";
  }
#endif
}

bool in_box(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

// YuMi on its work table (top at z = -0.1 in yumi_body): a plank station on the left, a structure in the middle
// with placed planks around it.
World yumi_station_world() {
  World w;
  w.add("work_table", Geometry::box(0.8, 1.2, 0.05), translation(0.55, 0, -0.125));
  w.add("plank_station", Geometry::box(0.12, 0.16, 0.06), translation(0.35, 0.35, -0.07));
  w.add("structure", Geometry::box(0.117, 0.117, 0.14), translation(0.45, 0.0, -0.03));
  for (int i = 0; i < 4; ++i) {
    const double a = i * M_PI / 2;
    w.add("plank_" + std::to_string(i), Geometry::box(0.117, 0.0234, 0.0078),
          translation(0.45 + 0.12 * std::cos(a), 0.12 * std::sin(a), -0.0961) * rotation(Vec3::UnitZ(), a + M_PI / 2));
  }
  w.add("plank_top", Geometry::box(0.117, 0.0234, 0.0078), translation(0.45, 0, 0.0439));
  return w;
}

// A shelf in front of YuMi with a 12 cm high slot: goals inside the slot.
World yumi_shelf_world() {
  World w;
  w.add("work_table", Geometry::box(0.8, 1.2, 0.05), translation(0.55, 0, -0.125));
  w.add("shelf_bottom", Geometry::box(0.25, 0.4, 0.02), translation(0.5, 0.1, 0.0));
  w.add("shelf_top", Geometry::box(0.25, 0.4, 0.02), translation(0.5, 0.1, 0.14));
  w.add("shelf_back", Geometry::box(0.02, 0.4, 0.16), translation(0.635, 0.1, 0.07));
  w.add("shelf_left", Geometry::box(0.25, 0.02, 0.16), translation(0.5, 0.31, 0.07));
  return w;
}

// Fetch in front of a 72 cm table with objects on it.
World fetch_table_world() {
  World w;
  w.add("table", Geometry::box(0.6, 1.2, 0.72), translation(0.95, 0, 0.36));
  w.add("box_on_table", Geometry::box(0.15, 0.15, 0.25), translation(0.85, 0.1, 0.845));
  w.add("bottle", Geometry::capsule(0.035, 0.18), translation(0.8, -0.2, 0.845));
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string queries_s, seed_s, bit_s, rrt_s;
  cli::Parser p("plankton-bench-motion", "Motion-planning benchmark: plankton vs OMPL 1.5 with the same checker (CSV).");
  p.option("--queries", "N", "random valid queries per scenario (default 100)", &queries_s)
      .option("--seed", "S", "seed (default 1)", &seed_s)
      .option("--scenario", "NAME", "run one scenario (yumi-station-to-structure, yumi-narrow-shelf, fetch-over-table)",
              &o.scenario)
      .option("--bitstar-time", "S", "BIT* budget per query, both implementations (default 0.2)", &bit_s)
      .option("--rrt-time", "S", "RRT-Connect budget per query (default 5)", &rrt_s)
      .flag("--checker-cost", "instead: per-state checker and FK cost per scenario (CSV scenario,states,valid_fraction,"
            "ns_per_check,ns_per_fk)", &o.checker_cost);
  try {
    if (!p.parse(std::vector<std::string>(argv + 1, argv + argc))) return 0;
    if (!queries_s.empty()) o.queries = static_cast<int>(cli::parse_int(queries_s).value_or(100));
    if (!seed_s.empty()) o.seed = static_cast<std::uint64_t>(cli::parse_int(seed_s).value_or(1));
    if (!bit_s.empty()) o.bitstar_time = cli::parse_double(bit_s).value_or(0.2);
    if (!rrt_s.empty()) o.rrt_time = cli::parse_double(rrt_s).value_or(5.0);
  } catch (const cli::UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
#if defined(PLANKTON_BENCH_OMPL)
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
#endif
  collision::CheckerSettings s;
  s.resolution = 0.02;
  using YC = collision::RobotChecker<kinematics::YumiArm>;
  using FC = collision::RobotChecker<kinematics::Fetch>;
  const Scenario<YC> station{"yumi-station-to-structure",
                             [&] { return collision::yumi_checker(kinematics::Arm::left, yumi_station_world(), s); },
                             [](const Vec3& t) { return in_box(t, Vec3(0.25, 0.25, -0.02), Vec3(0.45, 0.5, 0.12)); },
                             [](const Vec3& t) { return in_box(t, Vec3(0.3, -0.15, 0.06), Vec3(0.6, 0.15, 0.2)); }};
  const Scenario<YC> shelf{"yumi-narrow-shelf",
                           [&] { return collision::yumi_checker(kinematics::Arm::left, yumi_shelf_world(), s); },
                           [](const Vec3& t) { return in_box(t, Vec3(0.2, 0.3, 0.05), Vec3(0.45, 0.55, 0.3)); },
                           [](const Vec3& t) { return in_box(t, Vec3(0.42, -0.05, 0.03), Vec3(0.58, 0.25, 0.11)); }};
  const Scenario<FC> fetch{"fetch-over-table", [&] { return collision::fetch_checker(fetch_table_world(), s); },
                           [](const Vec3& t) { return in_box(t, Vec3(0.3, -0.5, 0.3), Vec3(0.6, 0.5, 0.7)); },
                           [](const Vec3& t) { return in_box(t, Vec3(0.7, -0.4, 0.8), Vec3(1.0, 0.4, 1.1)); }};
  if (o.checker_cost) {
    std::cout << "scenario,states,valid_fraction,ns_per_check,ns_per_fk\n";
    bool any = false;
    if (o.scenario.empty() || o.scenario == station.name) checker_cost(station, o), any = true;
    if (o.scenario.empty() || o.scenario == fetch.name) checker_cost(fetch, o), any = true;
    if (o.scenario.empty() || o.scenario == shelf.name) checker_cost(shelf, o), any = true;
    return any ? 0 : 2;
  }
  std::cout << "scenario,planner,queries,solved,median_ms,p95_ms,median_checks,median_length\n";
  bool any = false;
  if (o.scenario.empty() || o.scenario == station.name) run(station, o), any = true;
  if (o.scenario.empty() || o.scenario == fetch.name) run(fetch, o), any = true;
  if (o.scenario.empty() || o.scenario == shelf.name) run(shelf, o), any = true;
  if (!any) {
    std::cerr << "plankton-bench-motion: unknown scenario '" << o.scenario << "'\n";
    return 2;
  }
  return 0;
}
