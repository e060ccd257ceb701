// SPDX-License-Identifier: MIT
/// @file apps/plankton/cmd_motion.cpp
/// `plankton motion`: plan one joint-space query for YuMi (one arm, the other tucked) or Fetch (torso + arm) in a
/// scene of obstacles, with plankton's RRT-Connect or BIT* and the FCL-backed checker, then shortcut the path.
#if defined(PLANKTON_WITH_FCL)

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <plankton/collision.hpp>
#include <plankton/core/budget.hpp>
#include <plankton/core/error.hpp>
#include <plankton/core/stopwatch.hpp>
#include <plankton/kinematics/fetch.hpp>
#include <plankton/kinematics/yumi.hpp>
#include <plankton/motion/bit_star.hpp>
#include <plankton/motion/path_simplify.hpp>
#include <plankton/motion/rrt_connect.hpp>
#include <plankton/motion/space.hpp>

#include "cli.hpp"

namespace cmd_motion {  // named, not anonymous: the CLI compiles as unity TUs (PLANKTON_UNITY_BUILD)

using namespace plankton;

constexpr const char* kEpilog =
    "YuMi queries move one arm (7 values, URDF chain order: joints 1, 2, 7, 3, 4, 5, 6); the other arm is held at\n"
    "the tuck pose (left 0.05 -2.2 2.3 0.5 0 0.7 0, right 0 -2.25 -2.35 0.5 0 0.7 0; docs/collision.md).\n"
    "Fetch queries are 8 values, torso_lift_joint first. Poses in the scene are in the robot base frame.\n\n"
    "exit codes: 0 solved; 1 not solved within the budget; 2 usage error; 3 invalid input (malformed scene,\n"
    "wrong number of values, start/goal outside the joint limits or in collision, naming what collides)\n\n"
    "example: plankton motion --robot yumi --arm left --scene examples/scenes/yumi_table.json \\\n"
    "           --start 0.05 -2.2 2.3 0.5 0 0.7 0 --goal -0.6 -0.5 1.2 0.3 0.5 0.9 0 --json";

[[noreturn]] void input_error(const std::string& what, const std::string& field, const std::string& msg) {
  throw InputError("plankton.motion.cli." + what, SourceLocation{"<command line>", 0, 0, field}, msg);
}

template <class Config>
Config to_config(const std::vector<double>& v, int dof, const std::string& name, const std::string& meaning) {
  if (static_cast<int>(v.size()) != dof)
    input_error("wrong_count", name,
                "expected " + std::to_string(dof) + " values (" + meaning + "), got " + std::to_string(v.size()));
  Config q;
  for (int i = 0; i < dof; ++i) {
    if (!std::isfinite(v[static_cast<std::size_t>(i)]))
      input_error("not_finite", name + "[" + std::to_string(i) + "]", "value is not a finite number");
    q[i] = v[static_cast<std::size_t>(i)];
  }
  return q;
}

struct Options {
  std::string robot, arm = "left", scene, planner = "rrtconnect";
  std::vector<double> start, goal;
  double timeout = 5.0, resolution = 0.02;
  long long seed = 1;
  bool json = false;
};

template <class Checker, class Config>
int plan(Checker& checker, const Config& start, const Config& goal, const Options& o, const std::string& meaning) {
  auto validate = [&](const Config& q, const char* which) {
    const collision::StateReport r = checker.explain(q);
    if (r.valid()) return;
    const std::string field = std::string("--") + which;
    if (r.violation == collision::Violation::joint_limits)
      input_error(std::string(which) + "_out_of_limits", field,
                  std::string(which) + " outside the joint limits: " + r.describe());
    input_error(std::string(which) + "_in_collision", field, std::string(which) + " in collision: " + r.describe());
  };
  validate(start, "start");
  validate(goal, "goal");

  const motion::JointSpace<Config::RowsAtCompileTime> space(checker.robot().lower(), checker.robot().upper());
  const auto problem = motion::make_problem(start, goal);
  const Budget budget = Budget::of_seconds(o.timeout);
  checker.reset_counters();
  Stopwatch watch;
  motion::PlannerResult<Config> res;
  if (o.planner == "rrtconnect") {
    motion::RrtConnect<decltype(space), Checker> planner(space, checker);
    res = planner.solve(problem, budget, static_cast<std::uint64_t>(o.seed));
  } else {
    motion::BitStar<decltype(space), Checker> planner(space, checker);
    res = planner.solve(problem, budget, static_cast<std::uint64_t>(o.seed));
  }
  const bool solved = has_solution(res.status);
  double length = 0;
  if (solved) {
    (void)motion::simplify_path(space, checker, res.path, motion::SimplifySettings{}, Budget{},
                                static_cast<std::uint64_t>(o.seed));
    length = motion::path_length(space, res.path);
  }
  const double seconds = watch.seconds();
  const std::string status(to_string(res.status));
  if (o.json) {
    nlohmann::json j;
    j["status"] = status;
    j["time_s"] = seconds;
    j["checks"] = checker.checks();
    j["length"] = solved ? nlohmann::json(length) : nlohmann::json(nullptr);
    nlohmann::json path = nlohmann::json::array();
    for (const auto& q : res.path) path.push_back(std::vector<double>(q.data(), q.data() + q.size()));
    j["path"] = path;
    j["robot"] = o.robot;
    if (o.robot == "yumi") j["arm"] = o.arm;
    j["planner"] = o.planner;
    j["seed"] = o.seed;
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "status:   " << status << "\n"
              << "planner:  " << o.planner << " (seed " << o.seed << ", timeout " << o.timeout << " s, resolution "
              << o.resolution << " rad)\n"
              << "time:     " << std::fixed << std::setprecision(6) << seconds << " s\n"
              << "checks:   " << checker.checks() << "\n";
    if (solved) {
      std::cout << "length:   " << std::setprecision(4) << length << " rad\n"
                << "waypoints: " << res.path.size() << " (" << meaning << ")\n";
      for (const auto& q : res.path) {
        std::cout << " ";
        for (Eigen::Index i = 0; i < q.size(); ++i) std::cout << " " << std::setprecision(5) << q[i];
        std::cout << "\n";
      }
    }
  }
  return solved ? cli::exit_ok : cli::exit_failure;
}

int run_motion(const std::vector<std::string>& args) {
  Options o;
  std::string timeout_s, seed_s, resolution_s;
  cli::Parser p("plankton motion", "Plan a collision-free joint-space motion for YuMi (one arm) or Fetch in a scene.");
  p.option("--robot", "yumi|fetch", "robot model (required)", &o.robot)
      .option("--arm", "left|right", "YuMi arm to move (default left; the other arm is tucked)", &o.arm)
      .option("--scene", "SCENE.json", "obstacles: {\"objects\": [...]} in the robot base frame (required)", &o.scene)
      .numbers("--start", "Q...", "start configuration (YuMi: 7 values, Fetch: 8)", &o.start)
      .numbers("--goal", "Q...", "goal configuration", &o.goal)
      .option("--planner", "rrtconnect|bitstar", "planner (default rrtconnect)", &o.planner)
      .option("--timeout", "S", "planning budget in seconds (default 5; BIT* uses all of it)", &timeout_s)
      .option("--resolution", "RAD", "joint-space motion-check resolution (default 0.02)", &resolution_s)
      .option("--seed", "N", "random seed (default 1); same seed, same path", &seed_s)
      .flag("--json", "print one JSON object {status, time_s, checks, length, path, ...}", &o.json)
      .epilog(kEpilog);
  if (!p.parse(args)) return cli::exit_ok;
  if (o.robot.empty()) throw cli::UsageError("plankton motion: --robot is required (yumi or fetch)");
  if (o.robot != "yumi" && o.robot != "fetch")
    throw cli::UsageError("plankton motion: --robot must be yumi or fetch, got '" + o.robot + "'");
  if (o.arm != "left" && o.arm != "right")
    throw cli::UsageError("plankton motion: --arm must be left or right, got '" + o.arm + "'");
  if (o.planner != "rrtconnect" && o.planner != "bitstar")
    throw cli::UsageError("plankton motion: --planner must be rrtconnect or bitstar, got '" + o.planner + "'");
  if (o.scene.empty()) throw cli::UsageError("plankton motion: --scene is required");
  if (!p.given("--start") || !p.given("--goal")) throw cli::UsageError("plankton motion: --start and --goal are required");
  if (!timeout_s.empty()) {
    const auto t = cli::parse_double(timeout_s);
    if (!t || !(*t > 0) || !std::isfinite(*t)) input_error("timeout", "--timeout", "must be a positive number of seconds");
    o.timeout = *t;
  }
  if (!resolution_s.empty()) {
    const auto r = cli::parse_double(resolution_s);
    if (!r || !(*r > 0) || !std::isfinite(*r)) input_error("resolution", "--resolution", "must be a positive number");
    o.resolution = *r;
  }
  if (!seed_s.empty()) {
    const auto s = cli::parse_int(seed_s);
    if (!s) input_error("seed", "--seed", "must be an integer");
    o.seed = *s;
  }

  collision::World world = collision::load_scene(o.scene).to_world();
  collision::CheckerSettings settings;
  settings.resolution = o.resolution;
  if (o.robot == "yumi") {
    const auto arm = o.arm == "left" ? kinematics::Arm::left : kinematics::Arm::right;
    auto checker = collision::yumi_checker(arm, std::move(world), settings);
    using C = kinematics::YumiArm::Config;
    const std::string meaning = "YuMi " + o.arm + " arm, chain order";
    return plan(checker, to_config<C>(o.start, 7, "--start", meaning), to_config<C>(o.goal, 7, "--goal", meaning), o,
                meaning);
  }
  auto checker = collision::fetch_checker(std::move(world), settings);
  using C = kinematics::Fetch::Config;
  const std::string meaning = "Fetch, torso first";
  return plan(checker, to_config<C>(o.start, 8, "--start", meaning), to_config<C>(o.goal, 8, "--goal", meaning), o,
              meaning);
}

}  // namespace cmd_motion

PLANKTON_REGISTER_COMMAND("motion", "plan a collision-free arm motion in a scene (YuMi or Fetch)", 40, cmd_motion::run_motion);

#endif  // PLANKTON_WITH_FCL
