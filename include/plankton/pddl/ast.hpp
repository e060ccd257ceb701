// SPDX-License-Identifier: MIT
/// @file pddl/ast.hpp
/// The lifted PDDL abstract syntax tree: plain structs, easy to build in code and to print (`writer.hpp`).
///
/// Every node carries the `SourceLocation` of its first token (default-constructed for nodes built in code).
/// Names are lower-case; variables keep their `?`. Conjunction/disjunction with no operands mean true/false.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <plankton/core/error.hpp>

namespace plankton::pddl {

/// A declared name with its type(s): several types mean `(either t1 t2 ...)`, none means `object`.
struct TypedName {
  std::string name;                ///< object/constant/type/variable name (variables include '?')
  std::vector<std::string> types;  ///< declared type(s); empty = `object`
  SourceLocation loc;              ///< where the name appears
};

/// An argument of an atom: a variable (`?x`) or an object/constant name.
struct Term {
  std::string name;    ///< `?x` or `block-a`
  SourceLocation loc;  ///< where the term appears
  /// True for variables (`?x`).
  [[nodiscard]] bool is_variable() const noexcept { return !name.empty() && name[0] == '?'; }
};

/// A predicate applied to terms; the predicate `=` is equality.
struct AtomicFormula {
  std::string predicate;   ///< predicate name (or "=")
  std::vector<Term> args;  ///< arguments
  SourceLocation loc;      ///< the '(' of the atom
};

/// Kind of a goal/precondition formula node.
enum class FormulaKind : unsigned char {
  atom,    ///< an atomic formula
  conj,    ///< `(and ...)`; no children = true
  disj,    ///< `(or ...)`; no children = false
  neg,     ///< `(not F)`
  imply,   ///< `(imply A B)`
  exists,  ///< `(exists (vars) F)`
  forall,  ///< `(forall (vars) F)`
};

/// A goal description (precondition, goal, effect condition).
struct Formula {
  FormulaKind kind = FormulaKind::conj;  ///< node kind (default: empty conjunction = true)
  AtomicFormula atom;                    ///< kind == atom
  std::vector<Formula> children;         ///< operands (neg: 1, imply: 2, quantifiers: 1 body)
  std::vector<TypedName> vars;           ///< quantified variables
  SourceLocation loc;                    ///< the '(' of the node

  /// `(pred args...)`; names starting with '?' are variables.
  [[nodiscard]] static Formula make_atom(std::string pred, const std::vector<std::string>& args) {
    Formula f;
    f.kind = FormulaKind::atom;
    f.atom.predicate = std::move(pred);
    for (const auto& a : args) f.atom.args.push_back(Term{a, {}});
    return f;
  }
  /// `(and fs...)`.
  [[nodiscard]] static Formula make_and(std::vector<Formula> fs) { return make(FormulaKind::conj, std::move(fs)); }
  /// `(or fs...)`.
  [[nodiscard]] static Formula make_or(std::vector<Formula> fs) { return make(FormulaKind::disj, std::move(fs)); }
  /// `(not f)`.
  [[nodiscard]] static Formula make_not(Formula f) { return make(FormulaKind::neg, {std::move(f)}); }
  /// `(imply a b)`.
  [[nodiscard]] static Formula make_imply(Formula a, Formula b) {
    return make(FormulaKind::imply, {std::move(a), std::move(b)});
  }
  /// `(exists (vars) body)` or `(forall (vars) body)` (`universal` selects forall).
  [[nodiscard]] static Formula make_quantified(bool universal, std::vector<TypedName> vars, Formula body) {
    Formula f = make(universal ? FormulaKind::forall : FormulaKind::exists, {std::move(body)});
    f.vars = std::move(vars);
    return f;
  }
  /// Node of `kind` with `children`.
  [[nodiscard]] static Formula make(FormulaKind kind, std::vector<Formula> children) {
    Formula f;
    f.kind = kind;
    f.children = std::move(children);
    return f;
  }
};

/// The amount of `(increase (total-cost) X)`: a number or a static function term `(f args)`.
struct CostExpr {
  bool is_constant = true;  ///< true: `value`; false: `function`
  double value = 0.0;       ///< constant amount
  AtomicFormula function;   ///< `(road-length ?a ?b)` (predicate = function name)
  SourceLocation loc;       ///< where the amount appears
};

/// Kind of an effect node.
enum class EffectKind : unsigned char {
  add,       ///< positive literal
  del,       ///< `(not atom)`
  conj,      ///< `(and ...)`
  forall,    ///< `(forall (vars) E)`
  when,      ///< `(when C E)`
  increase,  ///< `(increase (total-cost) X)`
};

/// An action effect.
struct Effect {
  EffectKind kind = EffectKind::conj;  ///< node kind (default: empty conjunction = no effect)
  AtomicFormula atom;                  ///< add/del
  std::vector<Effect> children;        ///< conj: operands; forall/when: 1 body
  std::vector<TypedName> vars;         ///< forall variables
  Formula condition;                   ///< when: the condition
  CostExpr amount;                     ///< increase: the amount
  SourceLocation loc;                  ///< the '(' of the node

