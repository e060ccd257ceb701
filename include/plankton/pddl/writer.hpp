// SPDX-License-Identifier: MIT
/// @file pddl/writer.hpp
/// Print the lifted AST back as PDDL text (`to_pddl(domain)`, `to_pddl(problem)`).
///
/// The output parses back to an equivalent AST (same grounded task). Requirements are written as stored in
/// the AST; build domains in code with every requirement they use so that strict mode accepts the output.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <plankton/pddl/ast.hpp>

namespace plankton::pddl {

namespace detail {

inline std::string number_to_pddl(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s += '0';
  return s;
}

inline void typed(std::string& out, const std::vector<TypedName>& xs) {
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (i) out += ' ';
    out += xs[i].name;
    const bool last_of_group = i + 1 == xs.size() || xs[i + 1].types != xs[i].types;
    if (last_of_group && !xs[i].types.empty()) {
      out += " - ";
      if (xs[i].types.size() == 1) {
        out += xs[i].types[0];
      } else {
        out += "(either";
        for (const auto& t : xs[i].types) out += ' ' + t;
        out += ')';
      }
    }
  }
}

inline void atom(std::string& out, const AtomicFormula& a) {
  out += '(' + a.predicate;
  for (const auto& t : a.args) out += ' ' + t.name;
  out += ')';
}

inline void formula(std::string& out, const Formula& f) {
  switch (f.kind) {
    case FormulaKind::atom: atom(out, f.atom); return;
    case FormulaKind::conj: out += "(and"; break;
    case FormulaKind::disj: out += "(or"; break;
    case FormulaKind::neg: out += "(not"; break;
    case FormulaKind::imply: out += "(imply"; break;
    case FormulaKind::exists:
    case FormulaKind::forall:
      out += f.kind == FormulaKind::exists ? "(exists (" : "(forall (";
      typed(out, f.vars);
      out += ')';
      break;
  }
  for (const auto& c : f.children) {
    out += ' ';
    formula(out, c);
  }
  out += ')';
}

inline void effect(std::string& out, const Effect& e) {
  switch (e.kind) {
    case EffectKind::add: atom(out, e.atom); return;
    case EffectKind::del:
      out += "(not ";
      atom(out, e.atom);
      out += ')';
      return;
    case EffectKind::increase:
      out += "(increase (total-cost) ";
      if (e.amount.is_constant) out += number_to_pddl(e.amount.value);
      else atom(out, e.amount.function);
      out += ')';
      return;
    case EffectKind::conj: out += "(and"; break;
    case EffectKind::forall:
      out += "(forall (";
      typed(out, e.vars);
      out += ')';
      break;
    case EffectKind::when:
      out += "(when ";
      formula(out, e.condition);
      break;
  }
  for (const auto& c : e.children) {
    out += ' ';
    effect(out, c);
  }
  out += ')';
}

inline void requirements(std::string& out, const std::vector<Requirement>& rs) {
  if (rs.empty()) return;
  out += "  (:requirements";
  for (const auto& r : rs) out += ' ' + r.name;
  out += ")\n";
}

}  // namespace detail

namespace detail {
inline void uses(const Formula& f, unsigned& r, bool under_not = false) {
  switch (f.kind) {
    case FormulaKind::atom:
      if (f.atom.predicate == "=") r |= 1u << 4;
      else if (under_not) r |= 1u << 2;
      return;
    case FormulaKind::neg:
      if (f.children[0].kind != FormulaKind::atom) r |= 1u << 3;
      uses(f.children[0], r, true);
      return;
    case FormulaKind::disj:
    case FormulaKind::imply: r |= 1u << 3; break;
    case FormulaKind::exists: r |= 1u << 5; break;
    case FormulaKind::forall: r |= 1u << 6; break;
    case FormulaKind::conj: break;
  }
  for (const auto& c : f.children) uses(c, r);
}
inline void uses(const Effect& e, unsigned& r) {
  if (e.kind == EffectKind::when) {
    r |= 1u << 7;
    uses(e.condition, r);
  }
  if (e.kind == EffectKind::forall) r |= 1u << 7;
  if (e.kind == EffectKind::increase) r |= 1u << 8;
  for (const auto& c : e.children) uses(c, r);
}
inline bool typed(const std::vector<TypedName>& xs) {
  for (const auto& x : xs)
    if (!x.types.empty()) return true;
  return false;
}
}  // namespace detail

