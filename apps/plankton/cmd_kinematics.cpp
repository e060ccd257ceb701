// SPDX-License-Identifier: MIT
/// @file apps/plankton/cmd_kinematics.cpp
/// `plankton fk` and `plankton ik`: forward/inverse kinematics of the compiled YuMi and Fetch models.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <plankton/core/error.hpp>
#include <plankton/kinematics.hpp>

#include "cli.hpp"

namespace cmd_kinematics {  // named, not anonymous: the CLI compiles as unity TUs (PLANKTON_UNITY_BUILD)

using namespace plankton;
using namespace plankton::kinematics;

constexpr const char* kExit =
    "exit codes: 0 ok; 1 no solution (ik: unreachable within the budget); 2 usage error;\n"
    "3 input error (wrong number of values, non-numbers, NaN/inf)";

[[noreturn]] void input_error(const std::string& what, const std::string& field, const std::string& msg) {
  throw InputError("plankton.kinematics.cli." + what, SourceLocation{"<command line>", 0, 0, field}, msg);
}

/// Parse numeric positionals; `name` labels them in errors.
std::vector<double> parse_values(const std::vector<std::string>& tokens, std::size_t expected, const std::string& name,
                                 const std::string& meaning) {
  if (tokens.size() != expected)
    input_error("wrong_count", name,
                "expected " + std::to_string(expected) + " values (" + meaning + "), got " + std::to_string(tokens.size()));
  std::vector<double> v;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const auto d = cli::parse_double(tokens[i]);
    const std::string field = name + "[" + std::to_string(i) + "]";
    if (!d) input_error("not_a_number", field, "'" + tokens[i] + "' is not a number");
    if (!std::isfinite(*d)) input_error("not_finite", field, "'" + tokens[i] + "' is not a finite number");
    v.push_back(*d);
  }
  return v;
}

Arm parse_arm(const std::string& robot, const std::string& arm) {
  if (robot != "yumi") {
    if (!arm.empty()) throw cli::UsageError("--arm applies to --robot yumi only");
    return Arm::left;
  }
  if (arm.empty() || arm == "left") return Arm::left;
  if (arm == "right") return Arm::right;
  throw cli::UsageError("--arm must be 'left' or 'right', got '" + arm + "'");
}

void check_robot(const std::string& robot) {
  if (robot != "yumi" && robot != "fetch")
    throw cli::UsageError("--robot must be 'yumi' or 'fetch'" + (robot.empty() ? std::string() : ", got '" + robot + "'"));
}

void print_values(const double* v, int n) {
  for (int i = 0; i < n; ++i) std::printf(i ? " %.9f" : "%.9f", v[i] == 0.0 ? 0.0 : v[i]);
  std::printf("\n");
}

int run_fk(const std::vector<std::string>& args) {
  std::string robot, arm;
  std::vector<std::string> q;
  cli::Parser p("plankton fk",
                "Print the TCP pose `x y z qx qy qz qw` (base frame: yumi_body / base_link) for a configuration in\n"
                "URDF chain order: YuMi 7 values (joints 1, 2, 7, 3, 4, 5, 6), Fetch 8 values (torso first).");
  p.option("--robot", "yumi|fetch", "robot model", &robot)
      .option("--arm", "left|right", "YuMi arm (default left)", &arm)
      .rest("Q...", "joint values (rad; Fetch torso in m)", &q)
      .epilog(std::string("example: plankton fk --robot yumi --arm right 0 -2.27 -2.36 0.52 0 0.70 0\n") + kExit);
  if (!p.parse(args)) return cli::exit_ok;
  check_robot(robot);
  const Arm a = parse_arm(robot, arm);
  Pose T;
  if (robot == "yumi") {
    const auto v = parse_values(q, 7, "Q", "yumi_joint_1, 2, 7, 3, 4, 5, 6");
    const YumiArm model(a);
    T = model.tcp(Eigen::Map<const YumiArm::Config>(v.data()));
  } else {
    const auto v = parse_values(q, 8, "Q", "torso_lift, shoulder_pan, shoulder_lift, upperarm_roll, elbow_flex, "
                                           "forearm_roll, wrist_flex, wrist_roll");
    const Fetch model;
    T = model.tcp(Eigen::Map<const Fetch::Config>(v.data()));
  }
  const auto out = pose_to_array(T);
  print_values(out.data(), 7);
  return cli::exit_ok;
}

