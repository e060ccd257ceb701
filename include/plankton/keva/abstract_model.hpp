// SPDX-License-Identifier: MIT
/// @file keva/abstract_model.hpp
/// The abstract symbolic model of a structure (thesis ch. 2.1), generated as a lifted PDDL AST and written with
/// `pddl::to_pddl`: planks are objects, orientation is a predicate with three values, a plank is put down on
/// the table or on 1, 2 or 3 supporting planks (separate actions, placement regions abstracted away), at most
/// three planks side by side on any plank and a capacity on the table, `human_place_plank` puts a plank at a
/// free station, a gripper picks it and puts it down; a plank goes down only once its supports are placed.
///
/// The target support relations and orientations are *static* facts (`target-on2 p q1 q2`, `target-orient`),
/// so reachability grounding keeps one put-down action per (gripper, plank, slot count). Failure hooks for
/// geometric refinement are static predicates used as preconditions: `(obstructs ?q ?p)` (q, once placed,
/// obstructs placing p), `(cannot-place ?g ?p)`, `(cannot-pick ?g ?s)`, and the stability hook
/// `(must-precede ?q ?p)`, filled from the stability analysis (`stability_precedences`).
#pragma once

#include <plankton/core/status.hpp>
#include <plankton/core/stopwatch.hpp>
#include <plankton/keva/contacts.hpp>
#include <plankton/keva/stability.hpp>
#include <plankton/keva/structure.hpp>
#include <plankton/pddl/ast.hpp>
#include <plankton/pddl/load.hpp>
#include <plankton/pddl/writer.hpp>
#include <plankton/symbolic/search.hpp>
#include <plankton/symbolic/validate.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace plankton::keva {

/// Robot parameters the abstract model needs.
struct RobotSpec {
  std::string name = "yumi";  ///< robot name
  int grippers = 2;           ///< number of grippers (YuMi 2, Fetch 1)
  /// ABB YuMi: two grippers.
  [[nodiscard]] static RobotSpec yumi() { return {"yumi", 2}; }
  /// Fetch: one gripper.
  [[nodiscard]] static RobotSpec fetch() { return {"fetch", 1}; }
  /// By name ("yumi", "fetch"); throws `plankton.keva.model.unknown_robot`.
  [[nodiscard]] static RobotSpec from_name(const std::string& n) {
    if (n == "yumi") return yumi();
    if (n == "fetch") return fetch();
    ::plankton::detail::throw_input_error("plankton.keva.model.unknown_robot", SourceLocation{"", 0, 0, "robot"},
                                          "unknown robot '" + n + "' (valid: yumi, fetch)");
  }
};

/// Failure-hook facts added to the initial state (plank indices; gripper indices 0-based).
struct Hooks {
  std::vector<std::pair<std::size_t, std::size_t>> obstructs;   ///< (q, p): q once placed obstructs placing p
  std::vector<std::pair<int, std::size_t>> cannot_place;        ///< (g, p): gripper g cannot place plank p
  std::vector<std::pair<int, int>> cannot_pick;                 ///< (g, s): gripper g cannot reach station s
  std::vector<std::pair<std::size_t, std::size_t>> must_precede;  ///< (q, p): q must be placed before p
};

/// Options of the model generator.
struct ModelOptions {
  RobotSpec robot{};               ///< grippers
  int stations = 2;                ///< plank stations (>= 1)
  int table_capacity = 0;          ///< planks on the table footprint; 0: max(3, planks on the table in the target)
  int plank_capacity = 3;          ///< planks side by side on one plank (the thesis: 3, the gripper width rule)
  bool stability_order = true;     ///< add `must-precede` facts from the stability analysis
  bool one_in_the_air = true;      ///< at most one plank held at a time (`hands-idle`): an arm picks only when no
                                   ///< other holds a plank, as the refinement (the other arm waits tucked) assumes
  StabilityOptions stability{};    ///< parameters of that analysis
};

