// SPDX-License-Identifier: MIT
// `plankton build`, `plankton verify` and `plankton experiment` end to end: the main job (pi), its result.json
// contract, the exit codes of impossible inputs, and a small seeded experiment with its files.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "support.hpp"

using plankton::test::program;
using plankton::test::run_command;

namespace {

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("plankton build pi writes a verified result.json", "[tamp][cli]") {
  PLANKTON_REQUIRE_PROGRAM();
  const auto dir = plankton::test::scratch_dir("build-pi");
  for (const std::string robot : {"yumi", "fetch"}) {
    INFO(robot);
    const auto out = dir / robot;
    const auto r = run_command(program().string() + " build pi --robot " + robot + " --quiet --out " + out.string(), dir);
    INFO(r.out << r.err);
    REQUIRE(r.code == 0);
    REQUIRE(r.out.find("verify: ok") != std::string::npos);
    const auto j = read_json(out / "result.json");
    REQUIRE(j.at("stats").at("success").get<bool>());
    REQUIRE(j.at("structure").at("planks").size() == 3);
    const auto& pts = j.at("trajectory").at("points");
    REQUIRE(pts.size() > 10);
    const auto n = j.at("robot").at("joint_names").size();
    double t_prev = -1;
    for (const auto& p : pts) {
      REQUIRE(p.at("q").size() == n);
      REQUIRE(p.at("qd").size() == n);
      REQUIRE(p.at("t").get<double>() > t_prev);
      t_prev = p.at("t").get<double>();
    }
    REQUIRE(j.at("events").size() == 6);
    // execution fields: the robot's control period, the limits in joint order, a quality record per grasp
    REQUIRE(j.at("robot").at("control_period").get<double>() == (robot == "yumi" ? 0.004 : 0.01));
    REQUIRE(j.at("robot").at("velocity_limits").size() == n);
    REQUIRE(j.at("robot").at("acceleration_limits").size() == n);
    REQUIRE(j.at("events").at(0).at("quality").at("pad_overlap_mm").get<double>() >= 6.2);
    REQUIRE(j.at("stats").at("robot_time_s").get<double>() == Approx(t_prev));
    REQUIRE(j.at("stats").at("failures").contains("no_ik"));
    // an independent replay of the same file
    const auto v = run_command(program().string() + " verify " + out.string(), dir);
    INFO(v.out << v.err);
    REQUIRE(v.code == 0);
  }
}

TEST_CASE("plankton build rejects impossible inputs with their exit codes", "[tamp][cli]") {
  PLANKTON_REQUIRE_PROGRAM();
  const auto dir = plankton::test::scratch_dir("build-bad");
  const std::string b = program().string() + " build ";
  const std::string out = " --quiet --out " + (dir / "o").string();
  {  // unknown structure name: input error naming it
    const auto r = run_command(b + "no-such-structure" + out, dir);
    REQUIRE(r.code == 3);
    REQUIRE(r.err.find("no-such-structure") != std::string::npos);
  }
  {  // out of reach
    const auto r = run_command(b + "pi --placement 1.5,0,0" + out, dir);
    REQUIRE(r.code == 4);
    REQUIRE(r.err.find("plankton.tamp.unreachable") != std::string::npos);
  }
  {  // zero budget: a usage error
    const auto r = run_command(b + "pi --timeout 0" + out, dir);
    REQUIRE(r.code == 2);
  }
  {  // malformed placement
    const auto r = run_command(b + "pi --placement 0.4,zero,0" + out, dir);
    REQUIRE(r.code == 2);
  }
  {  // a structure file that is not stable: a lone cantilever
    std::ofstream(dir / "cantilever.json") << R"({"name": "cantilever", "planks": [
      {"name": "leg", "orientation": "vertical", "position": [0, 0, 0.05884]},
      {"name": "arm", "orientation": "horizontal", "position": [0.05384, 0, 0.121555]}]})";
    const auto r = run_command(b + (dir / "cantilever.json").string() + out, dir);
    INFO(r.out << r.err);
    REQUIRE(r.code == 5);
    REQUIRE(r.err.find("plankton.tamp.unstable") != std::string::npos);
  }
  {  // trajectory options: scales in (0, 1], a positive period
    for (const std::string bad : {"--speed-scale 0", "--speed-scale 1.5", "--accel-scale -1", "--control-period 0", "--accel-scale x"}) {
      INFO(bad);
      REQUIRE(run_command(b + "pi " + bad + out, dir).code == 2);
    }
    const auto r = run_command(b + "pi --robot fetch --speed-scale 0.5 --accel-scale 0.8 --control-period 0.02" + out, dir);
    INFO(r.out << r.err);
    REQUIRE(r.code == 0);
    const auto j = read_json(dir / "o" / "result.json");
    REQUIRE(j.at("robot").at("control_period").get<double>() == 0.02);
    REQUIRE(j.at("robot").at("velocity_limits").at(1).get<double>() == Approx(0.5 * 1.256));
    REQUIRE(j.at("robot").at("acceleration_limits").at(1).get<double>() == Approx(0.8 * 1.5));
  }
  {  // verify of a missing file
    const auto r = run_command(program().string() + " verify " + (dir / "nothing").string(), dir);
    REQUIRE(r.code == 3);
  }
}