template <class Model, class Solver>
int solve_and_print(const Model& model, const Solver& solver, const Pose& target, const std::vector<double>& seed_v,
                    bool all, double budget_ms) {
  using Config = typename Model::Config;
  Config seed = (model.lower() + model.upper()) / 2;
  if (!seed_v.empty()) {
    if (static_cast<int>(seed_v.size()) != Model::dof)
      input_error("wrong_count", "--seed",
                  "expected " + std::to_string(Model::dof) + " seed values, got " + std::to_string(seed_v.size()));
    for (int i = 0; i < Model::dof; ++i) {
      if (!std::isfinite(seed_v[static_cast<std::size_t>(i)]))
        input_error("not_finite", "--seed[" + std::to_string(i) + "]", "seed values must be finite");
      seed[i] = seed_v[static_cast<std::size_t>(i)];
    }
  }
  IkOptions o;
  o.budget = Budget::of_seconds(budget_ms / 1000.0);
  const auto res = all ? solver.ik_all(target, seed, o) : solver.ik_near(target, seed, o);
  if (!res.ok()) {
    std::cerr << "plankton ik: no solution within the joint limits (status " << to_string(res.status) << ", "
              << res.stats.attempts << " attempts in " << res.stats.seconds * 1e3 << " ms): pose unreachable?\n";
    return cli::exit_failure;
  }
  for (const auto& s : res.solutions) print_values(s.data(), Model::dof);
  return cli::exit_ok;
}

int run_ik(const std::vector<std::string>& args) {
  std::string robot, arm, budget = "100";
  std::vector<std::string> pose;
  std::vector<double> seed;
  bool all = false;
  // --seed takes exactly dof values (so the pose that follows is not swallowed): find --robot first.
  int seed_count = 7;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if ((args[i] == "--robot" && i + 1 < args.size() && args[i + 1] == "fetch") || args[i] == "--robot=fetch")
      seed_count = 8;
  }
  cli::Parser p("plankton ik",
                "Solve the inverse kinematics of a TCP pose `X Y Z QX QY QZ QW` (base frame yumi_body / base_link)\n"
                "and print one solution per line in URDF chain order, nearest to the seed first. YuMi: j7 sweep +\n"
                "locked 6R Levenberg-Marquardt; Fetch: closed form over a shoulder_pan x torso sweep. A quaternion\n"
                "that is not unit (beyond 1e-6) is normalised with a warning.");
  p.option("--robot", "yumi|fetch", "robot model", &robot)
      .option("--arm", "left|right", "YuMi arm (default left)", &arm)
      .flag("--all", "print all distinct solutions found (up to 64) instead of the first", &all)
      .numbers("--seed", "Q...", "seed configuration, 7 (YuMi) or 8 (Fetch) values (default: middle of the limits)",
               &seed, seed_count)
      .option("--budget-ms", "MS", "time budget in milliseconds (default 100)", &budget)
      .rest("X Y Z QX QY QZ QW", "target TCP pose", &pose)
      .epilog(std::string("example: plankton ik --robot fetch --all 0.6 0.2 0.9 0 0 0 1\n") + kExit);
  if (!p.parse(args)) return cli::exit_ok;
  check_robot(robot);
  const Arm a = parse_arm(robot, arm);
  const auto b = cli::parse_double(budget);
  if (!b || !(*b > 0)) throw cli::UsageError("--budget-ms needs a positive number, got '" + budget + "'");
  const auto v = parse_values(pose, 7, "pose", "x y z qx qy qz qw");
  Quat q(v[6], v[3], v[4], v[5]);
  const double n = q.norm();
  if (n < 1e-9) input_error("zero_quaternion", "pose[3..6]", "the quaternion is zero");
  if (std::abs(n - 1.0) > 1e-6)
    std::cerr << "plankton ik: warning: quaternion norm is " << n << ", normalising\n";
  const Pose target = pose_from_translation_quat(Vec3(v[0], v[1], v[2]), q);
  if (robot == "yumi") {
    const YumiArm model(a);
    return solve_and_print(model, YumiIk(model), target, seed, all, *b);
  }
  const Fetch model;
  return solve_and_print(model, FetchIk(model), target, seed, all, *b);
}

}  // namespace cmd_kinematics

PLANKTON_REGISTER_COMMAND("fk", "forward kinematics: TCP pose of a YuMi arm or Fetch configuration", 40, cmd_kinematics::run_fk);
PLANKTON_REGISTER_COMMAND("ik", "inverse kinematics: joint solutions for a YuMi or Fetch TCP pose", 41, cmd_kinematics::run_ik);