/// A generated model: the lifted domain and problem, and the object name of each plank.
struct AbstractModel {
  pddl::Domain domain;                          ///< lifted domain (write with `domain_text()`)
  pddl::Problem problem;                        ///< problem (write with `problem_text()`)
  std::vector<std::string> plank_object;        ///< PDDL object name per plank index
  std::vector<std::pair<std::size_t, std::size_t>> must_precede;  ///< stability facts that were added
  std::vector<std::size_t> unbuildable;         ///< planks no single-plank order can place stably
  /// The domain as PDDL text.
  [[nodiscard]] std::string domain_text() const { return pddl::to_pddl(domain); }
  /// The problem as PDDL text.
  [[nodiscard]] std::string problem_text() const { return pddl::to_pddl(problem); }
  /// Plank index of a PDDL object name.
  [[nodiscard]] std::optional<std::size_t> plank_of(const std::string& obj) const {
    for (std::size_t i = 0; i < plank_object.size(); ++i)
      if (plank_object[i] == obj) return i;
    return std::nullopt;
  }
};

namespace detail {

inline std::string pddl_name(const std::string& in, const std::string& prefix) {
  std::string o;
  for (char c : in) o += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : '-';
  if (o.empty() || !std::isalpha(static_cast<unsigned char>(o[0]))) o = prefix + o;
  return o;
}

inline std::vector<pddl::TypedName> vars(std::initializer_list<std::pair<const char*, const char*>> vs) {
  std::vector<pddl::TypedName> out;
  for (auto [n, t] : vs) out.push_back(pddl::TypedName{n, {t}, {}});
  return out;
}

using F = pddl::Formula;
using E = pddl::Effect;
inline F atom(const char* p, std::vector<std::string> args) { return F::make_atom(p, args); }

}  // namespace detail

/// Stability precedences: for every plank p whose minimal assembly (p and its transitive supports) fails the
/// centre-of-mass test (it would tip: the fast necessary check, so this screen is cheap), a plank c (with its
/// supports, not resting on p) whose addition makes that assembly stable under the full LP test is required
/// first: `(must-precede c p)`. Planks no such c fixes are returned in `unbuildable` (they need temporary
/// support). Instabilities the screen misses are caught by the stage-by-stage LP check of the produced order.
[[nodiscard]] inline std::vector<std::pair<std::size_t, std::size_t>> stability_precedences(
    const Structure& s, const Analysis& a, const StabilityOptions& opt, std::vector<std::size_t>* unbuildable = nullptr) {
  const std::size_t n = s.planks.size();
  auto closure = [&](std::size_t p) {  // p and everything below it
    std::vector<char> in(n, 0);
    std::vector<std::size_t> st{p};
    in[p] = 1;
    while (!st.empty()) {
      const std::size_t k = st.back();
      st.pop_back();
      for (int j : a.supports[k])
        if (j >= 0 && !in[static_cast<std::size_t>(j)]) in[static_cast<std::size_t>(j)] = 1, st.push_back(static_cast<std::size_t>(j));
    }
    return in;
  };
  StabilityOptions screen = opt;
  screen.com_check = true;
  screen.lp = false;
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t p = 0; p < n; ++p) {
    const std::vector<char> A = closure(p);
    if (check_stability(s, a, A, screen).stable) continue;
    bool fixed = false;
    for (std::size_t c = 0; c < n && !fixed; ++c) {
      if (A[c]) continue;
      const std::vector<char> C = closure(c);
      if (C[p]) continue;  // c rests on p: it cannot come first
      std::vector<char> B = A;
      for (std::size_t k = 0; k < n; ++k) B[k] = B[k] || C[k];
      if (check_stability(s, a, B, opt).stable) {
        out.emplace_back(c, p);
        fixed = true;
      }
    }
    if (!fixed && unbuildable) unbuildable->push_back(p);
  }
  return out;
}

