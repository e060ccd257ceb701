// SPDX-License-Identifier: MIT
/// @file apps/plankton/cmd_build.cpp
/// `plankton build STRUCTURE`: hierarchical TAMP end to end (task plan, refinement, trajectory), writes
/// DIR/result.json and DIR/viewer.html, and verifies the result (see include/plankton/tamp/build.hpp and docs/tamp.md).
#if defined(PLANKTON_WITH_FCL) && defined(PLANKTON_WITH_KEVA)

#include <plankton/tamp.hpp>
#include <plankton/tamp/structure_input.hpp>
#include <plankton/viewer/html.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli.hpp"

namespace cmd_build {  // named, not anonymous: the CLI compiles as unity TUs (PLANKTON_UNITY_BUILD)

using namespace plankton;

tamp::RobotKind robot_kind(const std::string& r) {
  if (r == "yumi") return tamp::RobotKind::yumi;
  if (r == "fetch") return tamp::RobotKind::fetch;
  throw cli::UsageError("plankton build: --robot must be yumi or fetch (got '" + r + "')");
}

tamp::Placement parse_placement(const std::string& s) {
  std::vector<double> v;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, ',');) {
    const auto x = cli::parse_double(part);
    if (!x || !std::isfinite(*x)) throw cli::UsageError("plankton build: --placement expects X,Y,YAW numbers (got '" + s + "')");
    v.push_back(*x);
  }
  if (v.size() != 3) throw cli::UsageError("plankton build: --placement expects three values X,Y,YAW (got '" + s + "')");
  return {v[0], v[1], v[2]};
}

void print_summary(std::ostream& os, const keva::Structure& s, const std::string& robot, const tamp::BuildResult& r) {
  char buf[256];
  os << "\n" << s.name << " (" << s.planks.size() << " planks) on " << robot << "\n";
  os << "  success            " << (r.stats.success ? "yes" : "no") << "\n";
  std::snprintf(buf, sizeof buf, "  task planning      %8.3f s\n  refinement         %8.3f s\n  motion planning    %8.3f s\n"
                "  total              %8.3f s\n", r.stats.task_planning_s, r.stats.refinement_s, r.stats.motion_planning_s, r.stats.total_s);
  os << buf;
  os << "  backtracks         " << r.stats.backtracks << "\n  replans            " << r.stats.replans << "\n";
  std::snprintf(buf, sizeof buf, "  trajectory         %8.2f s, %zu points, %zu events\n", r.trajectory.duration(), r.trajectory.points.size(),
                r.events.size());
  os << buf;
  std::snprintf(buf, sizeof buf, "  placement          x %.3f  y %.3f  yaw %.3f\n", r.placement.x, r.placement.y, r.placement.yaw);
  os << buf;
}

void print_verify(std::ostream& os, const tamp::VerifyReport& rep) {
  os << "verify: " << (rep.ok ? "ok" : "FAILED") << " (" << rep.points << " points, " << rep.states << " states checked, "
     << rep.released << " planks at their targets, " << rep.stability_checks << " stable stages)\n";
  for (const auto& p : rep.problems) os << "  " << p << "\n";
}