TEST_CASE("plankton experiment writes runs.csv, summary.md and times.svg", "[tamp][cli]") {
  PLANKTON_REQUIRE_PROGRAM();
  const auto dir = plankton::test::scratch_dir("experiment");
  const auto out = dir / "exp";
  const auto r = run_command(program().string() + " experiment --structures pi --runs 2 --jobs 2 --robot fetch --out " + out.string(), dir);
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const std::string csv = read_text(out / "runs.csv");
  REQUIRE(csv.rfind("structure,robot,seed,planks,exit_code,success,verified,task_planning_s,refinement_s,motion_planning_s,"
                    "total_s,replans,backtracks,robot_time_s,failures_no_ik,", 0) == 0);
  REQUIRE(std::count(csv.begin(), csv.end(), '\n') == 3);
  const std::string summary = read_text(out / "summary.md");
  REQUIRE(summary.find("| pi | 3 | 2/2 |") != std::string::npos);
  REQUIRE(summary.find("median robot time |") != std::string::npos);
  REQUIRE(summary.find("| structure | no_ik | placed_plank_collision |") != std::string::npos);
  const std::string svg = read_text(out / "times.svg");
  REQUIRE(svg.find("<svg") != std::string::npos);
  REQUIRE(svg.find("log scale") != std::string::npos);
  // a shard takes every other run
  const auto s = run_command(program().string() + " experiment --structures pi --runs 2 --shard 1/2 --robot fetch --out " + (dir / "s").string(), dir);
  REQUIRE(s.code == 0);
  const std::string scsv = read_text(dir / "s" / "runs.csv");
  REQUIRE(std::count(scsv.begin(), scsv.end(), '\n') == 2);
  REQUIRE(scsv.find(",2,") != std::string::npos);  // seed 2 only
  // bad arguments
  REQUIRE(run_command(program().string() + " experiment --structures pi --runs 0 --out " + out.string(), dir).code == 2);
  REQUIRE(run_command(program().string() + " experiment --structures nope --out " + out.string(), dir).code == 3);
  REQUIRE(run_command(program().string() + " experiment --structures pi --shard 2/2 --out " + out.string(), dir).code == 2);
}

TEST_CASE("plankton experiment --robot-config builds every run with the robot from files", "[tamp][cli][file_robot]") {
  PLANKTON_REQUIRE_PROGRAM();
  PLANKTON_REQUIRE_SHARED("robots/panda/panda.urdf");
  const auto dir = plankton::test::scratch_dir("experiment-robot-config");
  const auto out = dir / "exp";
  const std::string yaml = (plankton::test::source_dir() / "examples/robots/panda.yaml").string();
  // the Panda's pi builds but does not pass verify yet (docs/robots.md, "Limits"): the exit code says "some run failed"
  const auto r = run_command(program().string() + " experiment --structures pi --runs 1 --robot-config " + yaml + " --out " + out.string(), dir);
  INFO(r.out << r.err);
  REQUIRE((r.code == 0 || r.code == 1));
  const std::string csv = read_text(out / "runs.csv");
  const auto line = csv.substr(csv.find('\n') + 1);
  CHECK(line.rfind("pi," + yaml + ",1,3,", 0) == 0);
  const nlohmann::json j = nlohmann::json::parse(read_text(out / "runs" / "pi-s1" / "result.json"));
  CHECK(j["robot"]["name"] == "panda");
  CHECK(j["stats"]["success"] == true);
  CHECK(read_text(out / "summary.md").find("--robot-config " + yaml) != std::string::npos);
  // --robot and --robot-config exclude each other; a missing file is a usage error
  CHECK(run_command(program().string() + " experiment --structures pi --robot fetch --robot-config " + yaml + " --out " + out.string(), dir).code == 2);
  CHECK(run_command(program().string() + " experiment --structures pi --robot-config nope.yaml --out " + out.string(), dir).code == 2);
}
