// SPDX-License-Identifier: MIT
/// @file pddl/normalize.hpp
/// ADL compilation on the lifted level, the way FF does it (Hoffmann & Nebel 2001, JAIR 14, and
/// FF's preprocessing; also Gazen & Knoblock 1997): `imply` rewritten, negation normal form, quantifiers in
/// conditions expanded over the typed objects (forall -> conjunction, exists -> disjunction), equalities
/// between constants folded, conditions brought into disjunctive normal form; each disjunct of a
/// precondition becomes its own action schema and each disjunct of an effect condition its own conditional
/// effect. Universally quantified effects keep their variables (they are enumerated over the typed objects
/// during grounding, which is the same expansion without materialising unreachable instances).
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include <plankton/pddl/ast.hpp>
#include <plankton/pddl/diagnostics.hpp>

namespace plankton::pddl {

/// The objects of a problem (domain constants first) and which objects belong to which type.
struct ObjectTable {
  std::vector<std::string> names;                                   ///< object id -> name
  std::unordered_map<std::string, std::uint32_t> ids;               ///< name -> object id
  std::unordered_map<std::string, std::vector<std::uint32_t>> members;  ///< type -> sorted object ids

  /// Sorted ids of the objects of any of `types` (empty = all objects).
  [[nodiscard]] std::vector<std::uint32_t> of_types(const std::vector<std::string>& types) const {
    if (types.empty()) return of_type("object");
    std::vector<std::uint32_t> out;
    for (const auto& t : types) {
      const auto& m = of_type(t);
      out.insert(out.end(), m.begin(), m.end());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  /// Sorted ids of the objects of `type` (and its subtypes).
  [[nodiscard]] const std::vector<std::uint32_t>& of_type(const std::string& type) const {
    static const std::vector<std::uint32_t> none;
    auto it = members.find(type);
    return it == members.end() ? none : it->second;
  }
};

/// Build the object table: type hierarchy closure (cycles are `plankton.pddl.cyclic_types`), constants and
/// objects with their (possibly several) declared types.
[[nodiscard]] inline ObjectTable make_object_table(const Domain& d, const Problem& p) {
  std::unordered_map<std::string, std::vector<std::string>> parents;
  std::unordered_map<std::string, SourceLocation> where;
  for (const auto& t : d.types) {
    auto& ps = parents[t.name];
    for (const auto& q : t.types) ps.push_back(q);
    where.emplace(t.name, t.loc);
  }
  // Ancestors of each type (including itself and object), with cycle detection.
  std::unordered_map<std::string, std::vector<std::string>> anc;
  std::function<const std::vector<std::string>&(const std::string&, int)> ancestors =
      [&](const std::string& t, int depth) -> const std::vector<std::string>& {
    auto it = anc.find(t);
    if (it != anc.end()) return it->second;
    if (depth > int(parents.size()) + 1)
      detail::fail("cyclic_types", where.count(t) ? where[t] : d.loc, "type '" + t + "' is its own ancestor");
    std::vector<std::string> out{t, "object"};
    auto pit = parents.find(t);
    if (pit != parents.end())
      for (const auto& q : pit->second) {
        const auto& qa = ancestors(q, depth + 1);
        out.insert(out.end(), qa.begin(), qa.end());
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return anc[t] = std::move(out);
  };
  ObjectTable ot;
  auto add = [&](const TypedName& o) {
    auto [it, fresh] = ot.ids.emplace(o.name, std::uint32_t(ot.names.size()));
    if (fresh) ot.names.push_back(o.name);
    const std::uint32_t id = it->second;
    std::vector<std::string> tys = o.types;
    if (tys.empty()) tys.push_back("object");
    for (const auto& t : tys)
      for (const auto& a : ancestors(t, 0)) ot.members[a].push_back(id);
  };
  for (const auto& c : d.constants) add(c);
  for (const auto& o : p.objects) add(o);
  for (auto& [t, m] : ot.members) {
    std::sort(m.begin(), m.end());
    m.erase(std::unique(m.begin(), m.end()), m.end());
  }
  for (const auto& t : d.types) ancestors(t.name, 0);  // detect cycles even for unused types
  return ot;
}

/// Lifted term: a variable of the schema or an object.
struct LTerm {
  bool is_var = false;     ///< variable (index into the schema's variables) or object id
  std::uint32_t id = 0;    ///< variable index or object id
  /// Equality.
  friend bool operator==(const LTerm& a, const LTerm& b) noexcept { return a.is_var == b.is_var && a.id == b.id; }
  /// Order (for canonical conditions).
  friend bool operator<(const LTerm& a, const LTerm& b) noexcept {
    return a.is_var != b.is_var ? a.is_var < b.is_var : a.id < b.id;
  }
};

/// Predicate id used for equality atoms.
inline constexpr std::uint32_t equality_predicate = 0xffffffffu;

/// Lifted atom `pred(args)`; `pred == equality_predicate` for `=`.
struct LAtom {
  std::uint32_t pred = 0;     ///< index into `NormalTask::predicates`
  std::vector<LTerm> args;    ///< arguments
  /// Equality.
  friend bool operator==(const LAtom& a, const LAtom& b) noexcept { return a.pred == b.pred && a.args == b.args; }
  /// Order.
  friend bool operator<(const LAtom& a, const LAtom& b) noexcept {
    return a.pred != b.pred ? a.pred < b.pred : a.args < b.args;
  }
};

/// Lifted literal.
struct LLiteral {
  LAtom atom;            ///< the atom
  bool negated = false;  ///< `(not atom)`
  /// Equality.
  friend bool operator==(const LLiteral& a, const LLiteral& b) noexcept {
    return a.negated == b.negated && a.atom == b.atom;
  }
  /// Order.
  friend bool operator<(const LLiteral& a, const LLiteral& b) noexcept {
    return a.atom == b.atom ? a.negated < b.negated : a.atom < b.atom;
  }
};

/// A lifted (conditional, possibly universally quantified) effect: for every binding of `vars` satisfying
/// `condition` (a conjunction), add `add` and delete `del`.
struct LEffect {
  std::vector<std::uint32_t> vars;    ///< the schema variables this effect quantifies
  std::vector<LLiteral> condition;    ///< conjunction (sorted, unique)
  std::vector<LAtom> add;             ///< add effects
  std::vector<LAtom> del;             ///< delete effects
};

/// A normalised action schema: a conjunctive precondition (one DNF disjunct of the original).
struct LAction {
  std::string name;                                ///< PDDL action name
  std::uint32_t num_params = 0;                    ///< variables [0, num_params) are the action's parameters
  std::vector<std::vector<std::uint32_t>> domains; ///< per variable: sorted object ids allowed by its type
  std::vector<std::string> var_names;              ///< per variable: its PDDL name (for messages)
  std::vector<LLiteral> pre;                       ///< conjunction (sorted, unique)
  std::vector<LEffect> effects;                    ///< effects (unconditional ones have no vars/condition)
  double cost_constant = 0.0;                      ///< constant part of the cost
  std::vector<std::pair<std::uint32_t, std::vector<LTerm>>> cost_terms;  ///< static function terms summed in
  SourceLocation loc;                              ///< the action in the domain file
};

/// The ADL-free lifted task.
struct NormalTask {
  std::string domain_name, problem_name;             ///< names
  ObjectTable objects;                               ///< objects and types
  std::vector<std::string> predicates;               ///< predicate id -> name
  std::vector<std::uint32_t> arity;                  ///< predicate id -> arity
  std::vector<bool> fluent;                          ///< predicate id -> appears in some effect
  std::vector<std::string> functions;                ///< function id -> name
  std::vector<LAction> actions;                      ///< one per precondition disjunct
  std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>> init;  ///< ground initial atoms
  std::map<std::pair<std::uint32_t, std::vector<std::uint32_t>>, double> function_values;  ///< static costs
  std::vector<std::vector<LLiteral>> goal;           ///< DNF of the goal (ground literals)
  bool has_costs = false;                            ///< :action-costs in use
  std::size_t schemas = 0;                           ///< number of PDDL actions
};

/// Upper bound on the number of disjuncts/expanded nodes of one condition (`plankton.pddl.too_large`).
inline constexpr std::size_t max_dnf_size = 200000;

namespace detail {

/// Negation-normal-form condition with constants folded.
struct NF {
  enum Kind : unsigned char { lit, conj, disj, top, bottom } kind = top;  ///< node kind
  LLiteral literal;       ///< kind == lit
  std::vector<NF> ch;     ///< operands
};

/// Compiles AST conditions/effects of one schema into lifted literals.
struct Compiler {
  const NormalTask& nt;
  std::unordered_map<std::string, std::uint32_t> pred_ids, fun_ids;
  std::size_t budget = 0;  ///< expanded nodes so far (blow-up guard)

  explicit Compiler(const NormalTask& t) : nt(t) {
    for (std::uint32_t i = 0; i < t.predicates.size(); ++i) pred_ids.emplace(t.predicates[i], i);
    for (std::uint32_t i = 0; i < t.functions.size(); ++i) fun_ids.emplace(t.functions[i], i);
  }

  using Env = std::vector<std::pair<std::string, LTerm>>;  ///< variable name -> term (innermost last)

  static LTerm lookup(const Env& env, const std::string& n) {
    for (auto it = env.rbegin(); it != env.rend(); ++it)
      if (it->first == n) return it->second;
    return LTerm{};  // unreachable: the parser checked scopes
  }

  LTerm term(const Term& t, const Env& env) const {
    if (t.is_variable()) return lookup(env, t.name);
    return LTerm{false, nt.objects.ids.at(t.name)};
  }

  LAtom atom(const AtomicFormula& a, const Env& env) const {
    LAtom out;
    out.pred = a.predicate == "=" ? equality_predicate : pred_ids.at(a.predicate);
    for (const auto& t : a.args) out.args.push_back(term(t, env));
    return out;
  }

  void tick(const SourceLocation& loc) {
    if (++budget > max_dnf_size)
      fail("too_large", loc, "condition expands to more than " + std::to_string(max_dnf_size) + " nodes");
  }

  static NF make(NF::Kind k) {
    NF n;
    n.kind = k;
    return n;
  }

  /// Add `c` to a conjunction/disjunction node, folding constants.
  static void push(NF& into, NF c) {
    const bool is_and = into.kind == NF::conj;
    if (c.kind == (is_and ? NF::top : NF::bottom)) return;
    if (into.kind == NF::top || into.kind == NF::bottom) return;  // already decided
    if (c.kind == (is_and ? NF::bottom : NF::top)) {
      into = make(c.kind);
      return;
    }
    if (c.kind == into.kind) {
      for (auto& x : c.ch) into.ch.push_back(std::move(x));
    } else {
      into.ch.push_back(std::move(c));
    }
  }
  static NF finish(NF n) {
    if (n.kind == NF::conj && n.ch.empty()) return make(NF::top);
    if (n.kind == NF::disj && n.ch.empty()) return make(NF::bottom);
    if ((n.kind == NF::conj || n.kind == NF::disj) && n.ch.size() == 1) return std::move(n.ch[0]);
    return n;
  }

  /// NNF of `f` (negated if `neg`), quantifiers expanded over typed objects.
  NF nnf(const Formula& f, Env& env, bool neg) {
    tick(f.loc);
    switch (f.kind) {
      case FormulaKind::atom: {
        LAtom a = atom(f.atom, env);
        if (a.pred == equality_predicate && !a.args[0].is_var && !a.args[1].is_var)
          return make(((a.args[0] == a.args[1]) != neg) ? NF::top : NF::bottom);
        if (a.pred == equality_predicate && a.args[0] == a.args[1]) return make(neg ? NF::bottom : NF::top);
        NF n = make(NF::lit);
        n.literal = LLiteral{std::move(a), neg};
        return n;
      }
      case FormulaKind::neg: return nnf(f.children[0], env, !neg);
      case FormulaKind::conj:
      case FormulaKind::disj: {
        NF n = make(((f.kind == FormulaKind::conj) != neg) ? NF::conj : NF::disj);
        for (const auto& c : f.children) push(n, nnf(c, env, neg));
        return finish(std::move(n));
      }
      case FormulaKind::imply: {  // A -> B  ==  (not A) or B
        NF n = make(neg ? NF::conj : NF::disj);
        push(n, nnf(f.children[0], env, !neg));
        push(n, nnf(f.children[1], env, neg));
        return finish(std::move(n));
      }
      case FormulaKind::exists:
      case FormulaKind::forall: {
        const bool universal = (f.kind == FormulaKind::forall) != neg;
        NF n = make(universal ? NF::conj : NF::disj);
        std::vector<std::vector<std::uint32_t>> doms;
        for (const auto& v : f.vars) doms.push_back(nt.objects.of_types(v.types));
        const auto mark = env.size();
        for (const auto& v : f.vars) env.emplace_back(v.name, LTerm{});
        std::function<void(std::size_t)> rec = [&](std::size_t i) {
          if (n.kind != NF::conj && n.kind != NF::disj) return;
          if (i == doms.size()) {
            push(n, nnf(f.children[0], env, neg));
            return;
          }
          for (std::uint32_t o : doms[i]) {
            env[mark + i].second = LTerm{false, o};
            rec(i + 1);
          }
        };
        rec(0);
        env.resize(mark);
        return finish(std::move(n));
      }
    }
    return make(NF::top);
  }

  /// DNF of an NNF: list of conjunctions (sorted, unique, contradiction-free).
  std::vector<std::vector<LLiteral>> dnf(const NF& n, const SourceLocation& loc) {
    std::vector<std::vector<LLiteral>> out;
    switch (n.kind) {
      case NF::top: out.emplace_back(); break;
      case NF::bottom: break;
      case NF::lit: out.push_back({n.literal}); break;
      case NF::disj:
        for (const auto& c : n.ch) {
          auto d = dnf(c, loc);
          for (auto& x : d) out.push_back(std::move(x));
          if (out.size() > max_dnf_size) fail("too_large", loc, "disjunctive normal form too large");
        }
        break;
      case NF::conj: {
        out.emplace_back();
        for (const auto& c : n.ch) {
          auto d = dnf(c, loc);
          std::vector<std::vector<LLiteral>> next;
          if (out.size() * d.size() > max_dnf_size) fail("too_large", loc, "disjunctive normal form too large");
          for (const auto& a : out)
            for (const auto& b : d) {
              auto m = a;
              m.insert(m.end(), b.begin(), b.end());
              next.push_back(std::move(m));
            }
          out = std::move(next);
        }
        break;
      }
    }
    std::vector<std::vector<LLiteral>> kept;
    for (auto& c : out) {
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
      bool contradiction = false;
      for (std::size_t i = 1; i < c.size(); ++i)
        if (c[i].atom == c[i - 1].atom) contradiction = true;  // same atom, both signs (sorted adjacent)
      if (!contradiction) kept.push_back(std::move(c));
    }
    std::sort(kept.begin(), kept.end());
    kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
    return kept;
  }

  /// One primitive effect under its quantified variables and accumulated conditions.
  struct Unit {
    std::vector<std::uint32_t> vars;
    std::vector<const Formula*> conds;
    std::vector<Env> cond_envs;
    bool add = true;
    LAtom atom;
  };

  /// Flatten an effect tree into units; new forall variables get fresh schema variable ids.
  void flatten(const Effect& e, Env& env, std::vector<std::uint32_t>& vars, std::vector<const Formula*>& conds,
               std::vector<Env>& cond_envs, LAction& act, std::vector<Unit>& out) {
    tick(e.loc);
    switch (e.kind) {
      case EffectKind::conj:
        for (const auto& c : e.children) flatten(c, env, vars, conds, cond_envs, act, out);
        break;
      case EffectKind::add:
      case EffectKind::del: out.push_back(Unit{vars, conds, cond_envs, e.kind == EffectKind::add, atom(e.atom, env)}); break;
      case EffectKind::forall: {
        const auto mark = env.size();
        const auto vmark = vars.size();
        for (const auto& v : e.vars) {
          const auto id = std::uint32_t(act.domains.size());
          act.domains.push_back(nt.objects.of_types(v.types));
          act.var_names.push_back(v.name);
          env.emplace_back(v.name, LTerm{true, id});
          vars.push_back(id);
        }
        flatten(e.children[0], env, vars, conds, cond_envs, act, out);
        env.resize(mark);
        vars.resize(vmark);
        break;
      }
      case EffectKind::when:
        conds.push_back(&e.condition);
        cond_envs.push_back(env);
        flatten(e.children[0], env, vars, conds, cond_envs, act, out);
        conds.pop_back();
        cond_envs.pop_back();
        break;
      case EffectKind::increase:
        if (!conds.empty() || !vars.empty())
          unsupported("conditional_cost", e.loc, "(increase (total-cost) ...) inside 'when' or 'forall' is not supported");
        if (e.amount.is_constant) {
          act.cost_constant += e.amount.value;
        } else {
          std::vector<LTerm> args;
          for (const auto& t : e.amount.function.args) args.push_back(term(t, env));
          act.cost_terms.emplace_back(fun_ids.at(e.amount.function.predicate), std::move(args));
        }
        break;
    }
  }
};

}  // namespace detail

/// True if the effect contains `(increase (total-cost) ...)`.
[[nodiscard]] inline bool has_increase(const Effect& e) noexcept {
  if (e.kind == EffectKind::increase) return true;
  for (const auto& c : e.children)
    if (has_increase(c)) return true;
  return false;
}

/// Compile a checked domain + problem into the ADL-free lifted task (see the file comment).
[[nodiscard]] inline NormalTask normalize(const Domain& d, const Problem& p) {
  NormalTask nt;
  nt.domain_name = d.name;
  nt.problem_name = p.name;
  nt.objects = make_object_table(d, p);
  for (const auto& pd : d.predicates) {
    nt.predicates.push_back(pd.name);
    nt.arity.push_back(std::uint32_t(pd.params.size()));
  }
  for (const auto& f : d.functions) nt.functions.push_back(f.name);
  // Costs are used when the problem minimises total-cost or some action increases it; otherwise every action
  // costs 1 (also when :action-costs is declared but unused).
  nt.has_costs = p.minimize_total_cost;
  detail::Compiler cc(nt);
  for (const auto& a : d.actions) {
    ++nt.schemas;
    LAction base;
    base.name = a.name;
    base.loc = a.loc;
    base.num_params = std::uint32_t(a.params.size());
    detail::Compiler::Env env;
    for (std::uint32_t i = 0; i < a.params.size(); ++i) {
      base.domains.push_back(nt.objects.of_types(a.params[i].types));
      base.var_names.push_back(a.params[i].name);
      env.emplace_back(a.params[i].name, LTerm{true, i});
    }
    // Effects first (they may add variables), then the precondition DNF.
    std::vector<detail::Compiler::Unit> units;
    std::vector<std::uint32_t> vars;
    std::vector<const Formula*> conds;
    std::vector<detail::Compiler::Env> cond_envs;
    cc.budget = 0;
    cc.flatten(a.effect, env, vars, conds, cond_envs, base, units);
    if (has_increase(a.effect)) nt.has_costs = true;
    // Group units by (vars, condition disjunct).
    std::map<std::pair<std::vector<std::uint32_t>, std::vector<LLiteral>>, std::size_t> group;
    for (auto& u : units) {
      detail::NF c = detail::Compiler::make(detail::NF::conj);
      for (std::size_t k = 0; k < u.conds.size(); ++k) detail::Compiler::push(c, cc.nnf(*u.conds[k], u.cond_envs[k], false));
      c = detail::Compiler::finish(std::move(c));
      for (auto& conj : cc.dnf(c, a.loc)) {
        auto key = std::make_pair(u.vars, conj);
        auto [it, fresh] = group.emplace(key, base.effects.size());
        if (fresh) base.effects.push_back(LEffect{u.vars, conj, {}, {}});
        (u.add ? base.effects[it->second].add : base.effects[it->second].del).push_back(u.atom);
      }
    }
    cc.budget = 0;
    detail::NF pre = cc.nnf(a.precondition, env, false);
    for (auto& conj : cc.dnf(pre, a.precondition.loc.line ? a.precondition.loc : a.loc)) {
      LAction act = base;
      act.pre = std::move(conj);
      nt.actions.push_back(std::move(act));
    }
  }
  nt.fluent.assign(nt.predicates.size(), false);
  for (const auto& a : nt.actions)
    for (const auto& e : a.effects) {
      for (const auto& x : e.add) nt.fluent[x.pred] = true;
      for (const auto& x : e.del) nt.fluent[x.pred] = true;
    }
  for (const auto& a : p.init) {
    std::vector<std::uint32_t> args;
    for (const auto& t : a.args) args.push_back(nt.objects.ids.at(t.name));
    nt.init.emplace_back(cc.pred_ids.at(a.predicate), std::move(args));
  }
  for (const auto& fv : p.init_values) {
    if (fv.function.predicate == "total-cost") continue;
    std::vector<std::uint32_t> args;
    for (const auto& t : fv.function.args) args.push_back(nt.objects.ids.at(t.name));
    if (fv.value < 0) detail::fail("bad_cost", fv.loc, "cost function values must be non-negative");
    nt.function_values[{cc.fun_ids.at(fv.function.predicate), std::move(args)}] = fv.value;
  }
  detail::Compiler::Env genv;
  cc.budget = 0;
  nt.goal = cc.dnf(cc.nnf(p.goal, genv, false), p.goal.loc.line ? p.goal.loc : p.loc);
  return nt;
}

}  // namespace plankton::pddl
