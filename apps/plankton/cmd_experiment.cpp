// SPDX-License-Identifier: MIT
/// @file apps/plankton/cmd_experiment.cpp
/// `plankton experiment`: the thesis' Table 5.1 / Figure 5.2 experiment. Seeded `plankton build` runs (each in
/// its own child process, `--jobs` at a time, so a crash or a runaway run cannot take the others down), every
/// one verified, then runs.csv, summary.md and an SVG of the planning vs refinement time distribution.
#include "cli.hpp"

#if !defined(PLANKTON_CLI_RUN_IN)  // the implementation: compiled into plankton-tamp (FCL); plankton registers it only

#include <plankton/tamp/failures.hpp>
#include <plankton/tamp/structure_input.hpp>
#include <plankton/tamp/trajectory.hpp>
#include <plankton/viewer/svg_chart.hpp>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "physics_run.hpp"
#include "timing_options.hpp"

namespace cmd_experiment {  // named, not anonymous: the CLI compiles as unity TUs (PLANKTON_UNITY_BUILD)

using namespace plankton;
namespace fs = std::filesystem;

/// One seeded build of the experiment and what came out of it.
struct Run {
  std::string structure;
  int seed = 0;
  fs::path dir;
  int exit_code = -1;
  bool success = false, verified = false;
  double task_s = 0, refine_s = 0, motion_s = 0, total_s = 0, wall_s = 0, robot_s = std::nan("");
  int replans = 0, backtracks = 0, planks = 0;
  std::array<std::size_t, tamp::failure_kind_count> failures{};  ///< stats.failures by kind
  int physics_ok = -1;                      // --simulate: 1 / 0, -1 not replayed (not built)
  std::vector<std::string> physics_kinds;   // failure kinds of the physics replay
  double physics_sim_s = 0, physics_wall_s = 0;
};

/// Path of this program (children are `plankton build` runs of the same binary).
std::string self_path() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("plankton experiment: cannot locate its own executable (/proc/self/exe)");
  return p.string();
}

pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("plankton experiment: fork failed");
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

void read_result(Run& r) {
  std::ifstream f(r.dir / "result.json");
  if (!f) return;
  try {
    const auto j = nlohmann::json::parse(f);
    const auto& st = j.at("stats");
    r.success = st.value("success", false);
    r.task_s = st.value("task_planning_s", 0.0);
    r.refine_s = st.value("refinement_s", 0.0);
    r.motion_s = st.value("motion_planning_s", 0.0);
    r.total_s = st.value("total_s", 0.0);
    r.replans = st.value("replans", 0);
    r.backtracks = st.value("backtracks", 0);
    if (st.contains("robot_time_s")) r.robot_s = st["robot_time_s"].get<double>();
    if (st.contains("failures") && st["failures"].is_object())
      for (std::size_t k = 0; k < tamp::failure_kind_count; ++k)
        r.failures[k] = st["failures"].value(std::string(tamp::to_string(static_cast<tamp::FailureKind>(k))), std::size_t{0});
    if (j.contains("structure") && j["structure"].contains("planks")) r.planks = static_cast<int>(j["structure"]["planks"].size());
  } catch (const std::exception&) {
    r.success = false;
  }
}

