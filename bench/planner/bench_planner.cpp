// SPDX-License-Identifier: MIT
/// @file bench/planner/bench_planner.cpp
/// `plankton-bench-planner [--timeout S] [--configs a,b,...] [--keva SPEC,...] [--ground-only] DIR...`: finds every
/// domain/problem pair under the folders (a folder holding `domain.pddl` plus problem files `*.pddl` / `*.problem`, or
/// `X-domain.pddl` next to `X.pddl`; folders are searched recursively), and with `--keva` also generates Keva
/// structures' abstract problems in plankton's own Keva encoding (`keva::make_abstract_model`: library names such
/// as `tower:100`, and `city:N`, a city of towers, walls, pyramids and bridges with N planks in all). Every
/// (instance, configuration) runs in its own child process, so that `peak_rss_mb` is that run's peak resident
/// memory (`wait4`) and a run that overruns its timeout by 10 s is killed. CSV on stdout:
/// `instance,config,solved,plan_length,cost,ground_s,search_s,expanded,peak_rss_mb,atoms,actions,status`.
/// `ground_s` is parsing + normalisation + grounding (+ invariant synthesis); `search_s` the search alone
/// (including the SAS+ translation and landmark generation of lama/portfolio). A configuration name may end in
/// `/full` to ground without static pruning (`pddl::Options::static_pruning = false`), for before/after rows in
/// the same run. Unsolved runs print solved=0 and empty plan_length/cost. `--ground-only` stops after grounding
/// (status `grounded`, search_s 0): the sizes of groundings whose search would not finish (`/full` at 100 planks).
#include <plankton/pddl.hpp>
#include <plankton/symbolic.hpp>
#ifdef PLANKTON_WITH_KEVA
#include <plankton/keva.hpp>
#endif

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using namespace plankton;
using namespace plankton::symbolic;

