// SPDX-License-Identifier: MIT
/// @file apps/plankton/cmd_verify.cpp
/// `plankton verify DIR`: replay DIR/result.json in a kinematic simulation independent of the planner
/// (include/plankton/tamp/verify.hpp); exit 0 only if every check holds.
#if defined(PLANKTON_WITH_FCL) && defined(PLANKTON_WITH_KEVA)

#include <plankton/tamp/result.hpp>
#include <plankton/tamp/verify.hpp>

#include <filesystem>
#include <iostream>

#include "cli.hpp"

namespace cmd_verify {  // named, not anonymous: the CLI compiles as unity TUs (PLANKTON_UNITY_BUILD)

using namespace plankton;

int run_verify(const std::vector<std::string>& args) {
  std::string dir, resolution = "0.01";
  cli::Parser p("plankton verify",
                "Replay DIR/result.json (or a result file) in a kinematic simulation that shares no code with the\n"
                "planner's checks: fine-resolution collision checks with the held planks, joint position and\n"
                "velocity limits, joint steps <= 0.05 rad, rest at every event, rigid grasps, every plank released at\n"
                "its target within 1 mm / 0.5 deg, every intermediate assembly statically stable.");
  p.positional("DIR", "output directory of plankton build (or a result.json path)", &dir)
      .option("--resolution", "R", "interpolation step between trajectory points (rad, default 0.01)", &resolution)
      .epilog("Exit codes: 0 every check holds; 1 a check failed (listed on stdout); 2 usage; 3 unreadable or\n"
              "malformed result.json.");
  if (!p.parse(args)) return cli::exit_ok;
  tamp::VerifySettings vs;
  const auto r = cli::parse_double(resolution);
  if (!r || !(*r > 0) || !(*r <= 0.05)) throw cli::UsageError("plankton verify: --resolution must be in (0, 0.05]");
  vs.resolution = *r;
  const std::filesystem::path path = std::filesystem::is_directory(dir) ? std::filesystem::path(dir) / "result.json" : std::filesystem::path(dir);
  const tamp::ResultFile f = tamp::load_result(path.string());
  const tamp::VerifyReport rep = tamp::verify_result(f, vs);
  std::cout << "verify " << path.string() << ": " << (rep.ok ? "ok" : "FAILED") << "\n"
            << "  robot " << f.robot << ", structure " << f.structure_name << " (" << f.targets.size() << " planks)\n"
            << "  " << rep.points << " trajectory points, " << rep.states << " states collision-checked\n"
            << "  " << rep.released << " planks released at their targets, " << rep.stability_checks << " stable stages\n";
  for (const auto& pr : rep.problems) std::cout << "  problem: " << pr << "\n";
  return rep.ok ? cli::exit_ok : cli::exit_failure;
}

}  // namespace cmd_verify

PLANKTON_REGISTER_COMMAND("verify", "replay a build's result.json independently (collisions, limits, targets)", 6, cmd_verify::run_verify);

#endif
