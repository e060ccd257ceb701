// SPDX-License-Identifier: MIT
// Lexer, s-expressions and parser: tokens, case folding, comments, locations, AST shape.
#include <catch2/catch.hpp>

#include "fixtures.hpp"

using namespace plankton;
using namespace plankton::test::pddl;
namespace pd = plankton::pddl;

TEST_CASE("lexer: token kinds, case folding, comments and exact locations", "[pddl][lexer]") {
  const auto t = pd::tokenize("(Define ; a comment (\n  (DOMAIN Foo-Bar) ?X :Action\t-2.5 - = <= 7)", "f.pddl");
  REQUIRE(t.size() == 14);
  CHECK(t[0].kind == pd::TokenKind::lparen);
  CHECK(t[1].kind == pd::TokenKind::name);
  CHECK(t[1].text == "define");
  CHECK(t[2].loc.line == 2);
  CHECK(t[2].loc.column == 3);
  CHECK(t[3].text == "domain");
  CHECK(t[4].text == "foo-bar");
  CHECK(t[4].loc.column == 11);
  CHECK(t[6].kind == pd::TokenKind::variable);
  CHECK(t[6].text == "?x");
  CHECK(t[7].kind == pd::TokenKind::keyword);
  CHECK(t[7].text == ":action");
  CHECK(t[8].kind == pd::TokenKind::number);
  CHECK(t[8].number == Approx(-2.5));
  CHECK(t[8].loc.column == 31);  // a tab counts as one column
  CHECK(t[9].kind == pd::TokenKind::name);
  CHECK(t[9].text == "-");
  CHECK(t[10].text == "=");
  CHECK(t[11].text == "<=");
  CHECK(t[12].number == 7.0);
  CHECK(t[13].kind == pd::TokenKind::rparen);
  CHECK(t[0].loc.file == "f.pddl");
  CHECK(pd::tokenize("; only a comment\n").empty());
  CHECK(pd::tokenize("a\r\nb")[1].loc.line == 2);
}

TEST_CASE("lexer: malformed tokens", "[pddl][lexer]") {
  auto id_of = [](const std::string& s) {
    try {
      (void)pd::tokenize(s);
    } catch (const InputError& e) {
      return e.id() + "@" + std::to_string(e.location().line) + ":" + std::to_string(e.location().column);
    }
    return std::string("ok");
  };
  CHECK(id_of("(a {b})") == "plankton.pddl.parse.bad_character@1:4");
  CHECK(id_of("(a\n 1.2.3)") == "plankton.pddl.parse.bad_number@2:2");
  CHECK(id_of("(a 5x)") == "plankton.pddl.parse.bad_number@1:4");
  CHECK(id_of("(a ? b)") == "plankton.pddl.parse.bad_name@1:4");
  CHECK(id_of("(a :1)") == "plankton.pddl.parse.bad_name@1:4");
  CHECK(id_of("(a \xc3\xa9)") == "plankton.pddl.parse.bad_character@1:4");
  CHECK(id_of("(a-1 b.c x_y)") == "ok");
}

TEST_CASE("s-expressions: nesting and paren errors", "[pddl][lexer]") {
  const auto s = pd::read_sexprs(pd::tokenize("(a (b c) ())"));
  REQUIRE(s.size() == 1);
  REQUIRE(s[0].items.size() == 3);
  CHECK(s[0].items[1].items.size() == 2);
  CHECK(s[0].items[2].is_list());
  CHECK(s[0].close.column == 12);
  CHECK_THROWS_AS(pd::read_sexprs(pd::tokenize("(a))")), InputError);
  try {
    (void)pd::read_sexprs(pd::tokenize("(a (b\n (c)"));
    FAIL();
  } catch (const InputError& e) {
    CHECK(e.id() == "plankton.pddl.parse.unbalanced_paren");
    CHECK(e.location().line == 1);
    CHECK(e.location().column == 4);  // the innermost '(' never closed
  }
}

TEST_CASE("parser: domain AST shape and locations", "[pddl][parser]") {
  std::vector<pd::Warning> w;
  const auto d = pd::parse_domain(blocks_domain, w, {}, "bw.pddl");
  CHECK(w.empty());
  CHECK(d.name == "blocks");
  CHECK(d.has_requirement(":typing"));
  REQUIRE(d.types.size() == 1);
  CHECK(d.types[0].name == "block");
  CHECK(d.types[0].types.empty());
  CHECK(d.predicates.size() == 5);
  REQUIRE(d.find_predicate("on"));
  CHECK(d.find_predicate("on")->params.size() == 2);
  CHECK(d.find_predicate("on")->params[1].types == std::vector<std::string>{"block"});
  REQUIRE(d.actions.size() == 4);
  const auto& stack = d.actions[2];
  CHECK(stack.name == "stack");
  CHECK(stack.loc.line == 13);
  CHECK(stack.loc.column == 3);
  CHECK(stack.loc.file == "bw.pddl");
  REQUIRE(stack.params.size() == 2);
  CHECK(stack.params[1].name == "?y");
  CHECK(stack.params[1].loc.line == 14);
  CHECK(stack.precondition.kind == pd::FormulaKind::conj);
  REQUIRE(stack.precondition.children.size() == 2);
  CHECK(stack.precondition.children[1].atom.predicate == "clear");
  CHECK(stack.precondition.children[1].atom.args[0].name == "?y");
  CHECK(stack.effect.kind == pd::EffectKind::conj);
  CHECK(stack.effect.children[0].kind == pd::EffectKind::del);
  CHECK(stack.effect.children[4].kind == pd::EffectKind::add);
}

