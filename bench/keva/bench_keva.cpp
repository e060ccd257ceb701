// SPDX-License-Identifier: MIT
/// @file bench/keva/bench_keva.cpp
/// Abstract-model benchmark: for each structure (default: the 100-plank wall:10:10 and tower:100), time
/// geometric analysis, model generation (including the stability-precedence screen), grounding
/// (pddl::load_strings) and search (symbolic::plan, FF configuration), and the LP check of every stage of the
/// produced order. CSV on stdout, one row per run. Usage: plankton-bench-keva [RUNS] [STRUCTURE...]
#include <plankton/keva.hpp>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  namespace keva = plankton::keva;
  int runs = 5;
  std::vector<std::string> specs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i == 1 && !a.empty() && std::isdigit(static_cast<unsigned char>(a[0]))) runs = std::max(1, std::atoi(a.c_str()));
    else specs.push_back(a);
  }
  if (specs.empty()) specs = {"wall:10:10", "tower:100"};
  std::cout << "structure,planks,run,analyse_s,generate_s,ground_s,search_s,ground_plus_search_s,atoms,actions,plan_steps,"
               "status,valid,supports_first,stage_check_s,stages_stable\n";
  for (const auto& spec : specs) {
    for (int r = 0; r < runs; ++r) {
      try {
        const keva::Structure s = keva::load_structure(spec).structure;
        plankton::Stopwatch sw;
        const keva::Analysis a = keva::analyse(s);
        const double analyse_s = sw.seconds();
        sw.reset();
        const keva::AbstractModel m = keva::make_abstract_model(s, a);
        const std::string domain = m.domain_text(), problem = m.problem_text();
        const double generate_s = sw.seconds();
        sw.reset();
        const auto loaded = plankton::pddl::load_strings(domain, problem);
        const double ground_s = sw.seconds();
        sw.reset();
        const auto res = plankton::symbolic::plan(loaded.task);
        const double search_s = sw.seconds();
        const bool valid = plankton::has_solution(res.status) && plankton::symbolic::validate(loaded.task, res.plan).valid;
        std::vector<std::size_t> order;
        for (auto id : res.plan) {
          const auto& act = loaded.task.actions[id];
          if (act.name.rfind("put_down_on", 0) == 0)
            if (auto i = m.plank_of(act.args[1])) order.push_back(*i);
        }
        bool supports_first = order.size() == s.count();
        std::vector<char> placed(s.count(), 0);
        for (auto i : order) {
          for (int j : a.supports[i]) supports_first = supports_first && (j < 0 || placed[static_cast<std::size_t>(j)]);
          placed[i] = 1;
        }
        sw.reset();
        const keva::OrderCheck oc = keva::check_order(s, a, order);
        const double stage_s = sw.seconds();
        std::cout << spec << ',' << s.count() << ',' << r << ',' << analyse_s << ',' << generate_s << ',' << ground_s << ','
                  << search_s << ',' << ground_s + search_s << ',' << loaded.task.atoms.size() << ','
                  << loaded.task.actions.size() << ',' << res.plan.size() << ',' << plankton::to_string(res.status) << ','
                  << valid << ',' << supports_first << ',' << stage_s << ',' << oc.stable << "\n";
      } catch (const plankton::InputError& e) {
        std::cerr << e.what() << "\n";
        return 3;
      }
    }
  }
  return 0;
}
