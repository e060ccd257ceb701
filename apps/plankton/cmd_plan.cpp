// SPDX-License-Identifier: MIT
/// @file apps/plankton/cmd_plan.cpp
/// `plankton plan DOMAIN PROBLEM`: ground a PDDL problem, search, validate, print the plan.
#include <plankton/pddl/load.hpp>
#include <plankton/symbolic.hpp>

#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>

#include "cli.hpp"

namespace cmd_plan {  // named, not anonymous: the CLI compiles as unity TUs (PLANKTON_UNITY_BUILD)

using namespace plankton;
using namespace plankton::symbolic;

/// A number in the statistics on stderr (12 significant digits; an infinite heuristic value is "null").
std::string num(double v) {
  if (v == infinite_h) return "null";
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

/// A number in the JSON output; an infinite heuristic value is null.
nlohmann::ordered_json json_num(double v) { return v == infinite_h ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v); }

/// The options of `plankton plan`.
struct PlanOptions {
  std::string domain, problem, search_name = "portfolio", heuristic_name;
  SearchKind search = SearchKind::portfolio;
  HeuristicKind heuristic = HeuristicKind::ff;
  double weight = 5, timeout = std::numeric_limits<double>::infinity();
  bool strict = false, json = false, heuristic_given = false, search_given = false, anytime = false;
};

/// The plan's printable actions: the front end may compile complex goals into an artificial final action
/// ("__reach-goal"), which is not printed.
std::vector<ActionId> shown_actions(const Task& task, const Plan& plan) {
  std::vector<ActionId> shown;
  for (ActionId a : plan)
    if (task.actions[a].name.rfind("__", 0) != 0) shown.push_back(a);
  return shown;
}

cli::ExitCode run_plan(PlanOptions& o);

cli::Run setup_plan(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  app.description(
      "Ground a PDDL domain and problem, search for a plan, validate it and print it to stdout in IPC\n"
      "form, one '(action arg ...)' per line, lowercase. Statistics go to stderr.");
  app.add_option("DOMAIN", o->domain, "PDDL domain file")->required();
  app.add_option("PROBLEM", o->problem, "PDDL problem file")->required();
  cli::add_choice<SearchKind>(app, "--search", o->search,
                              {{"portfolio", SearchKind::portfolio}, {"lama", SearchKind::lama}, {"ff", SearchKind::ff},
                               {"ehc", SearchKind::ehc}, {"gbfs", SearchKind::gbfs}, {"wastar", SearchKind::wastar},
                               {"astar", SearchKind::astar}},
                              "portfolio (default: ff and lama raced on two threads; the one needing less work\n"
                              "wins, the same plan on any machine), lama (landmarks + h_FF, lazy greedy search),\n"
                              "ff (enforced hill-climbing, then greedy best-first search), ehc, gbfs (dual queue\n"
                              "with preferred operators), wastar, astar")
      ->each([o](const std::string& s) {
        o->search_name = s;
        o->search_given = true;
      });
  cli::add_choice<HeuristicKind>(app, "--heuristic", o->heuristic,
                                 {{"ff", HeuristicKind::ff}, {"add", HeuristicKind::add}, {"max", HeuristicKind::max},
                                  {"goalcount", HeuristicKind::goalcount}, {"blind", HeuristicKind::blind},
                                  {"lmcut", HeuristicKind::lmcut}, {"lmcount", HeuristicKind::lmcount}},
                                 "for ff, ehc, gbfs, wastar, astar (default: ff; max for --search astar);\n"
                                 "lmcut: admissible (optimal with astar); lmcount: landmark count")
      ->each([o](const std::string& s) {
        o->heuristic_name = s;
        o->heuristic_given = true;
      });
  app.add_option("--weight", o->weight, "weight of weighted A* (default 5)")->option_text("W >= 1")->check(cli::at_least(1));
  app.add_option("--timeout", o->timeout, "wall-time budget for grounding + search (default: none)")
      ->option_text("SECONDS > 0")
      ->check(cli::above(0));
  app.add_flag("--anytime", o->anytime,
               "portfolio, lama: after the first plan, LAMA's restarting weighted A* (w = 5, 3, 2,\n"
               "1, then 1 until --timeout ends); each better plan is printed as found, after a line\n"
               "'; plan N, cost C ...'; the last one is the answer");
  app.add_flag("--strict", o->strict, "reject the PDDL quirks that are otherwise accepted with a warning");
  app.add_flag("--json", o->json, "print one JSON object (plan, cost, statistics) instead of the plan");
  app.footer(cli::exit_codes({{cli::ExitCode::ok, "solved (plan on stdout)"},
                              {cli::ExitCode::failure, "no plan found and no proof (only --search ehc: EHC got stuck)"},
                              {cli::ExitCode::usage, ""},
                              {cli::ExitCode::input, ""},
                              {cli::ExitCode::unsolvable, "proven unsolvable"},
                              {cli::ExitCode::budget_exhausted, "budget (--timeout) exhausted"},
                              {cli::ExitCode::invalid_plan, ""}}) +
             "\nexample:\n  plankton plan examples/pddl/blocksworld/domain.pddl "
             "examples/pddl/blocksworld/probBLOCKS-8-0.pddl");
  return [o] { return run_plan(*o); };
}

cli::ExitCode run_plan(PlanOptions& o) {
  if (o.heuristic_given && !o.search_given) {  // before the portfolio, --heuristic alone meant --search ff
    o.search = SearchKind::ff;
    o.search_name = "ff";
  }
  SearchOptions opt;
  opt.search = o.search;
  const bool landmarks = o.search == SearchKind::portfolio || o.search == SearchKind::lama;
  if (o.anytime && !landmarks) throw cli::UsageError("--anytime needs --search portfolio or lama");
  if (o.heuristic_given && landmarks)
    throw cli::UsageError("--heuristic is for --search ff, ehc, gbfs, wastar and astar");
  if (!o.heuristic_given) {
    o.heuristic = o.search == SearchKind::astar ? HeuristicKind::max : HeuristicKind::ff;
    o.heuristic_name = landmarks ? "ff+lmcount" : o.search == SearchKind::astar ? "max" : "ff";
  }
  opt.anytime = o.anytime;
  opt.heuristic = o.heuristic;
  opt.weight = o.weight;
  const double seconds = o.timeout;
  const std::string& domain = o.domain;
  const std::string& problem = o.problem;
  const std::string& search = o.search_name;
  const std::string& heuristic = o.heuristic_name;
  const bool strict = o.strict, json = o.json;

  Stopwatch total;
  pddl::LoadResult loaded = pddl::load_files(domain, problem, pddl::Options{.strict = strict});
  for (const auto& warn : loaded.warnings) std::cerr << pddl::to_string(warn) << "\n";
  const Task& task = loaded.task;
  opt.budget = Budget::of_seconds(seconds - total.seconds());
  std::string invalid;  // never expected: the searches and the validator are independent implementations
  if (o.anytime)
    opt.on_plan = [&](const SearchResult& better) {
      const auto v = validate(task, better.plan);
      if (!v.valid && invalid.empty()) invalid = v.message;
      if (!v.valid || json) return;
      const auto steps = shown_actions(task, better.plan);
      std::cout << "; plan " << better.improvements.size() << ", cost " << num(better.cost) << ", " << steps.size()
                << " steps, after " << num(total.seconds()) << " s\n";
      for (ActionId a : steps) std::cout << task.action_name(a) << "\n";
      std::cout.flush();
    };
  const SearchResult r = plan(task, opt);
  if (r.status == Status::solved && invalid.empty()) {
    const auto v = validate(task, r.plan);
    if (!v.valid) invalid = v.message;
  }
  if (!invalid.empty()) {
    std::cerr << "plankton plan: internal error: the plan found does not validate: " << invalid << "\n";
    return cli::ExitCode::invalid_plan;
  }
  const auto& st = r.stats;
  const std::vector<ActionId> shown = shown_actions(task, r.plan);
  if (json) {
    nlohmann::ordered_json j;
    j["status"] = std::string(to_string(r.status));
    j["search"] = search;
    j["heuristic"] = heuristic;
    j["plan"] = nlohmann::ordered_json::array();
    for (ActionId a : shown) j["plan"].push_back(task.action_name(a));
    j["plan_length"] = shown.size();
    j["cost"] = r.status == Status::solved ? json_num(r.cost) : nullptr;
    j["statistics"] = {{"atoms", loaded.stats.atoms},       {"actions", loaded.stats.actions},
                       {"parse_s", loaded.stats.parse_s},   {"ground_s", loaded.stats.ground_s},
                       {"search_s", st.search_s},           {"heuristic_s", st.heuristic_s},
                       {"ehc_s", st.ehc_s},                 {"ehc_failed", st.ehc_failed},
                       {"expanded", st.expanded},           {"generated", st.generated},
                       {"evaluated", st.evaluated},         {"reopened", st.reopened},
                       {"dead_ends", st.dead_ends},         {"registered", st.registered},
                       {"initial_h", json_num(st.initial_h)}, {"total_s", total.seconds()},
                       {"landmarks", st.landmarks},         {"sas_variables", st.sas_variables}};
    j["improvements"] = nlohmann::ordered_json::array();
    for (const auto& imp : r.improvements)
      j["improvements"].push_back({{"cost", json_num(imp.cost)}, {"plan_length", imp.length}, {"seconds", imp.seconds}});
    j["warnings"] = nlohmann::ordered_json::array();
    for (const auto& w : loaded.warnings) j["warnings"].push_back(pddl::to_string(w));
    std::cout << j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
  } else {
    if (!o.anytime)  // (the anytime mode printed every plan as it was found)
      for (ActionId a : shown) std::cout << task.action_name(a) << "\n";
    std::cerr << "; " << to_string(r.status) << " (search " << search << ", heuristic " << heuristic << ")\n"
              << "; task: " << loaded.stats.atoms << " atoms, " << loaded.stats.actions << " actions; parse "
              << num(loaded.stats.parse_s) << " s, ground " << num(loaded.stats.ground_s) << " s\n"
              << "; search: " << num(st.search_s) << " s (heuristic " << num(st.heuristic_s) << " s"
              << (st.ehc_failed ? ", EHC failed after " + num(st.ehc_s) + " s" : std::string()) << "), expanded "
              << st.expanded << ", generated " << st.generated << ", evaluated " << st.evaluated << ", h(init) "
              << (st.initial_h == infinite_h ? std::string("inf") : num(st.initial_h)) << "\n";
    if (st.landmarks > 0 || st.sas_variables > 0)
      std::cerr << "; SAS+: " << st.sas_variables << " variables; " << st.landmarks << " landmarks, " << st.orderings
                << " orderings (" << num(st.landmarks_s) << " s)\n";
    if (o.anytime) std::cerr << "; anytime: " << r.improvements.size() << " plans, the last one is the answer\n";
    if (r.status == Status::solved)
      std::cerr << "; plan: " << shown.size() << " steps, cost " << num(r.cost) << " (validated)\n";
  }
  switch (r.status) {
    case Status::solved: return cli::ExitCode::ok;
    case Status::unsolvable: return cli::ExitCode::unsolvable;
    case Status::budget_exhausted:
    case Status::cancelled: return cli::ExitCode::budget_exhausted;
    default: return cli::ExitCode::failure;
  }
}

}  // namespace cmd_plan

PLANKTON_REGISTER_COMMAND("plan", "solve a PDDL planning problem (FF + LAMA-class portfolio)", 10, cmd_plan::setup_plan);