TEST_CASE("parser: types, either, constants, quantifiers, when, costs", "[pddl][parser]") {
  const std::string dom = R"((define (domain t)
  (:requirements :adl :action-costs)
  (:types truck car - vehicle vehicle place - object)
  (:constants depot - place)
  (:predicates (at ?v - (either truck car) ?p - place) (ok))
  (:functions (total-cost) - number)
  (:action a :parameters (?v - vehicle)
    :precondition (and (exists (?p - place) (at ?v ?p)) (imply (ok) (at ?v depot)))
    :effect (and (forall (?q - place) (when (at ?v ?q) (not (at ?v ?q)))) (increase (total-cost) 2))))
)";
  std::vector<pd::Warning> w;
  const auto d = pd::parse_domain(dom, w);
  CHECK(w.empty());
  REQUIRE(d.types.size() == 4);
  CHECK(d.types[0].name == "truck");
  CHECK(d.types[0].types == std::vector<std::string>{"vehicle"});
  CHECK(d.types[3].types == std::vector<std::string>{"object"});
  CHECK(d.find_predicate("at")->params[0].types == std::vector<std::string>{"truck", "car"});
  REQUIRE(d.constants.size() == 1);
  CHECK(d.constants[0].types == std::vector<std::string>{"place"});
  const auto& a = d.actions[0];
  CHECK(a.precondition.children[0].kind == pd::FormulaKind::exists);
  CHECK(a.precondition.children[0].vars[0].name == "?p");
  CHECK(a.precondition.children[1].kind == pd::FormulaKind::imply);
  CHECK(a.effect.children[0].kind == pd::EffectKind::forall);
  CHECK(a.effect.children[0].children[0].kind == pd::EffectKind::when);
  CHECK(a.effect.children[1].kind == pd::EffectKind::increase);
  CHECK(a.effect.children[1].amount.value == 2.0);
  // Problem: objects, init function values, metric.
  const std::string prob = R"((define (problem p) (:domain t)
  (:objects t1 - truck c1 - car home - place)
  (:init (at t1 home) (= (total-cost) 0))
  (:goal (forall (?v - vehicle) (at ?v depot)))
  (:metric minimize (total-cost)))
)";
  const auto p = pd::parse_problem(prob, d, w);
  CHECK(w.empty());
  CHECK(p.objects.size() == 3);
  CHECK(p.init.size() == 1);
  CHECK(p.init_values.size() == 1);
  CHECK(p.minimize_total_cost);
  CHECK(p.goal.kind == pd::FormulaKind::forall);
  const auto ot = pd::make_object_table(d, p);
  CHECK(ot.of_type("vehicle").size() == 2);
  CHECK(ot.of_type("object").size() == 4);  // depot constant + 3 objects
  CHECK(ot.of_types({"truck", "place"}).size() == 3);
}

TEST_CASE("parser: tolerated quirks are warnings by default", "[pddl][parser]") {
  // A domain using or/not/= without declaring them; a problem using an undeclared object.
  const std::string dom = R"((define (domain q)
  (:requirements :strips)
  (:constants k)
  (:predicates (p ?x) (r ?x ?y))
  (:action a :parameters (?x ?y) :precondition (or (p ?x) (not (= ?x ?y))) :effect (r ?x ?y)))
)";
  const std::string prob = "(define (problem q1) (:domain q) (:objects k a) (:init (p a) (NOT (p k)))\n (:goal (r a zz)))";
  const auto r = pd::load_strings(dom, prob, {}, "q.pddl", "q1.pddl");
  std::vector<std::string> ids;
  for (const auto& w : r.warnings) ids.push_back(w.id + "@" + w.location.to_string());
  CHECK(ids == std::vector<std::string>{
                   "plankton.pddl.undeclared_requirement@q.pddl:5:49",  // or
                   "plankton.pddl.undeclared_requirement@q.pddl:5:65",  // = (the not of an equality needs only :equality)
                   "plankton.pddl.redeclared_constant@q1.pddl:1:44",
                   "plankton.pddl.negative_init@q1.pddl:1:62",
                   "plankton.pddl.undefined_object@q1.pddl:2:14",
               });
  CHECK(r.task.find_action("(a a zz)"));  // the inferred object takes part in grounding
  for (const auto& w : r.warnings) CHECK(!pd::to_string(w).empty());
  CHECK_THROWS_AS(pd::load_strings(dom, prob, pd::Options{true}), InputError);
}