/// The requirements a domain (and optionally its problem) actually uses, in canonical order: set
/// `domain.requirements` from this before writing a domain built in code, so that strict mode accepts it.
[[nodiscard]] inline std::vector<Requirement> required_requirements(const Domain& d, const Problem* p = nullptr) {
  unsigned r = 1u;  // :strips
  bool typing = !d.types.empty() || detail::typed(d.constants);
  for (const auto& x : d.predicates) typing |= detail::typed(x.params);
  for (const auto& a : d.actions) {
    typing |= detail::typed(a.params);
    detail::uses(a.precondition, r);
    detail::uses(a.effect, r);
  }
  if (p != nullptr) {
    typing |= detail::typed(p->objects);
    detail::uses(p->goal, r);
    if (p->minimize_total_cost) r |= 1u << 8;
  }
  if (typing) r |= 1u << 1;
  static const char* names[] = {":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
                                ":existential-preconditions", ":universal-preconditions", ":conditional-effects",
                                ":action-costs"};
  std::vector<Requirement> out;
  for (unsigned i = 0; i < 9; ++i)
    if (r & (1u << i)) out.push_back(Requirement{names[i], {}});
  return out;
}

/// PDDL text of a domain.
[[nodiscard]] inline std::string to_pddl(const Domain& d) {
  std::string out = "(define (domain " + d.name + ")\n";
  detail::requirements(out, d.requirements);
  if (!d.types.empty()) {
    out += "  (:types ";
    detail::typed(out, d.types);
    out += ")\n";
  }
  if (!d.constants.empty()) {
    out += "  (:constants ";
    detail::typed(out, d.constants);
    out += ")\n";
  }
  out += "  (:predicates";
  for (const auto& p : d.predicates) {
    out += "\n    (" + p.name;
    if (!p.params.empty()) out += ' ';
    detail::typed(out, p.params);
    out += ')';
  }
  out += ")\n";
  if (!d.functions.empty()) {
    out += "  (:functions";
    for (const auto& f : d.functions) {
      out += " (" + f.name;
      if (!f.params.empty()) out += ' ';
      detail::typed(out, f.params);
      out += ") - number";
    }
    out += ")\n";
  }
  for (const auto& a : d.actions) {
    out += "  (:action " + a.name + "\n    :parameters (";
    detail::typed(out, a.params);
    out += ")\n    :precondition ";
    detail::formula(out, a.precondition);
    out += "\n    :effect ";
    detail::effect(out, a.effect);
    out += ")\n";
  }
  out += ")\n";
  return out;
}

/// PDDL text of a problem.
[[nodiscard]] inline std::string to_pddl(const Problem& p) {
  std::string out = "(define (problem " + p.name + ")\n  (:domain " + p.domain_name + ")\n";
  detail::requirements(out, p.requirements);
  if (!p.objects.empty()) {
    out += "  (:objects ";
    detail::typed(out, p.objects);
    out += ")\n";
  }
  out += "  (:init";
  for (const auto& a : p.init) {
    out += "\n    ";
    detail::atom(out, a);
  }
  for (const auto& v : p.init_values) {
    out += "\n    (= ";
    detail::atom(out, v.function);
    out += ' ' + detail::number_to_pddl(v.value) + ')';
  }
  out += ")\n  (:goal ";
  detail::formula(out, p.goal);
  out += ")\n";
  if (p.minimize_total_cost) out += "  (:metric minimize (total-cost))\n";
  out += ")\n";
  return out;
}

}  // namespace plankton::pddl
