// SPDX-License-Identifier: MIT
/// @file tests/unit/symbolic/builders.hpp
/// Grounded tasks built directly in C++ (no PDDL): blocksworld (4 operators), gripper, random STRIPS/ADL tasks.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <plankton/core/random.hpp>
#include <plankton/symbolic/task.hpp>

namespace plankton::test {

/// Helper that interns atoms by name.
struct TaskBuilder {
  symbolic::Task task;
  std::map<std::string, symbolic::AtomId> ids;
  symbolic::AtomId atom(const std::string& pred, std::vector<std::string> args = {}) {
    std::string key = pred;
    for (auto& a : args) key += " " + a;
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    const auto id = static_cast<symbolic::AtomId>(task.atoms.size());
    task.atoms.push_back({pred, std::move(args)});
    ids.emplace(key, id);
    return id;
  }
  symbolic::Action& action(const std::string& name, std::vector<std::string> args) {
    task.actions.push_back({});
    task.actions.back().name = name;
    task.actions.back().args = std::move(args);
    return task.actions.back();
  }
  symbolic::Task finish(const std::vector<symbolic::AtomId>& init) {
    task.init = symbolic::State(task.atoms.size());
    for (auto a : init) task.init.set(a);
    task.finalize();
    return std::move(task);
  }
};

/// Blocksworld with 4 operators; `init`/`goal` are towers bottom-to-top of block indices (goal may omit blocks).
inline symbolic::Task blocksworld(int n, const std::vector<std::vector<int>>& init,
                                  const std::vector<std::vector<int>>& goal) {
  TaskBuilder b;
  auto name = [](int i) { return "b" + std::to_string(i); };
  const auto he = b.atom("handempty");
  for (int x = 0; x < n; ++x) {
    b.atom("clear", {name(x)});
    b.atom("ontable", {name(x)});
    b.atom("holding", {name(x)});
  }
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      if (x != y) b.atom("on", {name(x), name(y)});
  for (int x = 0; x < n; ++x) {
    const auto cx = b.atom("clear", {name(x)}), tx = b.atom("ontable", {name(x)}), hx = b.atom("holding", {name(x)});
    auto& pu = b.action("pick-up", {name(x)});
    pu.pre.pos = {cx, tx, he};
    pu.add = {hx};
    pu.del = {cx, tx, he};
    auto& pd = b.action("put-down", {name(x)});
    pd.pre.pos = {hx};
    pd.add = {cx, tx, he};
    pd.del = {hx};
    for (int y = 0; y < n; ++y) {
      if (x == y) continue;
      const auto cy = b.atom("clear", {name(y)}), on = b.atom("on", {name(x), name(y)});
      auto& st = b.action("stack", {name(x), name(y)});
      st.pre.pos = {hx, cy};
      st.add = {on, cx, he};
      st.del = {hx, cy};
      auto& us = b.action("unstack", {name(x), name(y)});
      us.pre.pos = {on, cx, he};
      us.add = {hx, cy};
      us.del = {on, cx, he};
    }
  }
  std::vector<symbolic::AtomId> s0{he};
  for (const auto& t : init)
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (k == 0) s0.push_back(b.atom("ontable", {name(t[k])}));
      else s0.push_back(b.atom("on", {name(t[k]), name(t[k - 1])}));
      if (k + 1 == t.size()) s0.push_back(b.atom("clear", {name(t[k])}));
    }
  for (const auto& t : goal)
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (k == 0) b.task.goal.pos.push_back(b.atom("ontable", {name(t[k])}));
      else b.task.goal.pos.push_back(b.atom("on", {name(t[k]), name(t[k - 1])}));
    }
  b.task.domain_name = "blocksworld";
  b.task.problem_name = "bw-" + std::to_string(n);
  return b.finish(s0);
}

/// Random towers of blocks 0..n-1 (deterministic from the seed).
inline std::vector<std::vector<int>> random_towers(int n, Rng& rng) {
  std::vector<int> perm(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) perm[static_cast<std::size_t>(i)] = i;
  for (int i = n - 1; i > 0; --i) std::swap(perm[static_cast<std::size_t>(i)], perm[rng.below(static_cast<std::uint64_t>(i) + 1)]);
  std::vector<std::vector<int>> towers;
  for (int x : perm) {
    if (towers.empty() || rng.bernoulli(0.3)) towers.emplace_back();
    towers.back().push_back(x);
  }
  return towers;
}

