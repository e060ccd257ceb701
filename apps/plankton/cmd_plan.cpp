// SPDX-License-Identifier: MIT
/// @file apps/plankton/cmd_plan.cpp
/// `plankton plan DOMAIN PROBLEM`: ground a PDDL problem, search, validate, print the plan.
#include <plankton/pddl/load.hpp>
#include <plankton/symbolic.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli.hpp"

namespace cmd_plan {  // named, not anonymous: the CLI compiles as unity TUs (PLANKTON_UNITY_BUILD)

using namespace plankton;
using namespace plankton::symbolic;

constexpr int exit_unsolvable = 10;
constexpr int exit_budget = 11;

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        } else {
          o += c;
        }
    }
  }
  return o;
}

std::string num(double v) {
  if (v == infinite_h) return "null";
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

int run_plan(const std::vector<std::string>& args) {
  std::string domain, problem, search = "ff", heuristic, weight = "5", timeout;
  bool strict = false, json = false;
  cli::Parser p("plankton plan",
                "Ground a PDDL domain and problem, search for a plan, validate it and print it to stdout in IPC\n"
                "form, one '(action arg ...)' per line, lowercase. Statistics go to stderr.");
  p.positional("DOMAIN", "PDDL domain file", &domain)
      .positional("PROBLEM", "PDDL problem file", &problem)
      .option("--search", "S",
              "ff (default: enforced hill-climbing with helpful actions, then greedy best-first search), ehc, "
              "gbfs (dual queue with preferred operators), wastar, astar",
              &search)
      .option("--heuristic", "H",
              "ff, add, max, goalcount, blind (default: ff; max for --search astar)", &heuristic)
      .option("--weight", "W", "weight of weighted A* (default 5)", &weight)
      .option("--timeout", "SECONDS", "wall-time budget for grounding + search (default: none)", &timeout)
      .flag("--strict", "reject the PDDL quirks that are otherwise accepted with a warning", &strict)
      .flag("--json", "print one JSON object (plan, cost, statistics) instead of the plan", &json)
      .epilog(
          "exit codes:\n"
          "  0   solved (plan on stdout)\n"
          "  1   no plan found and no proof (only --search ehc: enforced hill-climbing got stuck)\n"
          "  2   usage error\n"
          "  3   input error, printed as file:line:col: error[id]: message\n"
          "  10  proven unsolvable\n"
          "  11  budget (--timeout) exhausted\n"
          "\nexample:\n  plankton plan examples/pddl/blocksworld/domain.pddl examples/pddl/blocksworld/probBLOCKS-8-0.pddl\n");
  if (!p.parse(args)) return cli::exit_ok;

  SearchOptions opt;
  if (search == "ff") opt.search = SearchKind::ff;
  else if (search == "ehc") opt.search = SearchKind::ehc;
  else if (search == "gbfs") opt.search = SearchKind::gbfs;
  else if (search == "wastar") opt.search = SearchKind::wastar;
  else if (search == "astar") opt.search = SearchKind::astar;
  else throw cli::UsageError("plankton plan: unknown --search '" + search + "' (ff, ehc, gbfs, wastar, astar)");
  if (heuristic.empty()) heuristic = opt.search == SearchKind::astar ? "max" : "ff";
  if (heuristic == "ff") opt.heuristic = HeuristicKind::ff;
  else if (heuristic == "add") opt.heuristic = HeuristicKind::add;
  else if (heuristic == "max") opt.heuristic = HeuristicKind::max;
  else if (heuristic == "goalcount") opt.heuristic = HeuristicKind::goalcount;
  else if (heuristic == "blind") opt.heuristic = HeuristicKind::blind;
  else throw cli::UsageError("plankton plan: unknown --heuristic '" + heuristic + "' (ff, add, max, goalcount, blind)");
  const auto w = cli::parse_double(weight);
  if (!w || !(*w >= 1.0)) throw cli::UsageError("plankton plan: --weight must be a number >= 1");
  opt.weight = *w;
  double seconds = std::numeric_limits<double>::infinity();
  if (p.given("--timeout")) {
    const auto t = cli::parse_double(timeout);
    if (!t || !(*t > 0)) throw cli::UsageError("plankton plan: --timeout must be a positive number of seconds");
    seconds = *t;
  }

  Stopwatch total;
  pddl::LoadResult loaded = pddl::load_files(domain, problem, pddl::Options{.strict = strict});
  for (const auto& warn : loaded.warnings) std::cerr << pddl::to_string(warn) << "\n";
  const Task& task = loaded.task;
  opt.budget = Budget::of_seconds(seconds - total.seconds());
  const SearchResult r = plan(task, opt);
  if (r.status == Status::solved) {
    const auto v = validate(task, r.plan);
    if (!v.valid) {  // never expected: the searches and the validator are independent implementations
      std::cerr << "plankton plan: internal error: the plan found does not validate: " << v.message << "\n";
      return 4;
    }
  }
  const auto& st = r.stats;
  // the front end may compile complex goals into an artificial final action ("__reach-goal"): not printed
  std::vector<ActionId> shown;
  for (ActionId a : r.plan)
    if (task.actions[a].name.rfind("__", 0) != 0) shown.push_back(a);
  if (json) {
    std::ostringstream o;
    o << "{\"status\":\"" << to_string(r.status) << "\",\"search\":\"" << search << "\",\"heuristic\":\"" << heuristic
      << "\",\"plan\":[";
    for (std::size_t i = 0; i < shown.size(); ++i)
      o << (i ? "," : "") << "\"" << json_escape(task.action_name(shown[i])) << "\"";
    o << "],\"plan_length\":" << shown.size() << ",\"cost\":" << (r.status == Status::solved ? num(r.cost) : "null")
      << ",\"statistics\":{\"atoms\":" << loaded.stats.atoms << ",\"actions\":" << loaded.stats.actions
      << ",\"parse_s\":" << num(loaded.stats.parse_s) << ",\"ground_s\":" << num(loaded.stats.ground_s)
      << ",\"search_s\":" << num(st.search_s) << ",\"heuristic_s\":" << num(st.heuristic_s)
      << ",\"ehc_s\":" << num(st.ehc_s) << ",\"ehc_failed\":" << (st.ehc_failed ? "true" : "false")
      << ",\"expanded\":" << st.expanded << ",\"generated\":" << st.generated << ",\"evaluated\":" << st.evaluated
      << ",\"reopened\":" << st.reopened << ",\"dead_ends\":" << st.dead_ends << ",\"registered\":" << st.registered
      << ",\"initial_h\":" << num(st.initial_h) << ",\"total_s\":" << num(total.seconds()) << "},\"warnings\":[";
    for (std::size_t i = 0; i < loaded.warnings.size(); ++i)
      o << (i ? "," : "") << "\"" << json_escape(pddl::to_string(loaded.warnings[i])) << "\"";
    o << "]}\n";
    std::cout << o.str();
  } else {
    for (ActionId a : shown) std::cout << task.action_name(a) << "\n";
    std::cerr << "; " << to_string(r.status) << " (search " << search << ", heuristic " << heuristic << ")\n"
              << "; task: " << loaded.stats.atoms << " atoms, " << loaded.stats.actions << " actions; parse "
              << num(loaded.stats.parse_s) << " s, ground " << num(loaded.stats.ground_s) << " s\n"
              << "; search: " << num(st.search_s) << " s (heuristic " << num(st.heuristic_s) << " s"
              << (st.ehc_failed ? ", EHC failed after " + num(st.ehc_s) + " s" : std::string()) << "), expanded "
              << st.expanded << ", generated " << st.generated << ", evaluated " << st.evaluated << ", h(init) "
              << (st.initial_h == infinite_h ? std::string("inf") : num(st.initial_h)) << "\n";
    if (r.status == Status::solved)
      std::cerr << "; plan: " << shown.size() << " steps, cost " << num(r.cost) << " (validated)\n";
  }
  switch (r.status) {
    case Status::solved: return cli::exit_ok;
    case Status::unsolvable: return exit_unsolvable;
    case Status::budget_exhausted:
    case Status::cancelled: return exit_budget;
    default: return cli::exit_failure;
  }
}

}  // namespace cmd_plan

PLANKTON_REGISTER_COMMAND("plan", "solve a PDDL planning problem (FF-class planner)", 10, cmd_plan::run_plan);