/// Generate the abstract model of an analysed structure (throws `plankton.keva.model.*` for structures the
/// abstraction cannot express: more than 3 supports, more planks on a plank than `plank_capacity`).
[[nodiscard]] inline AbstractModel make_abstract_model(const Structure& s, const Analysis& a, const ModelOptions& opt = {},
                                                       const Hooks& hooks = {}) {
  using detail::atom;
  using F = pddl::Formula;
  using E = pddl::Effect;
  const std::size_t n = s.planks.size();
  if (opt.robot.grippers < 1 || opt.stations < 1)
    ::plankton::detail::throw_input_error("plankton.keva.model.bad_option", SourceLocation{"", 0, 0, "robot/stations"},
                                          "the model needs at least one gripper and one station");
  AbstractModel m;
  // objects
  std::map<std::string, int> used;
  for (const auto& p : s.planks) {
    std::string o = detail::pddl_name(p.name, "p-");
    if (used[o]++ > 0) o += "-" + std::to_string(used[o]);
    m.plank_object.push_back(o);
  }
  std::vector<std::size_t> carried(n, 0);
  int on_table = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int planks_below = 0;
    for (int j : a.supports[i]) {
      if (j < 0) ++on_table;
      else ++carried[static_cast<std::size_t>(j)], ++planks_below;
    }
    if (planks_below > 3 || (planks_below > 0 && a.on_table(i)))
      ::plankton::detail::throw_input_error("plankton.keva.model.too_many_supports", SourceLocation{"", 0, 0, s.planks[i].name},
                                            "plank '" + s.planks[i].name + "' rests on " + std::to_string(a.supports[i].size()) +
                                                " supports; the abstract model places a plank on the table or on 1, 2 or 3 planks");
  }
  for (std::size_t j = 0; j < n; ++j)
    if (static_cast<int>(carried[j]) > opt.plank_capacity)
      ::plankton::detail::throw_input_error("plankton.keva.model.too_many_on_plank", SourceLocation{"", 0, 0, s.planks[j].name},
                                            "plank '" + s.planks[j].name + "' carries " + std::to_string(carried[j]) +
                                                " planks; at most " + std::to_string(opt.plank_capacity) + " fit side by side");
  const int table_cap = opt.table_capacity > 0 ? opt.table_capacity : std::max(3, on_table);
  if (table_cap < on_table)
    ::plankton::detail::throw_input_error("plankton.keva.model.table_capacity", SourceLocation{"", 0, 0, "table_capacity"},
                                          std::to_string(on_table) + " planks rest on the table but its capacity is " + std::to_string(table_cap));
  const int max_count = std::max(table_cap, opt.plank_capacity);
  auto cnt = [](int k) { return "n" + std::to_string(k); };

  // ---- domain ----
  pddl::Domain& d = m.domain;
  d.name = "keva-abstract";
  for (const char* r : {":strips", ":typing", ":negative-preconditions", ":conditional-effects"})
    d.requirements.push_back(pddl::Requirement{r, {}});
  for (const char* t : {"plank", "gripper", "station", "orient", "count"}) d.types.push_back(pddl::TypedName{t, {}, {}});
  for (const char* c : {"horizontal", "vertical", "sideways"}) d.constants.push_back(pddl::TypedName{c, {"orient"}, {}});
  auto pred = [&](const char* name, std::initializer_list<std::pair<const char*, const char*>> ps) {
    d.predicates.push_back(pddl::PredicateDecl{name, detail::vars(ps), {}});
  };
  pred("in-stock", {{"?p", "plank"}});
  pred("at-station", {{"?p", "plank"}, {"?s", "station"}});
  pred("station-free", {{"?s", "station"}});
  pred("free", {{"?g", "gripper"}});
  pred("holding", {{"?g", "gripper"}, {"?p", "plank"}});
  pred("placed", {{"?p", "plank"}});
  pred("unblocked", {{"?p", "plank"}});
  pred("oriented", {{"?p", "plank"}, {"?o", "orient"}});
  pred("on-table", {{"?p", "plank"}});
  pred("on", {{"?p", "plank"}, {"?q", "plank"}});
  pred("slots", {{"?q", "plank"}, {"?n", "count"}});
  pred("table-slots", {{"?n", "count"}});
  pred("succ", {{"?n", "count"}, {"?m", "count"}});
  pred("plank-slot-free", {{"?q", "plank"}, {"?n", "count"}});
  pred("table-slot-free", {{"?n", "count"}});
  pred("target-orient", {{"?p", "plank"}, {"?o", "orient"}});
  pred("target-table", {{"?p", "plank"}});
  pred("target-on1", {{"?p", "plank"}, {"?q", "plank"}});
  pred("target-on2", {{"?p", "plank"}, {"?q1", "plank"}, {"?q2", "plank"}});
  pred("target-on3", {{"?p", "plank"}, {"?q1", "plank"}, {"?q2", "plank"}, {"?q3", "plank"}});
  pred("obstructs", {{"?q", "plank"}, {"?p", "plank"}});
  pred("cannot-place", {{"?g", "gripper"}, {"?p", "plank"}});
  pred("cannot-pick", {{"?g", "gripper"}, {"?s", "station"}});
  pred("must-precede", {{"?q", "plank"}, {"?p", "plank"}});
  if (opt.one_in_the_air) pred("hands-idle", {});

  {  // human_place_plank: a person puts a plank at a free station
    pddl::ActionDecl act;
    act.name = "human_place_plank";
    act.params = detail::vars({{"?p", "plank"}, {"?s", "station"}});
    act.precondition = F::make_and({atom("in-stock", {"?p"}), atom("station-free", {"?s"})});
    act.effect = E::make_and({E::make_del("in-stock", {"?p"}), E::make_del("station-free", {"?s"}),
                              E::make_add("at-station", {"?p", "?s"})});
    d.actions.push_back(std::move(act));
  }
  {  // pick_plank: a free gripper takes a plank from a station
    pddl::ActionDecl act;
    act.name = "pick_plank";
    act.params = detail::vars({{"?g", "gripper"}, {"?p", "plank"}, {"?s", "station"}});
    std::vector<F> pre{atom("free", {"?g"}), atom("at-station", {"?p", "?s"}), F::make_not(atom("cannot-pick", {"?g", "?s"}))};
    std::vector<E> eff{E::make_del("free", {"?g"}), E::make_del("at-station", {"?p", "?s"}),
                       E::make_add("station-free", {"?s"}), E::make_add("holding", {"?g", "?p"})};
    if (opt.one_in_the_air) {
      pre.push_back(atom("hands-idle", {}));
      eff.push_back(E::make_del("hands-idle", {}));
    }
    act.precondition = F::make_and(std::move(pre));
    act.effect = E::make_and(std::move(eff));
    d.actions.push_back(std::move(act));
  }
  // Hooks without quantified preconditions (whose DNF would explode): putting p down makes every plank it
  // obstructs, and every plank that must precede it, "blocked" (unblocked deleted); a blocked plank can never
  // go down, so a plan places those first. The positive fluent lets delete-relaxation heuristics see the dead end.
  auto common_pre = [&](std::vector<F> pre) {
    pre.push_back(atom("holding", {"?g", "?p"}));
    pre.push_back(atom("target-orient", {"?p", "?o"}));
    pre.push_back(atom("unblocked", {"?p"}));
    pre.push_back(F::make_not(atom("cannot-place", {"?g", "?p"})));
    return F::make_and(std::move(pre));
  };
  auto common_eff = [&](std::vector<E> eff) {
    eff.push_back(E::make_del("holding", {"?g", "?p"}));
    eff.push_back(E::make_add("free", {"?g"}));
    if (opt.one_in_the_air) eff.push_back(E::make_add("hands-idle", {}));
    eff.push_back(E::make_add("placed", {"?p"}));
    eff.push_back(E::make_add("oriented", {"?p", "?o"}));
    eff.push_back(E::make_forall(detail::vars({{"?x", "plank"}}),
                                 E::make_when(atom("obstructs", {"?p", "?x"}), E::make_del("unblocked", {"?x"}))));
    eff.push_back(E::make_forall(detail::vars({{"?x", "plank"}}),
                                 E::make_when(atom("must-precede", {"?x", "?p"}), E::make_del("unblocked", {"?x"}))));
    return E::make_and(std::move(eff));
  };
  {
    pddl::ActionDecl act;
    act.name = "put_down_on_table";
    act.params = detail::vars({{"?g", "gripper"}, {"?p", "plank"}, {"?o", "orient"}, {"?n", "count"}, {"?m", "count"}});
    act.precondition = common_pre({atom("target-table", {"?p"}), atom("table-slots", {"?n"}), atom("table-slot-free", {"?n"}),
                                   atom("succ", {"?n", "?m"})});
    act.effect = common_eff({E::make_add("on-table", {"?p"}), E::make_del("table-slots", {"?n"}), E::make_add("table-slots", {"?m"})});
    d.actions.push_back(std::move(act));
  }
  for (int k = 1; k <= 3; ++k) {
    pddl::ActionDecl act;
    act.name = "put_down_on_" + std::to_string(k);
    act.params = detail::vars({{"?g", "gripper"}, {"?p", "plank"}, {"?o", "orient"}});
    std::vector<std::string> target{"?p"};
    std::vector<F> pre;
    std::vector<E> eff;
    for (int j = 1; j <= k; ++j) {
      const std::string q = "?q" + std::to_string(j), nn = "?n" + std::to_string(j), mm = "?m" + std::to_string(j);
      act.params.push_back(pddl::TypedName{q, {"plank"}, {}});
      act.params.push_back(pddl::TypedName{nn, {"count"}, {}});
      act.params.push_back(pddl::TypedName{mm, {"count"}, {}});
      target.push_back(q);
      pre.push_back(atom("placed", {q}));
      pre.push_back(atom("slots", {q, nn}));
      pre.push_back(atom("plank-slot-free", {q, nn}));
      pre.push_back(atom("succ", {nn, mm}));
      eff.push_back(E::make_add("on", {"?p", q}));
      eff.push_back(E::make_del("slots", {q, nn}));
      eff.push_back(E::make_add("slots", {q, mm}));
    }
    const std::string tp = "target-on" + std::to_string(k);
    pre.insert(pre.begin(), F::make_atom(tp, target));
    act.precondition = common_pre(std::move(pre));
    act.effect = common_eff(std::move(eff));
    d.actions.push_back(std::move(act));
  }

  // ---- problem ----
  pddl::Problem& p = m.problem;
  p.name = detail::pddl_name(s.name, "s-");
  p.domain_name = d.name;
  auto obj = [&](const std::string& name, const char* type) { p.objects.push_back(pddl::TypedName{name, {type}, {}}); };
  for (const auto& o : m.plank_object) obj(o, "plank");
  for (int g = 0; g < opt.robot.grippers; ++g) obj("g" + std::to_string(g + 1), "gripper");
  for (int k = 0; k < opt.stations; ++k) obj("s" + std::to_string(k + 1), "station");
  for (int k = 0; k <= max_count; ++k) obj(cnt(k), "count");
  auto init = [&](const std::string& pr, std::vector<std::string> args) { p.init.push_back(F::make_atom(pr, args).atom); };
  for (const auto& o : m.plank_object) init("in-stock", {o}), init("slots", {o, cnt(0)}), init("unblocked", {o});
  for (int k = 0; k < opt.stations; ++k) init("station-free", {"s" + std::to_string(k + 1)});
  for (int g = 0; g < opt.robot.grippers; ++g) init("free", {"g" + std::to_string(g + 1)});
  if (opt.one_in_the_air) init("hands-idle", {});
  init("table-slots", {cnt(0)});
  for (int k = 0; k < max_count; ++k) init("succ", {cnt(k), cnt(k + 1)});
  // a plank takes at most plank_capacity (3) planks side by side; the static facts stop at the number it
  // carries in the target, which changes no plan but keeps relaxed reachability (and the grounding) tight
  for (std::size_t j = 0; j < n; ++j)
    for (int k = 0; k < std::min(opt.plank_capacity, static_cast<int>(carried[j])); ++k)
      init("plank-slot-free", {m.plank_object[j], cnt(k)});
  for (int k = 0; k < table_cap; ++k) init("table-slot-free", {cnt(k)});
  std::vector<F> goal;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string o(to_string(a.orientation[i]));
    init("target-orient", {m.plank_object[i], o});
    goal.push_back(atom("oriented", {m.plank_object[i], o}));
    if (a.on_table(i)) {
      init("target-table", {m.plank_object[i]});
      goal.push_back(atom("on-table", {m.plank_object[i]}));
      continue;
    }
    std::vector<std::string> args{m.plank_object[i]};
    for (int j : a.supports[i]) {
      args.push_back(m.plank_object[static_cast<std::size_t>(j)]);
      goal.push_back(atom("on", {m.plank_object[i], m.plank_object[static_cast<std::size_t>(j)]}));
    }
    init("target-on" + std::to_string(args.size() - 1), args);
  }
  p.goal = F::make_and(std::move(goal));
  auto check = [&](std::size_t i, const char* what) {
    if (i >= n)
      ::plankton::detail::throw_input_error("plankton.keva.model.bad_hook", SourceLocation{"", 0, 0, what},
                                            std::string(what) + " names plank index " + std::to_string(i) + " of " + std::to_string(n));
  };
  for (auto [q, pl] : hooks.obstructs) check(q, "obstructs"), check(pl, "obstructs"), init("obstructs", {m.plank_object[q], m.plank_object[pl]});
  for (auto [g, pl] : hooks.cannot_place) {
    check(pl, "cannot_place");
    if (g < 0 || g >= opt.robot.grippers)
      ::plankton::detail::throw_input_error("plankton.keva.model.bad_hook", SourceLocation{"", 0, 0, "cannot_place"},
                                            "gripper index " + std::to_string(g) + " out of range");
    init("cannot-place", {"g" + std::to_string(g + 1), m.plank_object[pl]});
  }
  for (auto [g, st] : hooks.cannot_pick) {
    if (g < 0 || g >= opt.robot.grippers || st < 0 || st >= opt.stations)
      ::plankton::detail::throw_input_error("plankton.keva.model.bad_hook", SourceLocation{"", 0, 0, "cannot_pick"},
                                            "gripper or station index out of range");
    init("cannot-pick", {"g" + std::to_string(g + 1), "s" + std::to_string(st + 1)});
  }
  auto prec = hooks.must_precede;
  if (opt.stability_order) {
    m.must_precede = stability_precedences(s, a, opt.stability, &m.unbuildable);
    prec.insert(prec.end(), m.must_precede.begin(), m.must_precede.end());
  }
  for (auto [q, pl] : prec) check(q, "must_precede"), check(pl, "must_precede"), init("must-precede", {m.plank_object[q], m.plank_object[pl]});
  return m;
}

