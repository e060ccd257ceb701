// SPDX-License-Identifier: MIT
/// @file bench/planner/bench_planner.cpp
/// `plankton-bench-planner [--timeout S] [--configs a,b,...] DIR...`: finds every domain/problem pair under the
/// folders (a folder holding `domain.pddl` plus problem files, or `X-domain.pddl` next to `X.pddl`; folders are
/// searched recursively), runs each search configuration and prints CSV to stdout:
/// `instance,config,solved,plan_length,cost,ground_s,search_s,expanded`.
/// `ground_s` is parsing + normalisation + grounding; `search_s` the search alone. Unsolved runs print
/// solved=0 and empty plan_length/cost (the status goes to stderr).
#include <plankton/pddl.hpp>
#include <plankton/symbolic.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace plankton;
using namespace plankton::symbolic;

namespace {

struct Pair {
  std::string name;
  fs::path domain, problem;
};

struct Config {
  std::string name;
  SearchKind search;
  HeuristicKind heuristic;
  double weight = 5;
};

const std::vector<Config> all_configs = {
    {"ff", SearchKind::ff, HeuristicKind::ff},          {"ehc", SearchKind::ehc, HeuristicKind::ff},
    {"gbfs-ff", SearchKind::gbfs, HeuristicKind::ff},   {"gbfs-add", SearchKind::gbfs, HeuristicKind::add},
    {"wastar-ff", SearchKind::wastar, HeuristicKind::ff}, {"astar-max", SearchKind::astar, HeuristicKind::max},
};

bool is_problem_file(const fs::path& p) {
  const auto ext = p.extension();
  const auto stem = p.stem().string();
  return (ext == ".pddl" || ext == ".problem") && p.filename() != "domain.pddl" &&
         !(stem.size() > 7 && stem.compare(stem.size() - 7, 7, "-domain") == 0);
}

void collect(const fs::path& dir, const fs::path& root, std::vector<Pair>& out) {
  std::vector<fs::path> files, dirs;
  for (const auto& e : fs::directory_iterator(dir)) (e.is_directory() ? dirs : files).push_back(e.path());
  std::sort(files.begin(), files.end());
  std::sort(dirs.begin(), dirs.end());
  const bool shared_domain = fs::exists(dir / "domain.pddl");
  for (const auto& f : files) {
    if (!is_problem_file(f)) continue;
    fs::path dom = dir / (f.stem().string() + "-domain.pddl");
    if (!fs::exists(dom)) {
      if (!shared_domain) continue;
      dom = dir / "domain.pddl";
    }
    std::string name = fs::relative(f, root.parent_path()).string();
    out.push_back({name, dom, f});
  }
  for (const auto& d : dirs) collect(d, root, out);
}

}  // namespace

int main(int argc, char** argv) {
  double timeout = 60;
  std::vector<Config> configs = all_configs;
  std::vector<fs::path> roots;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--timeout" && i + 1 < argc) {
      timeout = std::stod(argv[++i]);
    } else if (a == "--configs" && i + 1 < argc) {
      configs.clear();
      std::string list = argv[++i];
      for (std::size_t b = 0; b <= list.size();) {
        std::size_t e = list.find(',', b);
        if (e == std::string::npos) e = list.size();
        const std::string n = list.substr(b, e - b);
        auto it = std::find_if(all_configs.begin(), all_configs.end(), [&](const Config& c) { return c.name == n; });
        if (it == all_configs.end()) {
          std::cerr << "unknown config '" << n << "' (ff, ehc, gbfs-ff, gbfs-add, wastar-ff, astar-max)\n";
          return 2;
        }
        configs.push_back(*it);
        b = e + 1;
      }
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: plankton-bench-planner [--timeout S (60)] [--configs ff,ehc,gbfs-ff,gbfs-add,wastar-ff,"
                   "astar-max] DIR...\n";
      return 0;
    } else {
      roots.emplace_back(a);
    }
  }
  if (roots.empty()) {
    std::cerr << "usage: plankton-bench-planner [--timeout S] [--configs LIST] DIR...\n";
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
  std::cout << "instance,config,solved,plan_length,cost,ground_s,search_s,expanded\n";
  for (const auto& p : pairs) {
    pddl::LoadResult loaded;
    Stopwatch ground;
    try {
      loaded = pddl::load_files(p.domain.string(), p.problem.string());
    } catch (const InputError& e) {
      std::cerr << e.what() << "\n";
      continue;
    }
    const double ground_s = ground.seconds();
    for (const auto& c : configs) {
      SearchOptions o;
      o.search = c.search;
      o.heuristic = c.heuristic;
      o.weight = c.weight;
      o.budget = Budget::of_seconds(std::max(0.0, timeout - ground_s));
      const auto r = plan(loaded.task, o);
      const bool solved = r.status == Status::solved && validate(loaded.task, r.plan).valid;
      std::size_t len = 0;
      for (ActionId a : r.plan) len += loaded.task.actions[a].name.rfind("__", 0) == 0 ? 0 : 1;
      char buf[512];
      if (solved)
        std::snprintf(buf, sizeof buf, "%s,%s,1,%zu,%g,%.6f,%.6f,%llu", p.name.c_str(), c.name.c_str(), len, r.cost,
                      ground_s, r.stats.search_s, static_cast<unsigned long long>(r.stats.expanded));
      else
        std::snprintf(buf, sizeof buf, "%s,%s,0,,,%.6f,%.6f,%llu", p.name.c_str(), c.name.c_str(), ground_s,
                      r.stats.search_s, static_cast<unsigned long long>(r.stats.expanded));
      std::cout << buf << std::endl;
      if (!solved) std::cerr << p.name << " " << c.name << ": " << to_string(r.status) << "\n";
    }
  }
  return 0;
}
