// SPDX-License-Identifier: MIT
// `plankton motion ...` end to end: exit codes 0 / 1 / 3, the --json fields, and input errors that name their
// cause (runs when ctest sets PLANKTON_BIN and the program was built; skipped with a warning otherwise).
#include <catch2/catch.hpp>

#include <plankton/collision.hpp>
#include <plankton/core/random.hpp>
#include <plankton/kinematics/fetch.hpp>
#include <plankton/kinematics/yumi.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

std::filesystem::path program() {
  const char* bin = std::getenv("PLANKTON_BIN");
  if (!bin) return {};
  const auto p = std::filesystem::path(bin) / "plankton";
  return std::filesystem::exists(p) ? p : std::filesystem::path{};
}

struct Run {
  int code = -1;
  std::string out, err;
};

/// Run a command; exit code, stdout and stderr (stderr through a temporary file).
Run run(const std::string& cmd, const std::filesystem::path& dir) {
  Run r;
  const auto err_file = dir / "stderr.txt";
  FILE* f = popen((cmd + " 2>" + err_file.string()).c_str(), "r");
  if (!f) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(f);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

template <class V>
std::string join(const V& q) {
  std::ostringstream s;
  s.precision(17);
  for (Eigen::Index i = 0; i < q.size(); ++i) s << (i ? " " : "") << q[i];
  return s.str();
}

constexpr const char* kTable =
    R"({"objects": [
  {"id": "work_table", "shape": "box", "size": [0.8, 1.2, 0.05], "pose": [0.55, 0.0, -0.125, 0, 0, 0, 1]},
  {"id": "tower", "shape": "box", "size": [0.117, 0.117, 0.16], "pose": [0.45, 0.0, -0.02, 0, 0, 0, 1]},
  {"id": "lamp_post", "shape": "cylinder", "radius": 0.02, "length": 0.5, "pose": [0.7, -0.35, 0.15, 0, 0, 0, 1]}
]})";

constexpr const char* kFetchTable =
    R"({"objects": [
  {"id": "table", "shape": "box", "size": [0.6, 1.2, 0.72], "pose": [0.85, 0.0, 0.36, 0, 0, 0, 1]},
  {"id": "box_on_table", "shape": "box", "size": [0.15, 0.15, 0.25], "pose": [0.75, 0.1, 0.845, 0, 0, 0, 1]},
  {"id": "bottle", "shape": "capsule", "radius": 0.035, "length": 0.18, "pose": [0.7, -0.2, 0.845, 0, 0, 0, 1]}
]})";

}  // namespace