/// A solved abstract problem: the plan, the placement order it implies and its stability check.
struct BuildPlan {
  Status status = Status::failed;         ///< the planner's status
  symbolic::Plan plan;                    ///< ground action ids into `task`
  std::vector<std::string> steps;         ///< action names, e.g. "(put_down_on_2 g1 p3 horizontal p1 n0 n1 p2 n0 n1)"
  std::vector<std::size_t> order;         ///< plank indices in the order they are put down
  std::vector<int> gripper;               ///< per plank index: the gripper (0-based) that put it down, -1 if none
  bool valid = false;                     ///< the plan passed `symbolic::validate`
  bool supports_first = false;            ///< every plank is put down after all its supports
  OrderCheck stability;                   ///< stage-by-stage stability of `order`
  bool repaired = false;                  ///< `order` was repaired after an unstable stage (see keva.md)
  double ground_s = 0, search_s = 0;      ///< timings
  std::size_t atoms = 0, actions = 0;     ///< grounded task size
};

/// Ground (with the pddl loader) and solve (with the symbolic planner) an abstract model, validate the plan,
/// check that supports come first, check the stability of every stage and repair the order if needed.
[[nodiscard]] inline BuildPlan solve_abstract(const AbstractModel& m, const Structure& s, const Analysis& a,
                                              const symbolic::SearchOptions& sopt = {}, const StabilityOptions& stab = {},
                                              bool check_stages = true) {
  BuildPlan out;
  Stopwatch sw;
  const auto loaded = pddl::load_strings(m.domain_text(), m.problem_text(), pddl::Options{}, "<keva-domain>", "<keva-problem>");
  out.ground_s = sw.seconds();
  out.atoms = loaded.task.atoms.size();
  out.actions = loaded.task.actions.size();
  sw.reset();
  const auto res = symbolic::plan(loaded.task, sopt);
  out.search_s = sw.seconds();
  out.status = res.status;
  if (!has_solution(res.status)) return out;
  out.plan = res.plan;
  out.valid = symbolic::validate(loaded.task, res.plan).valid;
  out.gripper.assign(s.planks.size(), -1);
  for (auto id : res.plan) {
    const auto& act = loaded.task.actions[id];
    out.steps.push_back(loaded.task.action_name(id));
    if (act.name.rfind("put_down_on", 0) == 0 && act.args.size() >= 2) {
      if (auto i = m.plank_of(act.args[1])) {
        out.order.push_back(*i);
        out.gripper[*i] = std::stoi(act.args[0].substr(1)) - 1;
      }
    }
  }
  out.supports_first = out.order.size() == s.planks.size();
  std::vector<char> placed(s.planks.size(), 0);
  for (std::size_t i : out.order) {
    for (int j : a.supports[i])
      if (j >= 0 && !placed[static_cast<std::size_t>(j)]) out.supports_first = false;
    placed[i] = 1;
  }
  if (check_stages) {
    out.stability = check_order(s, a, out.order, stab);
    if (!out.stability.stable) {
      if (auto fixed = repair_order(s, a, out.order, stab)) {
        out.order = *fixed;
        out.repaired = true;
      }
    }
  }
  return out;
}

}  // namespace plankton::keva