namespace {

struct Pair {
  std::string name;
  fs::path domain, problem;  // empty for a generated Keva-encoding instance
  std::string keva;          // the structure spec of a generated instance
};

struct Config {
  std::string name;
  SearchKind search;
  HeuristicKind heuristic;
  double weight = 5;
  bool anytime = false;
  std::uint64_t ehc_cap = SearchOptions{}.ehc_max_expansions;  // portfolio-ehcN: the EHC cap N instead
  bool parallel = true;  // portfolio-seq*: the sequential portfolio (capped EHC, then LAMA interleaved with h_FF)
};

const std::vector<Config> all_configs = {
    {"ff", SearchKind::ff, HeuristicKind::ff},           {"ehc", SearchKind::ehc, HeuristicKind::ff},
    {"gbfs-ff", SearchKind::gbfs, HeuristicKind::ff},    {"gbfs-add", SearchKind::gbfs, HeuristicKind::add},
    {"wastar-ff", SearchKind::wastar, HeuristicKind::ff}, {"astar-max", SearchKind::astar, HeuristicKind::max},
    {"astar-lmcut", SearchKind::astar, HeuristicKind::lmcut}, {"gbfs-lm", SearchKind::gbfs, HeuristicKind::lmcount},
    {"lama", SearchKind::lama, HeuristicKind::ff},       {"lama-anytime", SearchKind::lama, HeuristicKind::ff, 5, true},
    {"portfolio", SearchKind::portfolio, HeuristicKind::ff},
    {"portfolio-ehc0", SearchKind::portfolio, HeuristicKind::ff, 5, false, 0},
    {"portfolio-ehc500", SearchKind::portfolio, HeuristicKind::ff, 5, false, 500},
    {"portfolio-seq", SearchKind::portfolio, HeuristicKind::ff, 5, false, SearchOptions{}.ehc_max_expansions, false},
    {"portfolio-seq-ehc0", SearchKind::portfolio, HeuristicKind::ff, 5, false, 0, false},
};

std::string config_list() {
  std::string s;
  for (const auto& c : all_configs) s += (s.empty() ? "" : ",") + c.name;
  return s;
}

bool is_problem_file(const fs::path& p) {
  const auto ext = p.extension();
  const auto stem = p.stem().string();
  return (ext == ".pddl" || ext == ".problem") && p.filename() != "domain.pddl" &&
         !(stem.size() > 7 && stem.compare(stem.size() - 7, 7, "-domain") == 0) && stem.find("domain") == std::string::npos;
}

void collect(const fs::path& dir, const fs::path& root, std::vector<Pair>& out) {
  std::vector<fs::path> files, dirs;
  for (const auto& e : fs::directory_iterator(dir)) (e.is_directory() ? dirs : files).push_back(e.path());
  std::sort(files.begin(), files.end());
  std::sort(dirs.begin(), dirs.end());
  fs::path shared_domain = dir / "domain.pddl";
  for (const auto& f : files)  // the lab's folder: keva_deterministic_domain.pddl next to *.problem
    if (!fs::exists(shared_domain) && f.filename().string().find("domain") != std::string::npos) shared_domain = f;
  for (const auto& f : files) {
    if (!is_problem_file(f)) continue;
    fs::path dom = dir / (f.stem().string() + "-domain.pddl");
    if (!fs::exists(dom)) {
      if (!fs::exists(shared_domain)) continue;
      dom = shared_domain;
    }
    out.push_back({fs::relative(f, root.parent_path()).string(), dom, f, {}});
  }
  for (const auto& d : dirs) collect(d, root, out);
}

#ifdef PLANKTON_WITH_KEVA
/// `city:N`: towers, walls, pyramids and bridges side by side (0.5 m apart) until N planks; the last one is a
/// tower of the planks left. Anything else: a library structure (`tower:100`).
keva::Structure keva_structure(const std::string& spec) {
  if (spec.rfind("city:", 0) != 0) return keva::make_structure(spec);
  const int n = std::stoi(spec.substr(5));
  const std::vector<std::string> cycle = {"tower:12", "wall:3:4", "pyramid:3", "bridge:11"};
  keva::Structure out;
  out.name = spec;
  int placed = 0, k = 0;
  while (placed < n) {
    keva::Structure s = keva::make_structure(cycle[std::size_t(k) % cycle.size()]);
    if (placed + int(s.count()) > n) s = keva::make_structure("tower:" + std::to_string(n - placed));
    const Vec3 offset(0.5 * (k % 5), 0.5 * (k / 5), 0.0);
    for (const auto& p : s.planks) {
      Pose t = p.pose;
      t.translation() += offset;
      std::string name = "s";  // (built step by step: GCC 12 warns falsely on the concatenation)
      name.append(std::to_string(k)).append(1, '-').append(p.name);
      out.add(std::move(name), t);
    }
    placed += int(s.count());
    ++k;
  }
  return out;
}
#endif

/// Load one instance (PDDL files, or a Keva structure's abstract problem).
pddl::LoadResult load(const Pair& p, const pddl::Options& o) {
  if (p.keva.empty()) return pddl::load_files(p.domain.string(), p.problem.string(), o);
#ifdef PLANKTON_WITH_KEVA
  const keva::Structure s = keva_structure(p.keva);
  const keva::AbstractModel m = keva::make_abstract_model(s, keva::analyse(s));
  return pddl::load_strings(m.domain_text(), m.problem_text(), o, "<keva-domain>", "<keva-problem>");
#else
  throw InputError("plankton.bench.no_keva", SourceLocation{}, "built without the keva module");
#endif
}

/// The child: load, solve, print one CSV row (without peak_rss_mb) to `fd`.
void run_child(const Pair& p, const Config& c, bool full, double timeout, bool ground_only, int fd) {
  std::string row;
  try {
    Stopwatch ground;
    const pddl::LoadResult loaded = load(p, pddl::Options{.static_pruning = !full});
    const double ground_s = ground.seconds();
    if (ground_only) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "0,,,%.6f,0,0|", ground_s);
      row = std::string(buf) + std::to_string(loaded.task.num_atoms()) + "," +
            std::to_string(loaded.task.num_actions()) + ",grounded";
      (void)!write(fd, row.data(), row.size());
      return;
    }
    SearchOptions o;
    o.search = c.search;
    o.heuristic = c.heuristic;
    o.weight = c.weight;
    o.anytime = c.anytime;
    o.ehc_max_expansions = c.ehc_cap;
    o.parallel_portfolio = c.parallel;
    o.budget = Budget::of_seconds(std::max(0.0, timeout - ground_s));
    const auto r = plan(loaded.task, o);
    const bool solved = r.status == Status::solved && validate(loaded.task, r.plan).valid;
    std::size_t len = 0;
    for (ActionId a : r.plan) len += loaded.task.actions[a].name.rfind("__", 0) == 0 ? 0 : 1;
    char buf[256];
    if (solved)
      std::snprintf(buf, sizeof buf, "1,%zu,%g,%.6f,%.6f,%llu", len, r.cost, ground_s, r.stats.search_s,
                    static_cast<unsigned long long>(r.stats.expanded));
    else
      std::snprintf(buf, sizeof buf, "0,,,%.6f,%.6f,%llu", ground_s, r.stats.search_s,
                    static_cast<unsigned long long>(r.stats.expanded));
    row = std::string(buf) + "|" + std::to_string(loaded.task.num_atoms()) + "," + std::to_string(loaded.task.num_actions()) +
          "," + std::string(to_string(r.status));
  } catch (const std::exception& e) {
    std::cerr << p.name << ": " << e.what() << "\n";
    row = "0,,,,,0|,,input_error";
  }
  (void)!write(fd, row.data(), row.size());
}