TEST_CASE("motion CLI: exit codes, --json fields, input errors naming their cause", "[collision][cli]") {
  const auto exe = program();
  if (exe.empty()) {
    WARN("skipped: set PLANKTON_BIN to the folder holding the plankton program (ctest does)");
    return;
  }
  const auto dir = std::filesystem::temp_directory_path() / ("plankton-motion-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto scene = dir / "table.json";
  write(scene, kTable);
  const Eigen::Matrix<double, 7, 1> start = plankton::collision::yumi_tuck_pose(plankton::kinematics::Arm::left);
  Eigen::Matrix<double, 7, 1> goal;
  goal << -0.6, -0.5, 1.2, 0.3, 0.5, 0.9, 0.0;
  const std::string query = " --start " + join(start) + " --goal " + join(goal);

  // Planning cases use Fetch (its geometry is fixed; the YuMi fits are being tightened): a start and a goal drawn
  // at random, valid in the scene and not joined by a straight segment, so the planner really plans.
  const auto fetch_scene = dir / "fetch.json";
  write(fetch_scene, kFetchTable);
  using FQ = plankton::kinematics::Fetch::Config;
  auto fc = plankton::collision::fetch_checker(plankton::collision::load_scene(fetch_scene.string()).to_world());
  plankton::Rng rng(5);
  auto draw = [&] {
    for (;;) {
      FQ q;
      for (int i = 0; i < 8; ++i) q[i] = rng.uniform(fc.robot().lower()[i], fc.robot().upper()[i]);
      if (fc.is_valid(q)) return q;
    }
  };
  FQ fs = draw(), fg = draw();
  while (fc.is_motion_valid(fs, fg)) fg = draw();
  const std::string fbase = exe.string() + " motion --robot fetch --scene " + fetch_scene.string();
  const std::string fquery = " --start " + join(fs) + " --goal " + join(fg);

  SECTION("solved: exit 0, JSON with status, time_s, checks, length and the path from start to goal") {
    const Run r = run(fbase + fquery + " --seed 3 --json", dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["status"] == "solved");
    REQUIRE(j["time_s"].is_number());
    CHECK(j["time_s"].get<double>() >= 0.0);
    REQUIRE(j["checks"].is_number_integer());
    CHECK(j["checks"].get<long long>() > 0);
    REQUIRE(j["length"].is_number());
    CHECK(j["length"].get<double>() >= (fg - fs).norm() - 1e-9);  // never shorter than the straight line
    REQUIRE(j["path"].is_array());
    REQUIRE(j["path"].size() >= 3);  // the straight segment is blocked
    for (const auto& w : j["path"]) CHECK(w.size() == 8);
    for (int i = 0; i < 8; ++i) {
      CHECK(j["path"].front()[static_cast<std::size_t>(i)].get<double>() == Approx(fs[i]).margin(1e-12));
      CHECK(j["path"].back()[static_cast<std::size_t>(i)].get<double>() == Approx(fg[i]).margin(1e-12));
    }
    // the reported path passes an independent checker at the CLI's resolution (finer re-checks belong to the law
    // suites, which plan in inflated worlds: a discretised check can clip a corner between two checked states)
    FQ prev = fs;
    for (std::size_t k = 1; k < j["path"].size(); ++k) {
      FQ q;
      for (int i = 0; i < 8; ++i) q[i] = j["path"][k][static_cast<std::size_t>(i)].get<double>();
      CHECK(fc.is_motion_valid(prev, q));
      prev = q;
    }
    // same seed, same path; BIT* works through the same interface
    const Run again = run(fbase + fquery + " --seed 3 --json", dir);
    REQUIRE(again.code == 0);
    CHECK(nlohmann::json::parse(again.out)["path"] == j["path"]);
    const Run bit = run(fbase + fquery + " --planner bitstar --timeout 0.3 --json", dir);
    CHECK(bit.code == 0);
    CHECK(nlohmann::json::parse(bit.out)["status"] == "solved");
    // the text form prints the same status
    const Run text = run(fbase + fquery + " --seed 3", dir);
    CHECK(text.code == 0);
    CHECK(text.out.find("status:   solved") != std::string::npos);
  }

  SECTION("not solved within the budget: exit 1, status budget_exhausted, null length, empty path") {
    // a 1 ns budget ends before the first tree extension (the straight segment is blocked)
    const Run r = run(fbase + fquery + " --timeout 1e-9 --json", dir);
    INFO(r.err);
    REQUIRE(r.code == 1);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["status"] == "budget_exhausted");
    CHECK(j["length"].is_null());
    CHECK(j["path"].empty());
    CHECK(j["checks"].is_number_integer());
    CHECK(j["time_s"].is_number());
  }

  SECTION("malformed scenes: exit 3 naming the cause") {
    const auto bad = dir / "bad.json";
    write(bad, R"({"objects": [{"id": "t", "shape": "box", "pose": [0, 0, 0, 0, 0, 0, 1]}]})");
    Run r = run(exe.string() + " motion --robot yumi --scene " + bad.string() + query, dir);
    CHECK(r.code == 3);
    CHECK(r.err.find("size") != std::string::npos);
    write(bad, R"({"objects": [{"id": "t", "shape": "pyramid", "size": [1, 1, 1], "pose": [0, 0, 0, 0, 0, 0, 1]}]})");
    r = run(exe.string() + " motion --robot yumi --scene " + bad.string() + query, dir);
    CHECK(r.code == 3);
    CHECK(r.err.find("shape") != std::string::npos);
    write(bad, R"({"objects": [ {"id": "t", )");
    r = run(exe.string() + " motion --robot yumi --scene " + bad.string() + query, dir);
    CHECK(r.code == 3);
    CHECK(r.err.find("bad.json") != std::string::npos);
    r = run(exe.string() + " motion --robot yumi --scene " + (dir / "no_such_file.json").string() + query, dir);
    CHECK(r.code == 3);
    CHECK(r.err.find("no_such_file.json") != std::string::npos);
  }

  SECTION("start in collision: exit 3 naming the link and the object it touches") {
    // a sphere around the tucked left arm's TCP
    auto checker = plankton::collision::yumi_checker(plankton::kinematics::Arm::left, {});
    const plankton::Vec3 p = checker.tcp_pose(start).translation();
    const auto blocked = dir / "blocked.json";
    std::ostringstream s;
    s.precision(17);
    s << R"({"objects": [{"id": "blocker", "shape": "sphere", "radius": 0.03, "pose": [)" << p.x() << ", " << p.y()
      << ", " << p.z() << ", 0, 0, 0, 1]}]}";
    write(blocked, s.str());
    const Run r = run(exe.string() + " motion --robot yumi --arm left --scene " + blocked.string() + query, dir);
    CHECK(r.code == 3);
    INFO(r.err);
    CHECK(r.err.find("start in collision") != std::string::npos);
    CHECK(r.err.find(" vs blocker") != std::string::npos);
    CHECK(r.err.find("plankton.motion.cli.start_in_collision") != std::string::npos);
  }

  SECTION("goal outside the joint limits, wrong value count: exit 3 naming the joint / the count") {
    FQ far = fg;
    far[0] = 1.0;  // torso_lift_joint is limited to [0, 0.386]
    Run r = run(fbase + " --start " + join(fs) + " --goal " + join(far), dir);
    CHECK(r.code == 3);
    CHECK(r.err.find("goal outside the joint limits") != std::string::npos);
    CHECK(r.err.find("torso_lift_joint") != std::string::npos);
    CHECK(r.err.find("plankton.motion.cli.goal_out_of_limits") != std::string::npos);
    r = run(fbase + " --start 0 0 0 --goal " + join(fg), dir);
    CHECK(r.code == 3);
    CHECK(r.err.find("expected 8 values") != std::string::npos);
    // Fetch start in collision: a table through the base footprint is named
    const auto through = dir / "through.json";
    write(through, R"({"objects": [{"id": "low_table", "shape": "box", "size": [0.6, 1.0, 0.7], "pose": [0.1, 0, 0.35, 0, 0, 0, 1]}]})");
    r = run(exe.string() + " motion --robot fetch --scene " + through.string() + fquery, dir);
    CHECK(r.code == 3);
    CHECK(r.err.find("start in collision") != std::string::npos);
    CHECK(r.err.find(" vs low_table") != std::string::npos);
    // usage errors are 2, not 3
    CHECK(run(exe.string() + " motion --robot spot --scene " + scene.string() + query, dir).code == 2);
  }
  std::filesystem::remove_all(dir);
}
