// SPDX-License-Identifier: MIT
/// @file pddl/sexpr.hpp
/// S-expressions: the token stream grouped into nested lists, with balanced-paren and depth checks.
#pragma once

#include <string>
#include <vector>

#include <plankton/pddl/diagnostics.hpp>
#include <plankton/pddl/lexer.hpp>

namespace plankton::pddl {

/// An atom (one token) or a list `( items... )`; `tok` is the token or the list's '('.
struct SExpr {
  Token tok;                 ///< the atom, or the '(' of a list
  std::vector<SExpr> items;  ///< list elements
  SourceLocation close;      ///< the ')' of a list
  /// True for lists.
  [[nodiscard]] bool is_list() const noexcept { return tok.kind == TokenKind::lparen; }
  /// True for an atom of kind `k` (and text `t` if given).
  [[nodiscard]] bool is(TokenKind k, const char* t = nullptr) const noexcept {
    return tok.kind == k && (t == nullptr || tok.text == t);
  }
  /// The location of the node's first token.
  [[nodiscard]] const SourceLocation& loc() const noexcept { return tok.loc; }
};

/// Maximum list nesting accepted (deeper input is `plankton.pddl.parse.too_deep`).
inline constexpr std::size_t max_sexpr_depth = 256;

/// Group tokens into top-level s-expressions. Throws `plankton.pddl.parse.unbalanced_paren` at an unmatched
/// ')' or at the innermost '(' that is never closed, and `plankton.pddl.parse.too_deep` past
/// `max_sexpr_depth` levels.
[[nodiscard]] inline std::vector<SExpr> read_sexprs(const std::vector<Token>& tokens) {
  std::vector<SExpr> top;
  std::vector<SExpr> stack;  // open lists
  for (const Token& t : tokens) {
    if (t.kind == TokenKind::lparen) {
      if (stack.size() >= max_sexpr_depth)
        detail::fail("parse.too_deep", t.loc, "lists nested deeper than " + std::to_string(max_sexpr_depth));
      stack.push_back(SExpr{t, {}, {}});
    } else if (t.kind == TokenKind::rparen) {
      if (stack.empty()) detail::fail("parse.unbalanced_paren", t.loc, "')' without a matching '('");
      SExpr done = std::move(stack.back());
      stack.pop_back();
      done.close = t.loc;
      (stack.empty() ? top : stack.back().items).push_back(std::move(done));
    } else {
      (stack.empty() ? top : stack.back().items).push_back(SExpr{t, {}, {}});
    }
  }
  if (!stack.empty())
    detail::fail("parse.unbalanced_paren", stack.back().tok.loc, "'(' is never closed");
  return top;
}

}  // namespace plankton::pddl