int run_build(const std::vector<std::string>& args) {
  std::string spec, robot = "yumi", seed = "1", timeout = "300", placement, planner = "rrtconnect", scene_file, out_dir = "out";
  bool no_verify = false, quiet = false;
  cli::Parser p("plankton build",
                "Build STRUCTURE (a library name such as pi or tower:12, or a .json / .dae file) with a robot:\n"
                "generate the abstract model, plan the task, refine every action into motions (grasps, IK,\n"
                "straight-line approaches, RRT-Connect/BIT* transit and transfer), replan on geometric failures,\n"
                "write DIR/result.json (format plankton.build.v1) and verify it by independent replay.");
  p.positional("STRUCTURE", "library name (pi, tower:12, ...) or a .json / .dae structure file", &spec)
      .option("--robot", "R", "yumi (default) or fetch", &robot)
      .option("--seed", "N", "random seed (default 1): same seed, same result", &seed)
      .option("--timeout", "S", "total time budget in seconds (default 300)", &timeout)
      .option("--placement", "X,Y,YAW", "structure origin on the work table (m, m, rad); default: automatic", &placement)
      .option("--planner", "P", "rrtconnect (default) or bitstar", &planner)
      .option("--scene", "FILE", "scene JSON overriding the default scene (docs/tamp.md)", &scene_file)
      .option("--out", "DIR", "output directory (default out)", &out_dir)
      .flag("--no-verify", "do not replay the result", &no_verify)
      .flag("--quiet", "no progress on stderr", &quiet)
      .epilog("Exit codes: 0 built (and verified); 1 not built within the budget / refinement failed; 2 usage\n"
              "(also a zero budget); 3 input error (unknown structure, malformed file); 4 structure out of reach;\n"
              "5 structure not statically stable; 7 verification failed.\n"
              "Example: plankton build pi --out out/pi");
  if (!p.parse(args)) return cli::exit_ok;
  const auto kind = robot_kind(robot);
  tamp::BuildOptions o;
  const auto sd = cli::parse_int(seed);
  if (!sd || *sd < 0) throw cli::UsageError("plankton build: --seed expects a non-negative integer (got '" + seed + "')");
  o.seed = static_cast<std::uint64_t>(*sd);
  const auto to = cli::parse_double(timeout);
  if (!to) throw cli::UsageError("plankton build: --timeout expects seconds (got '" + timeout + "')");
  o.timeout = *to;
  if (!(o.timeout > 0)) throw cli::UsageError("plankton build: --timeout must be > 0 seconds (got " + timeout + ")");
  if (!placement.empty()) o.placement = parse_placement(placement);
  if (planner == "bitstar") o.refine.planner = tamp::MotionPlanner::bit_star;
  else if (planner != "rrtconnect") throw cli::UsageError("plankton build: --planner must be rrtconnect or bitstar");
  const keva::Structure s = tamp::load_structure(spec);
  if (!quiet) o.progress = [](const std::string& m) { std::cerr << "[build] " << m << "\n"; };
  auto go = [&](auto setup) -> int {
    const tamp::WorkScene scene = scene_file.empty() ? tamp::default_scene(kind, s.size) : tamp::load_work_scene(scene_file, kind, s.size);
    const tamp::BuildResult r = tamp::build_structure(s, setup, scene, o);
    std::filesystem::create_directories(out_dir);
    const std::string path = (std::filesystem::path(out_dir) / "result.json").string();
    {
      std::ofstream f(path);
      f << tamp::result_json(r, setup, scene, s).dump() << "\n";
    }
    print_summary(std::cout, s, robot, r);
    std::cout << "result: " << path << "\n";
    if (r.stats.success) {
      try {  // the browser viewer is a convenience: a missing three.js does not fail the build
        std::cout << "viewer: " << viewer::write_viewer(out_dir).string() << "\n";
      } catch (const InputError& e) {
        std::cerr << "plankton build: warning: no viewer.html: " << e.what() << "\n";
      }
    }
    if (!r.stats.success) {
      std::cerr << "plankton build: error[" << r.failure_id << "]: " << r.failure << "\n";
      if (r.failure_id == "plankton.tamp.unreachable") return 4;
      if (r.failure_id == "plankton.tamp.unstable") return 5;
      return cli::exit_failure;
    }
    if (no_verify) return cli::exit_ok;
    const auto rep = tamp::verify_result(tamp::load_result(path));
    print_verify(std::cout, rep);
    return rep.ok ? cli::exit_ok : 7;
  };
  if (kind == tamp::RobotKind::yumi) return go(tamp::yumi_setup());
  return go(tamp::fetch_setup());
}

}  // namespace cmd_build

PLANKTON_REGISTER_COMMAND("build", "build a structure: task + motion planning, result.json, verify", 5, cmd_build::run_build);

#endif
