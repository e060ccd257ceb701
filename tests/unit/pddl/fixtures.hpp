// SPDX-License-Identifier: MIT
/// @file tests/unit/pddl/fixtures.hpp
/// Small PDDL texts and helpers shared by the pddl tests.
#pragma once

#include <plankton/pddl.hpp>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace plankton::test::pddl {

/// Typed blocksworld (4 operators).
inline const std::string blocks_domain = R"((define (domain blocks)
  (:requirements :strips :typing)
  (:types block)
  (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block) (handempty) (holding ?x - block))
  (:action pick-up
    :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down
    :parameters (?x - block)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack
    :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack
    :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
)";

/// Three blocks, all on the table; goal a on b on c.
inline const std::string blocks_problem = R"((define (problem three)
  (:domain blocks)
  (:objects a b c - block)
  (:init (ontable a) (ontable b) (ontable c) (clear a) (clear b) (clear c) (handempty))
  (:goal (and (on a b) (on b c))))
)";

/// 1-based line and column of the `nth` (0-based) occurrence of `needle` in `text`.
/// `offset` characters after its start.
inline std::pair<int, int> loc_of(const std::string& text, const std::string& needle, int nth = 0, int offset = 0) {
  std::size_t pos = text.find(needle);
  for (int i = 0; i < nth && pos != std::string::npos; ++i) pos = text.find(needle, pos + 1);
  if (pos == std::string::npos) return {-1, -1};
  pos += std::size_t(offset);
  int line = 1, col = 1;
  for (std::size_t i = 0; i < pos; ++i) {
    if (text[i] == '\n') ++line, col = 1;
    else ++col;
  }
  return {line, col};
}

/// Replace the first occurrence of `from` in `s` by `to` (the test fails loudly if absent: returns "").
inline std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos) return "";
  s.replace(pos, from.size(), to);
  return s;
}

/// A canonical, id-independent text of a grounded task (sorted), for comparing two groundings.
inline std::vector<std::string> canonical(const symbolic::Task& t) {
  std::vector<std::string> out;
  auto names = [&](std::vector<symbolic::AtomId> ids) {
    std::vector<std::string> n;
    for (auto a : ids) n.push_back(t.atom_name(a));
    std::sort(n.begin(), n.end());
    std::string s;
    for (auto& x : n) s += x;
    return s;
  };
  for (std::size_t i = 0; i < t.atoms.size(); ++i) out.push_back("atom " + t.atom_name(symbolic::AtomId(i)));
  for (std::size_t i = 0; i < t.actions.size(); ++i) {
    const auto& a = t.actions[i];
    std::string s = "action " + t.action_name(symbolic::ActionId(i)) + " pre+" + names(a.pre.pos) + " pre-" +
                    names(a.pre.neg) + " add" + names(a.add) + " del" + names(a.del) + " cost" + std::to_string(a.cost);
    std::vector<std::string> ce;
    for (const auto& e : a.cond)
      ce.push_back(" when+" + names(e.condition.pos) + " when-" + names(e.condition.neg) + " add" + names(e.add) +
                   " del" + names(e.del));
    std::sort(ce.begin(), ce.end());
    for (auto& x : ce) s += x;
    out.push_back(s);
  }
  out.push_back("init " + names(t.init.atoms()));
  out.push_back("goal+" + names(t.goal.pos) + " goal-" + names(t.goal.neg));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace plankton::test::pddl
