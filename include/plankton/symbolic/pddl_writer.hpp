// SPDX-License-Identifier: MIT
/// @file symbolic/pddl_writer.hpp
/// Write a grounded `Task` back as PDDL: a propositional domain (one parameterless action per ground
/// action, every object a domain constant, the original predicates kept) plus a problem. FF and
/// Fast Downward read it; atoms keep their names, so plans over it name the same atoms.
#pragma once

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#include <plankton/symbolic/task.hpp>

namespace plankton::symbolic {

/// Domain and problem text produced by `write_pddl`.
struct PddlText {
  std::string domain;   ///< `(define (domain ...) ...)`
  std::string problem;  ///< `(define (problem ...) ...)`
  /// Name of the written schema of each action (ActionId indexes this), e.g. "pick-up_a".
  std::vector<std::string> action_names;
  /// Written form of each atom (AtomId indexes this), e.g. "(on a b)"; differs from `Task::atom_name`
  /// only where a predicate name had to be sanitised (e.g. the front end's "__goal-reached").
  std::vector<std::string> atom_names;
};

namespace detail {
/// A PDDL name: letters, digits, '-' and '_', starting with a letter (other characters become '_').
inline std::string pddl_name(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  if (o.empty() || !std::isalpha(static_cast<unsigned char>(o[0]))) o = "a" + o;
  return o;
}
inline std::string pddl_atom_text(const Atom& a) {
  std::string s(1, '(');
  s.append(pddl_name(a.predicate));
  for (const auto& x : a.args) {
    s.push_back(' ');
    s.append(x);
  }
  s.push_back(')');
  return s;
}
inline std::string pddl_atom(const Task& t, AtomId a) { return pddl_atom_text(t.atoms[a]); }
inline std::string pddl_number(double v) {
  std::ostringstream os;
  os.precision(17);
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    os << static_cast<long long>(v);
  } else {
    os << v;
  }
  return os.str();
}
inline void pddl_condition(std::ostream& os, const Task& t, const Condition& c) {
  os << "(and";
  for (AtomId a : c.pos) os << " " << pddl_atom(t, a);
  for (AtomId a : c.neg) os << " (not " << pddl_atom(t, a) << ")";
  os << ")";
}
inline void pddl_effects(std::ostream& os, const Task& t, const std::vector<AtomId>& add,
                         const std::vector<AtomId>& del) {
  for (AtomId a : add) os << " " << pddl_atom(t, a);
  for (AtomId a : del) os << " (not " << pddl_atom(t, a) << ")";
}
}  // namespace detail

/// Write `task` (finalized) as a propositional PDDL domain + problem. Atoms keep their predicate and object
/// names where they are valid PDDL names (letter first; others are sanitised, see `PddlText::atom_names`);
/// action schema names are the ground names joined by '_' (sanitised, made unique).
/// Requirements are derived from the task: `:strips`, plus `:negative-preconditions`, `:conditional-effects`
/// and `:action-costs` (costs are `(increase (total-cost) c)` with metric `minimize (total-cost)`) when used
/// (costs are written when `has_costs` is set or any action cost differs from 1).
[[nodiscard]] inline PddlText write_pddl(const Task& task) {
  PddlText out;
  const std::string dname = task.domain_name.empty() ? "plankton-task" : task.domain_name;
  const std::string pname = task.problem_name.empty() ? "plankton-problem" : task.problem_name;
  bool neg = !task.goal.neg.empty(), cond = false;
  // costs are written when the task uses them or when some cost is not 1 (e.g. a zero-cost compiled action)
  const bool costs = task.has_costs || std::any_of(task.actions.begin(), task.actions.end(),
                                                   [](const Action& a) { return a.cost != 1.0; });
  std::map<std::string, std::size_t> arity;
  std::set<std::string> objects;
  for (const auto& a : task.atoms) {
    arity.emplace(detail::pddl_name(a.predicate), a.args.size());
    out.atom_names.push_back(detail::pddl_atom_text(a));
    objects.insert(a.args.begin(), a.args.end());
  }
  for (const auto& a : task.actions) {
    neg = neg || !a.pre.neg.empty();
    cond = cond || !a.cond.empty();
    for (const auto& e : a.cond) neg = neg || !e.condition.neg.empty();
  }
  // action schema names: name_arg1_arg2, made unique with a numeric suffix when needed
  std::unordered_set<std::string> used;
  for (const auto& a : task.actions) {
    std::string n = a.name;
    for (const auto& x : a.args) n += "_" + x;
    n = detail::pddl_name(n);
    std::string u = n;
    for (int k = 2; !used.insert(u).second; ++k) u = n + "_" + std::to_string(k);
    out.action_names.push_back(u);
  }
  std::ostringstream d;
  d << "; grounded by plankton from domain " << dname << ", problem " << pname << "\n";
  d << "(define (domain " << dname << "-grounded)\n  (:requirements :strips";
  if (neg) d << " :negative-preconditions";
  if (cond) d << " :conditional-effects";
  if (costs) d << " :action-costs";
  d << ")\n";
  if (!objects.empty()) {
    d << "  (:constants";
    for (const auto& o : objects) d << " " << o;
    d << ")\n";
  }
  d << "  (:predicates";
  for (const auto& [p, n] : arity) {
    d << "\n    (" << p;
    for (std::size_t i = 0; i < n; ++i) d << " ?x" << i;
    d << ")";
  }
  d << ")\n";
  if (costs) d << "  (:functions (total-cost) - number)\n";
  for (ActionId i = 0; i < task.num_actions(); ++i) {
    const Action& a = task.actions[i];
    d << "  (:action " << out.action_names[i] << "\n    :parameters ()\n    :precondition ";
    detail::pddl_condition(d, task, a.pre);
    d << "\n    :effect (and";
    detail::pddl_effects(d, task, a.add, a.del);
    for (const auto& e : a.cond) {
      d << "\n      (when ";
      detail::pddl_condition(d, task, e.condition);
      d << " (and";
      detail::pddl_effects(d, task, e.add, e.del);
      d << "))";
    }
    if (costs) d << " (increase (total-cost) " << detail::pddl_number(a.cost) << ")";
    d << "))\n";
  }
  d << ")\n";
  std::ostringstream p;
  p << "(define (problem " << pname << ")\n  (:domain " << dname << "-grounded)\n  (:init";
  for (std::size_t i = 0; i < task.num_atoms(); ++i)
    if (task.init.test(i)) p << "\n    " << out.atom_names[i];
  if (costs) p << "\n    (= (total-cost) 0)";
  p << ")\n  (:goal ";
  detail::pddl_condition(p, task, task.goal);
  p << ")";
  if (costs) p << "\n  (:metric minimize (total-cost))";
  p << ")\n";
  out.domain = d.str();
  out.problem = p.str();
  return out;
}

}  // namespace plankton::symbolic