/// The physics replay of a run (DIR/physics.json, written by the `plankton simulate` child).
void read_physics(Run& r) {
  r.physics_ok = 0;
  std::ifstream f(r.dir / "physics.json");
  if (!f) {
    r.physics_kinds = {"no_replay"};
    return;
  }
  try {
    const auto j = nlohmann::json::parse(f);
    r.physics_ok = j.at("ok").get<bool>() ? 1 : 0;
    r.physics_kinds = j.at("failure_kinds").get<std::vector<std::string>>();
    r.physics_sim_s = j.at("sim_time_s").get<double>();
    r.physics_wall_s = j.at("wall_s").get<double>();
  } catch (const std::exception&) {
    r.physics_ok = 0;
    r.physics_kinds = {"no_replay"};
  }
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

std::string fmt(double x, int digits = 2) {
  if (std::isnan(x)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}

/// The failure-mode table of summary.md (thesis Table 5.2 style): candidates rejected, by kind, summed over every
/// run of a structure (docs/tamp.md explains the kinds).
void write_failures(std::ostream& f, const std::vector<std::string>& names, const std::vector<Run>& planned) {
  f << "\nFailures met while planning, by kind (sum over the runs; robot time = trajectory duration, s):\n\n| structure |";
  for (std::size_t k = 0; k < tamp::failure_kind_count; ++k) f << " " << tamp::to_string(static_cast<tamp::FailureKind>(k)) << " |";
  f << "\n|---|";
  for (std::size_t k = 0; k < tamp::failure_kind_count; ++k) f << "---:|";
  f << "\n";
  for (const auto& n : names) {
    std::array<std::size_t, tamp::failure_kind_count> sum{};
    bool any = false;
    for (const auto& r : planned) {
      if (r.structure != n) continue;
      any = true;
      for (std::size_t k = 0; k < sum.size(); ++k) sum[k] += r.failures[k];
    }
    if (!any) continue;
    f << "| " << n << " |";
    for (std::size_t c : sum) f << " " << c << " |";
    f << "\n";
  }
}

std::string join_kinds(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

/// summary.md's physics section: per structure the physical success rate over all runs and the failure kinds.
void write_physics_summary(std::ostream& f, const std::vector<std::string>& names, const std::vector<Run>& planned) {
  f << "\n## Physics replay (MuJoCo, `plankton simulate`)\n\n"
    << "Physically ok = after the replay every plank is within 2 mm / 2 deg of its target and none was knocked more\n"
    << "than 2 mm after it had settled (docs/physics.md); the rate is over all runs (a run that did not build counts as\n"
    << "failed). Failure kinds: runs with at least one plank of that kind.\n\n"
    << "| structure | physically ok | failure kinds | median simulated | median replay wall | median x real time |\n"
    << "|---|---:|---|---:|---:|---:|\n";
  for (const auto& n : names) {
    int ok = 0, count = 0;
    std::map<std::string, int> kinds;
    std::vector<double> sim, wall, speed;
    for (const auto& r : planned) {
      if (r.structure != n) continue;
      ++count;
      ok += r.physics_ok == 1 ? 1 : 0;
      for (const auto& k : r.physics_kinds) ++kinds[k];
      if (r.physics_ok < 0) ++kinds["not_built"];
      if (r.physics_ok < 0 || r.physics_wall_s <= 0) continue;
      sim.push_back(r.physics_sim_s);
      wall.push_back(r.physics_wall_s);
      speed.push_back(r.physics_sim_s / r.physics_wall_s);
    }
    if (count == 0) continue;
    std::string ks;
    for (const auto& [k, c] : kinds) ks += (ks.empty() ? "" : ", ") + k + " " + std::to_string(c);
    f << "| " << n << " | " << ok << "/" << count << " | " << (ks.empty() ? "-" : ks) << " | " << fmt(quantile(sim, 0.5), 1) << " s | "
      << fmt(quantile(wall, 0.5), 1) << " s | " << fmt(quantile(speed, 0.5), 1) << " |\n";
  }
}

/// The options of `plankton experiment`.
struct ExperimentOptions {
  std::vector<std::string> structures{"tower", "pi", "spiral-tower", "bridge"};
  long long runs = 20, jobs = 1, seed0 = 1, shard_i = 0, shard_n = 1;
  std::string robot = "yumi", timeout = "300", shard = "0/1", out_dir, planner = "rrtconnect";
  std::string robot_config;  ///< --robot-config FILE.yaml: every build uses that robot (runs.csv robot = the file)
  tamp::TimingSettings timing;  ///< --speed-scale, --accel-scale, --control-period (passed on to every build)
  bool simulate = false;
};

cli::ExitCode run_experiment(const ExperimentOptions& o);

/// "I/N" with 0 <= I < N, or a message.
std::string check_shard(const std::string& s) {
  const auto slash = s.find('/');
  const auto a = slash == std::string::npos ? std::nullopt : cli::detail::to_integer(s.substr(0, slash));
  const auto b = slash == std::string::npos ? std::nullopt : cli::detail::to_integer(s.substr(slash + 1));
  if (!a || !b || *b < 1 || *a < 0 || *a >= *b) return "expected I/N with 0 <= I < N, got '" + s + "'";
  return {};
}

cli::Run setup_experiment(CLI::App& app) {
  auto o = std::make_shared<ExperimentOptions>();
  app.description(
      "Thesis Table 5.1 / Figure 5.2: for every structure, RUNS seeded `plankton build` runs (seeds SEED,\n"
      "SEED+1, ...), each in its own process and verified by `plankton verify`'s replay. Writes\n"
      "DIR/runs.csv (one line per run), DIR/summary.md (completion rate, median and p90 times per\n"
      "structure), DIR/times.svg (planning vs refinement time per structure) and DIR/runs/<structure>-s<seed>/\n"
      "(result.json, log.txt of each run).");
  app.add_option("--structures", o->structures,
                 "comma-separated library names or structure files (default tower,pi,spiral-tower,bridge)")
      ->option_text("LIST")
      ->delimiter(',')
      ->expected(1, CLI::detail::expected_max_vector_size);
  app.add_option("--runs", o->runs, "runs per structure (default 20)")->option_text("N >= 1")->check(cli::integer_in(1, 1000000));
  auto* robot_opt = cli::add_choice(app, "--robot", o->robot, {"yumi", "fetch"}, "robot (default yumi)");
  app.add_option("--robot-config", o->robot_config, "a robot from files: its configuration YAML, passed on to every build (docs/robots.md)")
      ->option_text("FILE.yaml")
      ->check(CLI::ExistingFile)
      ->excludes(robot_opt);
  app.add_option("--timeout", o->timeout, "time budget per run in seconds (default 300)")->option_text("S > 0")->check(cli::above(0));
  app.add_option("--jobs", o->jobs, "runs in parallel (default 1)")->option_text("N >= 1")->check(cli::integer_in(1, 1024));
  app.add_option("--shard", o->shard, "only runs k with k mod N == I (0-based; for cluster job arrays; default 0/1)")
      ->option_text("I/N")
      ->check(CLI::Validator(check_shard, "", "shard"));
  app.add_option("--seed", o->seed0, "first seed (default 1)")
      ->option_text("S >= 0")
      ->check(cli::integer_in(0, std::numeric_limits<int>::max()));
  cli::add_choice(app, "--planner", o->planner, {"rrtconnect", "bitstar"}, "motion planner (default rrtconnect)");
  cmd_timing::add_timing_options(app, o->timing);
  app.add_option("--out", o->out_dir, "output directory")->option_text("DIR")->required();
  app.add_flag("--simulate", o->simulate,
               "replay every built run in MuJoCo (plankton simulate): runs.csv gets physics_ok, summary.md the physical\n"
               "success rate and the failure kinds");
  app.footer(cli::exit_codes({{cli::ExitCode::ok, "every run built and verified (with --simulate: and physically ok)"},
                              {cli::ExitCode::failure, "some run failed"},
                              {cli::ExitCode::usage, ""},
                              {cli::ExitCode::input, "unknown structure"},
                              {cli::ExitCode::unavailable, "--simulate, but built without MuJoCo"}}) +
             "\nexample: plankton experiment --structures tower,pi --runs 5 --jobs 2 --out out/exp");
  return [o] {
    const auto slash = o->shard.find('/');
    o->shard_i = *cli::detail::to_integer(o->shard.substr(0, slash));
    o->shard_n = *cli::detail::to_integer(o->shard.substr(slash + 1));
    return run_experiment(*o);
  };
}

cli::ExitCode run_experiment(const ExperimentOptions& o) {
  const std::string structures = [&] {
    std::string s;
    for (const auto& n : o.structures) s += (s.empty() ? "" : ",") + n;
    return s;
  }();
  const long long shard_i = o.shard_i, shard_n = o.shard_n;
  const std::string robot = o.robot_config.empty() ? o.robot : fs::path(o.robot_config).string();
  const std::string &timeout = o.timeout, &shard = o.shard, &out_dir = o.out_dir, &planner = o.planner;
  std::vector<std::string> names;
  for (const auto& n : o.structures)
    if (!n.empty()) names.push_back(n);
  if (names.empty()) throw cli::UsageError("--structures is empty");
  for (const auto& n : names) (void)tamp::load_structure(n);  // unknown names fail here (exit 3), before any run
#if !defined(PLANKTON_WITH_MUJOCO)
  if (o.simulate) return physics_run::unavailable("plankton experiment --simulate");
#endif

  std::vector<Run> planned;
  long long k = 0;
  for (const auto& n : names)
    for (long long r = 0; r < o.runs; ++r, ++k) {
      if (k % shard_n != shard_i) continue;
      Run run;
      run.structure = n;
      run.seed = static_cast<int>(o.seed0 + r);
      std::string tag = fs::path(n).stem().string();
      std::replace(tag.begin(), tag.end(), ':', '_');
      run.dir = fs::path(out_dir) / "runs" / (tag + "-s" + std::to_string(run.seed));
      planned.push_back(run);
    }
  fs::create_directories(fs::path(out_dir) / "runs");
  const std::string exe = self_path();
  struct Job {
    std::size_t run;
    std::chrono::steady_clock::time_point start;
    bool replay;  // the `plankton simulate` step of a built run (--simulate)
  };
  std::map<pid_t, Job> running;
  std::size_t next = 0, done = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (done < planned.size()) {
    while (next < planned.size() && static_cast<long long>(running.size()) < o.jobs) {
      Run& r = planned[next];
      fs::create_directories(r.dir);
      std::vector<std::string> a{"build", r.structure, "--seed", std::to_string(r.seed), "--timeout", timeout,
                                 "--planner", planner, "--out", r.dir.string()};
      if (o.robot_config.empty()) {
        a.insert(a.end(), {"--robot", robot});
      } else {
        a.insert(a.end(), {"--robot-config", o.robot_config});
      }
      for (const auto& t : cmd_timing::timing_args(o.timing)) a.push_back(t);
      running[spawn(exe, a, r.dir / "log.txt")] = {next, std::chrono::steady_clock::now(), false};
      ++next;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Job job = it->second;
    running.erase(it);
    Run& r = planned[job.run];
    if (job.replay) {
      read_physics(r);
    } else {
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - job.start).count();
      r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
      read_result(r);
      r.verified = r.exit_code == 0;
      if (o.simulate && r.success) {  // the same slot replays it in MuJoCo next
        running[spawn(exe, {"simulate", r.dir.string(), "--json"}, r.dir / "simulate.txt")] = {job.run, std::chrono::steady_clock::now(), true};
        continue;
      }
    }
    ++done;
    std::fprintf(stderr, "[experiment] %zu/%zu %s seed %d: %s%s (%.2f s)\n", done, planned.size(), r.structure.c_str(), r.seed,
                 r.verified ? "built + verified" : ("exit " + std::to_string(r.exit_code)).c_str(),
                 !o.simulate ? "" : r.physics_ok == 1 ? ", physics ok" : ", physics FAILED", r.total_s);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // runs.csv
  {
    std::ofstream f(fs::path(out_dir) / "runs.csv");
    f << "structure,robot,seed,planks,exit_code,success,verified,task_planning_s,refinement_s,motion_planning_s,total_s,replans,backtracks,robot_time_s";
    for (std::size_t k = 0; k < tamp::failure_kind_count; ++k) f << ",failures_" << tamp::to_string(static_cast<tamp::FailureKind>(k));
    f << (o.simulate ? ",physics_ok,physics_failure_kinds,physics_sim_s,physics_wall_s" : "") << "\n";
    for (const auto& r : planned) {
      f << r.structure << "," << robot << "," << r.seed << "," << r.planks << "," << r.exit_code << "," << (r.success ? 1 : 0) << ","
        << (r.verified ? 1 : 0) << "," << fmt(r.task_s, 4) << "," << fmt(r.refine_s, 4) << "," << fmt(r.motion_s, 4) << ","
        << fmt(r.total_s, 4) << "," << r.replans << "," << r.backtracks << "," << fmt(r.robot_s, 3);
      for (std::size_t c : r.failures) f << "," << c;
      if (o.simulate)
        f << "," << (r.physics_ok < 0 ? std::string() : std::to_string(r.physics_ok)) << "," << join_kinds(r.physics_kinds, "+") << ","
          << (r.physics_ok < 0 ? std::string() : fmt(r.physics_sim_s, 2) + "," + fmt(r.physics_wall_s, 2));
      f << "\n";
    }
  }
  // summary.md
  bool all_ok = true;
  // thesis Figure 5.2: task planning vs refinement time of the completed runs, per structure (log axis)
  viewer::CategoryChart chart({.title = "Planning vs refinement time per structure (" + robot + ")",
                               .x_label = "structure (completed runs)", .y_label = "seconds", .log_y = true});
  chart.set_color("task planning", "#1f77b4");
  chart.set_color("refinement", "#d62728");
  {
    std::ofstream f(fs::path(out_dir) / "summary.md");
    f << "# plankton experiment (" << robot << ")\n\n"
      << "`plankton experiment --structures " << structures << " --runs " << o.runs << (o.robot_config.empty() ? " --robot " : " --robot-config ") << robot << " --timeout " << timeout
      << " --seed " << o.seed0 << " --planner " << planner << (shard_n > 1 ? " --shard " + shard : std::string()) << [&] {
           std::string t;
           for (const auto& a : cmd_timing::timing_args(o.timing)) t += " " + a;
           return t;
         }() << (o.simulate ? " --simulate" : "") << "`\n\n"
      << "Completed = built and verified within " << timeout << " s. Times are of the completed runs (s): total wall time\n"
      << "of the build, task planning (symbolic), refinement (geometry, including motion planning); robot time is the\n"
      << "duration of the trajectory the robot would execute.\n\n"
      << "| structure | planks | completed | median total | p90 total | median task planning | median refinement | replans (mean) | median robot time |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& n : names) {
      std::vector<double> tot, tp, rf, rt;
      int ok = 0, count = 0, planks = 0;
      double replans = 0;
      for (const auto& r : planned) {
        if (r.structure != n) continue;
        ++count;
        planks = std::max(planks, r.planks);
        if (!r.verified) continue;
        ++ok;
        tot.push_back(r.total_s);
        tp.push_back(r.task_s);
        rf.push_back(r.refine_s);
        if (!std::isnan(r.robot_s)) rt.push_back(r.robot_s);
        replans += r.replans;
      }
      if (count == 0) continue;
      all_ok = all_ok && ok == count;
      f << "| " << n << " | " << planks << " | " << ok << "/" << count << " | " << fmt(quantile(tot, 0.5)) << " | " << fmt(quantile(tot, 0.9))
        << " | " << fmt(quantile(tp, 0.5), 3) << " | " << fmt(quantile(rf, 0.5)) << " | " << fmt(ok ? replans / ok : std::nan(""), 1)
        << " | " << fmt(quantile(rt, 0.5), 1) << " |\n";
      // a log axis needs values > 0: times below a microsecond are drawn at 1 us
      for (double x : tp) chart.add(n, "task planning", std::max(x, 1e-6));
      for (double x : rf) chart.add(n, "refinement", std::max(x, 1e-6));
    }
    write_failures(f, names, planned);
    if (o.simulate) write_physics_summary(f, names, planned);
    f << "\n" << planned.size() << " runs, " << o.jobs << " in parallel, " << fmt(wall, 1) << " s wall time. Plot: times.svg.\n";
  }
  {
    std::ofstream f(fs::path(out_dir) / "times.svg");
    f << chart.svg();
  }
  std::cout << "experiment: " << planned.size() << " runs in " << fmt(wall, 1) << " s\n";
  std::ifstream sm(fs::path(out_dir) / "summary.md");
  std::cout << sm.rdbuf();
  std::cout << "wrote " << (fs::path(out_dir) / "runs.csv").string() << ", summary.md, times.svg\n";
  for (const auto& r : planned) all_ok = all_ok && (!o.simulate || r.physics_ok == 1);
  return all_ok ? cli::ExitCode::ok : cli::ExitCode::failure;
}

}  // namespace cmd_experiment

#endif

PLANKTON_REGISTER_COMMAND("experiment", "seeded builds of several structures: runs.csv, summary.md, times.svg", 7, cmd_experiment::setup_experiment);