/// Run one (instance, configuration) in a child process; print its CSV row.
void run_one(const Pair& p, const Config& c, const std::string& cname, bool full, double timeout, bool ground_only) {
  int fds[2];
  if (pipe(fds) != 0) return;
  std::cout.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    run_child(p, c, full, timeout, ground_only, fds[1]);
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string row;
  const auto start = std::chrono::steady_clock::now();
  rusage ru{};
  int status = 0;
  bool killed = false;
  while (wait4(pid, &status, WNOHANG, &ru) == 0) {
    if (!killed && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout + 10) {
      kill(pid, SIGKILL);
      killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  char buf[512];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) row.append(buf, std::size_t(n));
  close(fds[0]);
  if (row.empty()) row = std::string("0,,,,,0|,,") + (killed ? "killed" : "crashed");
  const auto bar = row.find('|');
  const double rss_mb = double(ru.ru_maxrss) / 1024.0;  // kilobytes on Linux
  std::snprintf(buf, sizeof buf, "%.1f", rss_mb);
  std::cout << p.name << ',' << cname << ',' << row.substr(0, bar) << ',' << buf << ',' << row.substr(bar + 1) << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  double timeout = 60;
  bool ground_only = false;
  std::vector<std::pair<Config, bool>> configs;
  std::vector<std::string> names;
  std::vector<fs::path> roots;
  std::vector<std::string> keva;
  auto split = [](const std::string& list) {
    std::vector<std::string> out;
    for (std::size_t b = 0; b <= list.size();) {
      std::size_t e = list.find(',', b);
      if (e == std::string::npos) e = list.size();
      if (e > b) out.push_back(list.substr(b, e - b));
      b = e + 1;
    }
    return out;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--timeout" && i + 1 < argc) {
      timeout = std::stod(argv[++i]);
    } else if (a == "--configs" && i + 1 < argc) {
      for (const auto& n : split(argv[++i])) {
        const bool full = n.size() > 5 && n.compare(n.size() - 5, 5, "/full") == 0;
        const std::string base = full ? n.substr(0, n.size() - 5) : n;
        auto it = std::find_if(all_configs.begin(), all_configs.end(), [&](const Config& c) { return c.name == base; });
        if (it == all_configs.end()) {
          std::cerr << "unknown config '" << n << "' (" << config_list() << ", each optionally with /full)\n";
          return 2;
        }
        configs.emplace_back(*it, full);
        names.push_back(n);
      }
    } else if (a == "--ground-only") {
      ground_only = true;
    } else if (a == "--keva" && i + 1 < argc) {
      keva = split(argv[++i]);
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: plankton-bench-planner [--timeout S (60)] [--configs NAME[/full],... (all)]\n"
                   "                              [--keva city:100,tower:300,...] [--ground-only] DIR...\n  configs: "
                << config_list() << "\n";
      return 0;
    } else {
      roots.emplace_back(a);
    }
  }
  if (configs.empty())
    for (const auto& c : all_configs) configs.emplace_back(c, false), names.push_back(c.name);
  if (roots.empty() && keva.empty()) {
    std::cerr << "usage: plankton-bench-planner [--timeout S] [--configs LIST] [--keva SPECS] DIR...\n";
    return 2;
  }
  std::vector<Pair> pairs;
  for (const auto& r : roots) {
    if (!fs::is_directory(r)) {
      std::cerr << r << ": not a directory\n";
      return 2;
    }
    collect(r, fs::absolute(r).lexically_normal(), pairs);
  }
  for (const auto& k : keva) pairs.push_back({"keva-encoding/" + k, {}, {}, k});
  std::cout << "instance,config,solved,plan_length,cost,ground_s,search_s,expanded,peak_rss_mb,atoms,actions,status\n";
  for (const auto& p : pairs)
    for (std::size_t c = 0; c < configs.size(); ++c)
      run_one(p, configs[c].first, names[c], configs[c].second, timeout, ground_only);
  return 0;
}
