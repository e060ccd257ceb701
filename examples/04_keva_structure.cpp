// needs: keva
// SPDX-License-Identifier: MIT
/// @file examples/04_keva_structure.cpp
/// Load (or generate) a Keva structure, validate it physically, and print its abstract PDDL model.
/// Usage: example_04_keva_structure [FILE|NAME]   (default: examples/structures/cantilever.json, else "pi")
#include <plankton/keva.hpp>

#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  namespace keva = plankton::keva;
  std::string spec = argc > 1 ? argv[1] : "examples/structures/cantilever.json";
  if (argc == 1 && !std::filesystem::exists(spec)) spec = "pi";
  try {
    // 1. a file (JSON / Collada) or a library name such as tower:12 or spiral-tower:24:7.5deg
    const keva::Loaded loaded = keva::load_structure(spec);
    const keva::Structure& s = loaded.structure;
    // 2. geometry: orientations, supports, layers (throws for overlapping / floating / tilted planks)
    const keva::Analysis a = keva::analyse(s);
    std::cout << s.name << ": " << s.count() << " planks in " << a.layers.size() << " layers\n";
    for (std::size_t i = 0; i < s.count(); ++i) {
      std::cout << "  " << s.planks[i].name << " " << keva::to_string(a.orientation[i]) << " on";
      for (int j : a.supports[i]) std::cout << " " << (j < 0 ? std::string("table") : s.planks[static_cast<std::size_t>(j)].name);
      std::cout << "\n";
    }
    // 3. statics: the finished structure, and the naive layer-by-layer order
    const keva::StabilityResult st = keva::check_stability(s, a);
    std::cout << "stable: " << (st.stable ? "yes" : "no -- " + st.message) << "\n";
    const keva::OrderCheck naive = keva::check_order(s, a, keva::layer_order(a));
    if (naive.first_unstable)
      std::cout << "the layer order is unstable at stage " << *naive.first_unstable + 1 << ": " << naive.result.message << "\n";
    // 4. the abstract model (YuMi: two grippers, two plank stations), with stability precedences
    const keva::AbstractModel m = keva::make_abstract_model(s, a);
    for (auto [q, p] : m.must_precede)
      std::cout << "stability: " << s.planks[q].name << " must be placed before " << s.planks[p].name << "\n";
    std::cout << "\n" << m.domain_text() << "\n" << m.problem_text() << "\n";
    // 5. solve it with plankton's planner and check every stage of the plan's order
    const keva::BuildPlan bp = keva::solve_abstract(m, s, a);
    std::cout << "plan (" << plankton::to_string(bp.status) << ", " << bp.steps.size() << " steps, every stage "
              << (bp.stability.stable ? "stable" : "checked and repaired") << "):\n";
    for (const auto& step : bp.steps) std::cout << "  " << step << "\n";
    return plankton::has_solution(bp.status) ? 0 : 1;
  } catch (const plankton::InputError& e) {
    std::cerr << e.what() << "\n";
    return 3;
  }
}