  /// Add effect `(pred args...)`.
  [[nodiscard]] static Effect make_add(std::string pred, const std::vector<std::string>& args) {
    Effect e;
    e.kind = EffectKind::add;
    e.atom = Formula::make_atom(std::move(pred), args).atom;
    return e;
  }
  /// Delete effect `(not (pred args...))`.
  [[nodiscard]] static Effect make_del(std::string pred, const std::vector<std::string>& args) {
    Effect e = make_add(std::move(pred), args);
    e.kind = EffectKind::del;
    return e;
  }
  /// `(and es...)`.
  [[nodiscard]] static Effect make_and(std::vector<Effect> es) {
    Effect e;
    e.children = std::move(es);
    return e;
  }
  /// `(when cond body)`.
  [[nodiscard]] static Effect make_when(Formula cond, Effect body) {
    Effect e;
    e.kind = EffectKind::when;
    e.condition = std::move(cond);
    e.children.push_back(std::move(body));
    return e;
  }
  /// `(forall (vars) body)`.
  [[nodiscard]] static Effect make_forall(std::vector<TypedName> vars, Effect body) {
    Effect e;
    e.kind = EffectKind::forall;
    e.vars = std::move(vars);
    e.children.push_back(std::move(body));
    return e;
  }
  /// `(increase (total-cost) value)`.
  [[nodiscard]] static Effect make_cost(double value) {
    Effect e;
    e.kind = EffectKind::increase;
    e.amount.value = value;
    return e;
  }
};

/// A requirement flag as written (`:strips`).
struct Requirement {
  std::string name;    ///< with the leading ':'
  SourceLocation loc;  ///< where it appears
};

/// `(pred ?x - t ...)` in `:predicates`.
struct PredicateDecl {
  std::string name;               ///< predicate name
  std::vector<TypedName> params;  ///< typed parameters
  SourceLocation loc;             ///< the '(' of the declaration
};

/// `(f ?x - t ...)` in `:functions` (only `total-cost` and static cost functions are supported).
struct FunctionDecl {
  std::string name;               ///< function name
  std::vector<TypedName> params;  ///< typed parameters
  SourceLocation loc;             ///< the '(' of the declaration
};

/// `(:action ...)`.
struct ActionDecl {
  std::string name;               ///< action name
  std::vector<TypedName> params;  ///< `:parameters`
  Formula precondition;           ///< `:precondition` (empty conjunction if absent)
  Effect effect;                  ///< `:effect` (empty conjunction if absent)
  SourceLocation loc;             ///< the '(' of the action
};

/// A PDDL domain.
struct Domain {
  std::string name;                        ///< `(domain NAME)`
  std::vector<Requirement> requirements;   ///< `:requirements`
  std::vector<TypedName> types;            ///< `:types`: each type with its parent(s); empty = object
  std::vector<TypedName> constants;        ///< `:constants`
  std::vector<PredicateDecl> predicates;   ///< `:predicates`
  std::vector<FunctionDecl> functions;     ///< `:functions`
  std::vector<ActionDecl> actions;         ///< actions in file order
  SourceLocation loc;                      ///< the '(' of `define`
  std::string file;                        ///< file name given to the parser

  /// Predicate declaration by name, or nullptr.
  [[nodiscard]] const PredicateDecl* find_predicate(const std::string& n) const noexcept {
    for (const auto& p : predicates)
      if (p.name == n) return &p;
    return nullptr;
  }
  /// Function declaration by name, or nullptr.
  [[nodiscard]] const FunctionDecl* find_function(const std::string& n) const noexcept {
    for (const auto& f : functions)
      if (f.name == n) return &f;
    return nullptr;
  }
  /// True if the requirement (with ':') is declared.
  [[nodiscard]] bool has_requirement(const std::string& r) const noexcept {
    for (const auto& q : requirements)
      if (q.name == r) return true;
    return false;
  }
};

/// `(= (f objs...) value)` in `:init`.
struct FunctionValue {
  AtomicFormula function;  ///< the function term (ground)
  double value = 0.0;      ///< its value
  SourceLocation loc;      ///< the '(' of the `=`
};

/// A PDDL problem.
struct Problem {
  std::string name;                      ///< `(problem NAME)`
  std::string domain_name;               ///< `(:domain NAME)`
  SourceLocation domain_loc;             ///< where the domain name appears
  std::vector<Requirement> requirements; ///< `:requirements` (rare in problems)
  std::vector<TypedName> objects;        ///< `:objects` (plus objects inferred when tolerated)
  std::vector<AtomicFormula> init;       ///< ground atoms true initially
  std::vector<FunctionValue> init_values;///< function values (`total-cost`, static cost functions)
  Formula goal;                          ///< `:goal`
  bool minimize_total_cost = false;      ///< `(:metric minimize (total-cost))`
  SourceLocation loc;                    ///< the '(' of `define`
  std::string file;                      ///< file name given to the parser
};

}  // namespace plankton::pddl