/// Gripper with `n` balls in room a, goal all in room b (two grippers).
inline symbolic::Task gripper(int n) {
  TaskBuilder b;
  const std::vector<std::string> rooms{"rooma", "roomb"}, grips{"left", "right"};
  std::vector<symbolic::AtomId> s0;
  for (const auto& r : rooms) b.atom("at-robby", {r});
  for (int i = 0; i < n; ++i) {
    const std::string ball = "ball" + std::to_string(i + 1);
    for (const auto& r : rooms) b.atom("at", {ball, r});
    for (const auto& g : grips) b.atom("carry", {ball, g});
  }
  for (const auto& g : grips) b.atom("free", {g});
  for (const auto& f : rooms)
    for (const auto& t : rooms) {
      if (f == t) continue;
      auto& m = b.action("move", {f, t});
      m.pre.pos = {b.atom("at-robby", {f})};
      m.add = {b.atom("at-robby", {t})};
      m.del = {b.atom("at-robby", {f})};
    }
  for (int i = 0; i < n; ++i) {
    const std::string ball = "ball" + std::to_string(i + 1);
    for (const auto& r : rooms)
      for (const auto& g : grips) {
        auto& p = b.action("pick", {ball, r, g});
        p.pre.pos = {b.atom("at", {ball, r}), b.atom("at-robby", {r}), b.atom("free", {g})};
        p.add = {b.atom("carry", {ball, g})};
        p.del = {b.atom("at", {ball, r}), b.atom("free", {g})};
        auto& d = b.action("drop", {ball, r, g});
        d.pre.pos = {b.atom("carry", {ball, g}), b.atom("at-robby", {r})};
        d.add = {b.atom("at", {ball, r}), b.atom("free", {g})};
        d.del = {b.atom("carry", {ball, g})};
      }
    s0.push_back(b.atom("at", {ball, "rooma"}));
    b.task.goal.pos.push_back(b.atom("at", {ball, "roomb"}));
  }
  s0.push_back(b.atom("at-robby", {"rooma"}));
  s0.push_back(b.atom("free", {"left"}));
  s0.push_back(b.atom("free", {"right"}));
  b.task.domain_name = "gripper";
  b.task.problem_name = "gripper-" + std::to_string(n);
  return b.finish(s0);
}

/// Random task over `atoms` atoms and `actions` actions with positive/negative preconditions and
/// (optionally) conditional effects; for property tests.
inline symbolic::Task random_task(Rng& rng, int atoms, int actions, bool conditional) {
  TaskBuilder b;
  for (int i = 0; i < atoms; ++i) b.atom("p" + std::to_string(i));
  auto pick = [&](int k) {
    std::vector<symbolic::AtomId> v;
    for (int i = 0; i < k; ++i) v.push_back(static_cast<symbolic::AtomId>(rng.below(static_cast<std::uint64_t>(atoms))));
    return v;
  };
  for (int a = 0; a < actions; ++a) {
    auto& act = b.action("a" + std::to_string(a), {});
    act.pre.pos = pick(static_cast<int>(rng.below(4)));
    act.pre.neg = pick(static_cast<int>(rng.below(2)));
    act.add = pick(1 + static_cast<int>(rng.below(2)));
    act.del = pick(static_cast<int>(rng.below(3)));
    act.cost = static_cast<double>(1 + rng.below(3));
    if (conditional && rng.bernoulli(0.4)) {
      symbolic::ConditionalEffect e;
      e.condition.pos = pick(1);
      if (rng.bernoulli(0.5)) e.condition.neg = pick(1);
      e.add = pick(1);
      e.del = pick(static_cast<int>(rng.below(2)));
      act.cond.push_back(e);
    }
  }
  std::vector<symbolic::AtomId> s0;
  for (int i = 0; i < atoms; ++i)
    if (rng.bernoulli(0.3)) s0.push_back(static_cast<symbolic::AtomId>(i));
  b.task.goal.pos = pick(2);
  b.task.has_costs = true;
  return b.finish(s0);
}

}  // namespace plankton::test
