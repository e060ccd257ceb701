// SPDX-License-Identifier: MIT
/// @file symbolic/validate.hpp
/// Independent plan validator: re-applies a plan step by step with its own copy of the PDDL semantics
/// (it shares no code with the searches or with `Task::apply`), and reports the first failing step and why.
#pragma once

#include <cctype>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <plankton/core/error.hpp>
#include <plankton/symbolic/task.hpp>

namespace plankton::symbolic {

/// Outcome of `validate()`.
struct ValidationResult {
  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();  ///< "no failing step"
  bool valid = false;              ///< every step applicable and the goal holds at the end
  bool goal_reached = false;       ///< the goal holds in the final state (of the applicable prefix)
  std::size_t failed_step = npos;  ///< 0-based index of the first inapplicable step, or npos
  std::vector<AtomId> missing;     ///< failed step: positive preconditions that were false
  std::vector<AtomId> violated;    ///< failed step: negative preconditions that were true
  std::vector<AtomId> unmet_goals; ///< goal literals not satisfied at the end (positive or negative)
  double cost = 0;                 ///< cost of the applicable prefix (the plan's cost when valid)
  State final_state;               ///< state after the applicable prefix
  std::string message;             ///< one-line human-readable verdict
};

namespace detail {
/// Shortest round-trip-ish text of a cost (12 significant digits, no trailing zeros).
inline std::string cost_text(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}
}  // namespace detail

/// Re-apply `plan` from `task.init` and check preconditions and the goal.
[[nodiscard]] inline ValidationResult validate(const Task& task, const Plan& plan) {
  ValidationResult r;
  std::vector<bool> cur(task.num_atoms(), false);
  for (std::size_t i = 0; i < task.num_atoms(); ++i) cur[i] = task.init.test(i);
  auto holds = [&](const Condition& c) {
    for (AtomId a : c.pos)
      if (!cur[a]) return false;
    for (AtomId a : c.neg)
      if (cur[a]) return false;
    return true;
  };
  for (std::size_t k = 0; k < plan.size() && r.failed_step == ValidationResult::npos; ++k) {
    if (plan[k] >= task.num_actions()) {
      r.failed_step = k;
      r.message = "step " + std::to_string(k + 1) + ": action id " + std::to_string(plan[k]) + " does not exist";
      break;
    }
    const Action& a = task.actions[plan[k]];
    for (AtomId p : a.pre.pos)
      if (!cur[p]) r.missing.push_back(p);
    for (AtomId p : a.pre.neg)
      if (cur[p]) r.violated.push_back(p);
    if (!r.missing.empty() || !r.violated.empty()) {
      r.failed_step = k;
      r.message = "step " + std::to_string(k + 1) + " " + task.action_name(plan[k]) + " is not applicable:";
      for (AtomId p : r.missing) r.message += " precondition " + task.atom_name(p) + " is false;";
      for (AtomId p : r.violated) r.message += " precondition (not " + task.atom_name(p) + ") is violated;";
      r.message.pop_back();
      break;
    }
    // effects: conditions read the predecessor state; all deletes, then all adds
    std::vector<AtomId> adds, dels;
    adds.insert(adds.end(), a.add.begin(), a.add.end());
    dels.insert(dels.end(), a.del.begin(), a.del.end());
    for (const auto& e : a.cond)
      if (holds(e.condition)) {
        adds.insert(adds.end(), e.add.begin(), e.add.end());
        dels.insert(dels.end(), e.del.begin(), e.del.end());
      }
    for (AtomId d : dels) cur[d] = false;
    for (AtomId p : adds) cur[p] = true;
    r.cost += a.cost;
  }
  for (AtomId g : task.goal.pos)
    if (!cur[g]) r.unmet_goals.push_back(g);
  for (AtomId g : task.goal.neg)
    if (cur[g]) r.unmet_goals.push_back(g);
  r.goal_reached = r.unmet_goals.empty();
  r.valid = r.failed_step == ValidationResult::npos && r.goal_reached;
  r.final_state = State(task.num_atoms());
  for (std::size_t i = 0; i < cur.size(); ++i)
    if (cur[i]) r.final_state.set(i);
  if (r.failed_step == ValidationResult::npos) {
    if (r.goal_reached) {
      r.message = "plan valid: " + std::to_string(plan.size()) + " steps, cost " + detail::cost_text(r.cost);
    } else {
      r.message = "all " + std::to_string(plan.size()) + " steps applicable but the goal does not hold:";
      for (AtomId g : r.unmet_goals) r.message += " " + task.atom_name(g);
    }
  }
  return r;
}

/// Parse a plan in IPC form (one `(name arg ...)` per line; `;` comments and blank lines ignored; case-insensitive)
/// into action ids. Throws `plankton::InputError` `plankton.symbolic.plan.unknown_action` (with line:col) when a
/// step names no action of the task, `plankton.symbolic.plan.syntax` for a line that is not `( ... )`.
[[nodiscard]] inline Plan parse_plan(const Task& task, std::string_view text, const std::string& file = "<plan>") {
  Plan plan;
  int line = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    ++line;
    if (auto c = l.find(';'); c != std::string_view::npos) l = l.substr(0, c);
    std::size_t b = 0;
    while (b < l.size() && std::isspace(static_cast<unsigned char>(l[b]))) ++b;
    std::size_t e = l.size();
    while (e > b && std::isspace(static_cast<unsigned char>(l[e - 1]))) --e;
    if (e > b) {
      const std::string_view step = l.substr(b, e - b);
      if (step.front() != '(' || step.back() != ')')
        plankton::detail::throw_input_error("plankton.symbolic.plan.syntax", {file, line, static_cast<int>(b + 1), ""},
                                  "expected '(action arg ...)'");
      // normalise: lowercase, single spaces, no space after '(' or before ')'
      std::string norm;
      bool space = false;
      for (char ch : step.substr(1, step.size() - 2)) {
        if (std::isspace(static_cast<unsigned char>(ch))) {
          space = !norm.empty();
          continue;
        }
        if (space) norm += ' ';
        space = false;
        norm += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      }
      auto id = task.find_action("(" + norm + ")");
      if (!id)
        plankton::detail::throw_input_error("plankton.symbolic.plan.unknown_action", {file, line, static_cast<int>(b + 1), ""},
                                  "no ground action (" + norm + ") in the task");
      plan.push_back(*id);
    }
    pos = end + 1;
  }
  return plan;
}

}  // namespace plankton::symbolic
