// SPDX-License-Identifier: MIT
// `plankton structure ...` end to end (runs when ctest sets PLANKTON_BIN and the program was built).
#include <catch2/catch.hpp>

#include <plankton/keva.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>

#include "support.hpp"

namespace {

std::filesystem::path program() {
  const char* bin = std::getenv("PLANKTON_BIN");
  if (!bin) return {};
  const auto p = std::filesystem::path(bin) / "plankton";
  return std::filesystem::exists(p) ? p : std::filesystem::path{};
}

/// Run a command, return (exit code, stdout).
std::pair<int, std::string> run(const std::string& cmd) {
  std::string out;
  FILE* f = popen((cmd + " 2>/dev/null").c_str(), "r");
  if (!f) return {-1, out};
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) out.append(buf.data(), n);
  const int status = pclose(f);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

TEST_CASE("keva: plankton structure info / export / pddl", "[keva][cli]") {
  const auto exe = program();
  if (exe.empty()) {
    WARN("skipped: set PLANKTON_BIN to the folder holding the plankton program (ctest does)");
    return;
  }
  const std::string p = exe.string();
  {
    const auto [code, out] = run(p + " structure info tower:12 --json");
    REQUIRE(code == 0);
    const auto j = nlohmann::json::parse(out);
    CHECK(j["planks"] == 12);
    CHECK(j["orientations"]["sideways"] == 12);
    CHECK(j["orientations"]["horizontal"] == 0);
    CHECK(j["supports"]["p1"] == nlohmann::json::array({"table"}));
    CHECK(j["supports"]["p3"].size() == 2);
    CHECK(j["layers"].size() == 6);
    CHECK(j["stable"] == true);
    CHECK(j["ignored_nodes"].is_array());
    CHECK(j["first_unstable_stage"].is_null());
  }
  CHECK(run(p + " structure info bridge:21").first == 1);  // unstable
  CHECK(run(p + " structure info no-such-structure").first == 3);
  CHECK(run(p + " structure info").first == 2);
  CHECK(run(p + " structure --help").first == 0);
  const auto dir = std::filesystem::temp_directory_path() / "plankton-keva-cli-test";
  std::filesystem::create_directories(dir);
  REQUIRE(run(p + " structure export house --format dae --out " + (dir / "h.dae").string()).first == 0);
  REQUIRE(run(p + " structure export " + (dir / "h.dae").string() + " --format json --out " + (dir / "h.json").string()).first == 0);
  const auto back = plankton::keva::load_json_file((dir / "h.json").string()).structure;
  CHECK(back.count() == 10);
  REQUIRE(run(p + " structure pddl " + (dir / "h.json").string() + " --robot fetch --stations 1 --out " + (dir / "pddl").string()).first == 0);
  const auto loaded = plankton::pddl::load_files((dir / "pddl/domain.pddl").string(), (dir / "pddl/problem.pddl").string());
  CHECK(plankton::has_solution(plankton::symbolic::plan(loaded.task).status));
  CHECK(run(p + " structure pddl pi --robot spot --out " + (dir / "x").string()).first == 3);
  std::filesystem::remove_all(dir);
  if (!plankton::test::shared_dir().empty()) {
    const auto [code, out] = run(p + " structure info " + (plankton::test::shared_dir() / "keva/dae/keva_bridge_11.dae").string() + " --json");
    REQUIRE(code == 0);
    const auto j = nlohmann::json::parse(out);
    CHECK(j["planks"] == 11);
    CHECK(j["ignored_nodes"].size() == 2);
  }
}
