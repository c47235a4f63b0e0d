#include <gtest/gtest.h>

#include <filesystem>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/pddl/check.hpp"
#include "ontoplan/pddl/parser.hpp"
#include "ontoplan/pddl/writer.hpp"
#include "pddl_test_data.hpp"
#include "shared_benchmarks.hpp"

using namespace ontoplan;
using namespace ontoplan::pddl;
namespace fs = std::filesystem;

using ontoplan::testing::kPddlData;

namespace {

Domain inspection() {
  return parseDomainFile(kPddlData + "inspection_domain.pddl");
}

// All diagnostics of parsing `domainText` (and `problemText` against it), formatted.
std::vector<std::string> errorsOf(const std::string& domainText,
                                  const std::string& problemText = "") {
  std::vector<std::string> out;
  try {
    Domain d = parseDomain(domainText, "d.pddl");
    if (!problemText.empty()) parseProblem(problemText, d, "p.pddl");
  } catch (const base::InputError& e) {
    for (const auto& x : e.diagnostics()) out.push_back(x.format());
  }
  return out;
}

const std::string kSmallDomain = R"((define (domain t)
  (:requirements :typing :durative-actions :fluents)
  (:types vehicle waypoint)
  (:predicates (at ?v - vehicle ?w - waypoint))
  (:functions (d ?a ?b - waypoint))
  (:durative-action go :parameters (?v - vehicle ?a ?b - waypoint)
    :duration (= ?duration (d ?a ?b))
    :condition (at start (at ?v ?a))
    :effect (and (at start (not (at ?v ?a))) (at end (at ?v ?b)))))
)";

}  // namespace

TEST(PddlParser, ReadsEveryConstruct) {
  Domain d = inspection();
  EXPECT_EQ(d.name, "inspection");  // lower-cased
  EXPECT_EQ(d.requirements.size(), 11u);
  ASSERT_EQ(d.types.size(), 5u);
  EXPECT_EQ(d.types[2].name, "waypoint");
  EXPECT_EQ(d.types[2].types, std::vector<std::string>{"point"});
  EXPECT_TRUE(isSubtype(d, "waypoint", "point"));
  EXPECT_FALSE(isSubtype(d, "pillar", "point"));
  ASSERT_EQ(d.predicates.size(), 7u);
  EXPECT_EQ(d.predicates[6].parameters[1].types,
            (std::vector<std::string>{"pillar", "inspectionpoint"}));
  ASSERT_EQ(d.functions.size(), 4u);
  ASSERT_EQ(d.actions.size(), 4u);
  const Action& move = d.actions[0];
  EXPECT_TRUE(move.durative);
  ASSERT_EQ(move.duration.size(), 1u);
  EXPECT_EQ(move.duration[0].value.kind, Expr::Kind::Div);
  ASSERT_TRUE(move.condition);
  EXPECT_EQ(move.condition->children.size(), 5u);
  EXPECT_EQ(move.condition->children[3].time, TimeSpec::OverAll);
  EXPECT_EQ(move.condition->children[2].children[0].kind, Condition::Kind::Not);
  EXPECT_EQ(move.condition->children[2].children[0].children[0].kind, Condition::Kind::Equal);
  EXPECT_EQ(move.condition->children[4].children[0].kind, Condition::Kind::Compare);
  const Action& light = d.actions[1];
  ASSERT_EQ(light.duration.size(), 2u);
  EXPECT_EQ(light.duration[0].op, Comparison::GreaterEqual);
  EXPECT_EQ(light.duration[1].op, Comparison::LessEqual);
  const Action& recharge = d.actions[3];
  EXPECT_FALSE(recharge.durative);
  EXPECT_EQ(recharge.effect->children[2].kind, Effect::Kind::ScaleUp);

  Problem p = parseProblemFile(kPddlData + "inspection_problem.pddl", d);
  EXPECT_EQ(p.objects.size(), 6u);
  ASSERT_EQ(p.init.size(), 19u);
  EXPECT_EQ(p.init[9].kind, InitElement::Kind::FluentValue);
  EXPECT_DOUBLE_EQ(p.init[9].value, 7.16958);
  EXPECT_EQ(p.init[18].kind, InitElement::Kind::Timed);
  EXPECT_TRUE(p.init[18].negated);
  EXPECT_DOUBLE_EQ(p.init[18].time, 200.5);
  ASSERT_TRUE(p.metric);
  EXPECT_TRUE(p.metric->minimize);
  EXPECT_EQ(toString(p.metric->expression), "(+ (* 2 (total-time)) (energy auv1))");
}

// write(parse(x)) is a fixed point, and its text parses to the same structure.
TEST(PddlWriter, RoundTripIsStable) {
  Domain d = inspection();
  std::string once = writeDomain(d);
  Domain again = parseDomain(once, "written.pddl");
  EXPECT_EQ(writeDomain(again), once);
  Problem p = parseProblemFile(kPddlData + "inspection_problem.pddl", d);
  std::string pOnce = writeProblem(p);
  EXPECT_EQ(writeProblem(parseProblem(pOnce, again, "written-problem.pddl")), pOnce);
  // Numbers come back as written.
  EXPECT_NE(pOnce.find("(= (distance base wp1) 7.16958)"), std::string::npos);
  EXPECT_NE(pOnce.find("(at 200.5 (not (daylight)))"), std::string::npos);
}

TEST(PddlWriter, GoldenDomainText) {
  Domain d = parseDomain(kSmallDomain, "t.pddl");
  EXPECT_EQ(writeDomain(d), R"((define (domain t)
  (:requirements :typing :durative-actions :fluents)
  (:types vehicle waypoint)
  (:predicates
    (at ?v - vehicle ?w - waypoint)
  )
  (:functions
    (d ?a ?b - waypoint) - number
  )

  (:durative-action go
    :parameters (?v - vehicle ?a ?b - waypoint)
    :duration (= ?duration (d ?a ?b))
    :condition
      (at start (at ?v ?a))
    :effect
      (and
        (at start (not (at ?v ?a)))
        (at end (at ?v ?b))
      )
  )
)
)");
}

TEST(PddlParser, EveryErrorKindWithItsPosition) {
  auto e = errorsOf("(define (domain t) (:predicates (p ?x)) (:action a :parameters (?x)");
  EXPECT_EQ(e, (std::vector<std::string>{"d.pddl:1:1: '(' is never closed",
                                         "d.pddl:1:41: '(' is never closed"}));
  e = errorsOf("(define (domain t)\n  (:requirements :strips :derived-predicates))");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "d.pddl:2:26: requirement :derived-predicates is not supported");
  e = errorsOf(R"((define (domain t) (:requirements :typing)
  (:types a)
  (:predicates (p ?x - a) (q ?x - nosuchtype))
  (:action act :parameters (?x - a)
    :precondition (and (p ?x) (r ?x) (p ?x ?x) (p ?y) (p c1))
    :effect (p ?x)))
)");
  EXPECT_EQ(e, (std::vector<std::string>{"d.pddl:3:30: undefined type 'nosuchtype'",
                                         "d.pddl:5:31: undefined predicate 'r'",
                                         "d.pddl:5:38: predicate 'p' takes 1 argument, got 2",
                                         "d.pddl:5:51: undefined variable ?y",
                                         "d.pddl:5:58: undefined constant or object 'c1'"}));
  e = errorsOf(R"((define (domain t) (:requirements :typing :durative-actions)
  (:types a b)
  (:predicates (p ?x - a))
  (:durative-action d :parameters (?y - b) :duration (= ?duration 1)
    :condition (and (p ?y) (at start (p ?y)))
    :effect (p ?y)))
)");
  EXPECT_EQ(e, (std::vector<std::string>{
                   "d.pddl:5:21: a durative action's condition must say when it holds (at "
                   "start, over all, at end)",
                   "d.pddl:5:41: argument 1 of 'p' must be of type a, not b",
                   "d.pddl:6:13: a durative action's effect must say when it happens (at start, "
                   "at end)"}));
  e = errorsOf("(define (domain t) (:requirements :strips) (:derived (p) (q)))");
  EXPECT_EQ(e, std::vector<std::string>{"d.pddl:1:45: :derived is not supported"});
  e = errorsOf(
      "(define (domain t) (:requirements :strips) (:action a :parameters () "
      ":effect (and)) (:action a :parameters () :effect (and)))");
  EXPECT_EQ(e, std::vector<std::string>{"d.pddl:1:85: action 'a' is declared twice"});
  e = errorsOf(
      "(define (domain t) (:requirements :strips) (:action a :parameters () "
      ":precondition (not (p)) :effect (and)) (:predicates (p)))");
  EXPECT_EQ(e, std::vector<std::string>{
                   "d.pddl:1:84: negated preconditions need the :negative-preconditions "
                   "requirement"});
  e = errorsOf("", "");
  EXPECT_EQ(
      e, std::vector<std::string>{"d.pddl:1:1: empty file: expected (define (domain NAME) ...)"});
  e = errorsOf(std::string("(define (domain t)\x08)"));
  EXPECT_EQ(e[0], "d.pddl:1:19: unexpected character byte 0x08");  // not the raw byte
  e = errorsOf("(define (domain t) (:predicates (p)) &)");
  // The bad token is skipped, so the ')' after it still closes the define.
  EXPECT_EQ(e, std::vector<std::string>{"d.pddl:1:38: unexpected character '&'"});
}

// "1.5e3" was reported as "unexpected character '1'", and every bracket open before it as
// never closed: the lexer stopped at the first token it could not read.
TEST(PddlParser, ANumberAsCWritesItIsNamedWithItsPddlSpelling) {
  auto e = errorsOf(
      "(define (domain t) (:requirements :durative-actions) (:predicates (p))\n"
      "  (:durative-action a :parameters () :duration (= ?duration 1.5e3)\n"
      "   :condition (and) :effect (at end (p))))");
  EXPECT_EQ(e, std::vector<std::string>{
                   "d.pddl:2:61: '1.5e3' is not a PDDL number (digits, then optionally '.' and "
                   "digits; no exponent): write 1500"});
  e = errorsOf("(define (domain t) (:predicates (p)) -2E-3 .25 10abc (q) &x)");
  EXPECT_EQ(e, (std::vector<std::string>{
                   "d.pddl:1:38: '-2E-3' is not a PDDL number (digits, then optionally '.' and "
                   "digits; no exponent): write -0.002",
                   "d.pddl:1:44: '.25' is not a PDDL number (digits, then optionally '.' and "
                   "digits; no exponent): write 0.25",
                   "d.pddl:1:48: '10abc' is not a PDDL number (digits, then optionally '.' and "
                   "digits) nor a name (a letter first)",
                   "d.pddl:1:58: unexpected character '&'"}));
  // Subtraction and a negative number still read as before.
  EXPECT_EQ(errorsOf("(define (domain t) (:requirements :durative-actions) (:predicates (p))\n"
                     "  (:durative-action a :parameters () :duration (= ?duration (-(- 5 1) -2))\n"
                     "   :condition (and) :effect (at end (p))))"),
            std::vector<std::string>{});
}

// Every bad token is named, up to ten, and the rest counted; a binary file is one error.
TEST(PddlParser, BadTokensGiveABoundedReportAndABinaryFileOneError) {
  std::string text = "(define (domain t)";
  for (int k = 0; k < 30; ++k) text += " &";
  text += ")";
  auto e = errorsOf(text);
  ASSERT_EQ(e.size(), 11u);
  EXPECT_EQ(e[0], "d.pddl:1:20: unexpected character '&'");
  EXPECT_EQ(e[9], "d.pddl:1:38: unexpected character '&'");
  EXPECT_EQ(e[10], "d.pddl:1:40: and more tokens that are not PDDL");
  text = "(define (domain t)";
  text.push_back('\0');
  text += "& & &)";
  e = errorsOf(text);
  EXPECT_EQ(e, std::vector<std::string>{
                   "d.pddl:1:19: byte 0x00: this is not a text file (PDDL is plain text)"});
}

// A number no double holds was read as 0, so a duration constraint changed silently.
TEST(PddlParser, ANumberTooLargeForADoubleIsRefusedWithItsPosition) {
  const std::string huge = "1" + std::string(400, '0');
  auto e = errorsOf(kSmallDomain,
                    "(define (problem p) (:domain t)\n  (:objects v1 - vehicle w1 "
                    "w2 - waypoint)\n  (:init (at v1 w1) (= (d w1 w2) " +
                        huge + "))\n  (:goal (at v1 w2)))");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0],
            "p.pddl:3:34: the number 1000000000000000000000000000000000000000... is too "
            "large for a double");
  e = errorsOf(
      "(define (domain t) (:requirements :durative-actions) (:predicates (p))\n"
      "  (:durative-action a :parameters () :duration (= ?duration " +
      huge + ") :condition (and) :effect (at end (p))))");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].substr(0, 13), "d.pddl:2:61: ");
}

// N '(' never closed and a bad byte gave N errors, each rescanning the file for its position:
// time grew with N squared. Now the first ten are named and the rest counted.
TEST(PddlParser, ManyUnclosedBracketsGiveABoundedReport) {
  std::string text(100000, '(');
  text.push_back(
      '\x01');  // appended, not concatenated: GCC 12 misreads the latter (-Warray-bounds)
  const auto e = errorsOf(text);
  ASSERT_EQ(e.size(), 13u);
  EXPECT_EQ(e[0], "d.pddl:1:1001: lists nest deeper than 1000 (--max-nesting)");
  EXPECT_EQ(e[1], "d.pddl:1:100001: unexpected character byte 0x01");
  EXPECT_EQ(e[2], "d.pddl:1:1: '(' is never closed");
  EXPECT_EQ(e[11], "d.pddl:1:10: '(' is never closed");
  EXPECT_EQ(e[12], "d.pddl:1:11: and 99990 more '(' never closed");
}

TEST(PddlParser, AMalformedFluentValueInInitSaysWhatIsMissing) {
  const auto e = errorsOf(kSmallDomain, R"((define (problem p) (:domain t)
  (:objects v1 - vehicle w1 w2 - waypoint)
  (:init (= (d w1 w2)) (= d 4) (= (d w1 w2) 4 5) (= (d w2 w1) 2))
  (:goal (at v1 w2)))
)");
  EXPECT_EQ(e, (std::vector<std::string>{
                   "p.pddl:3:10: (= (function args) NUMBER) needs a value after the function",
                   "p.pddl:3:27: a function in (= ...) is written in parentheses: (= (d ...) "
                   "NUMBER)",
                   "p.pddl:3:47: (= (function args) NUMBER) takes one value; this is one too "
                   "many"}));
}

TEST(PddlParser, ProblemErrorsAgainstTheDomain) {
  auto e = errorsOf(kSmallDomain, R"((define (problem p) (:domain other)
  (:objects v1 - vehicle w1 w2 - waypoint x - nosuchtype)
  (:init (at v1 w1) (at w1 v1) (= (d w1 w2) 3) (= (d w1 w2) 4) (at v1) (gone w1)
         (= (missing) 1) (not (at v1 w2)))
  (:goal (and (at v1 w2) (at v9 w2)))
  (:metric minimize (total-time)))
)");
  EXPECT_EQ(e, (std::vector<std::string>{
                   "p.pddl:4:26: (not ...) in :init: facts not listed are false already "
                   "(closed world)"}));
  e = errorsOf(kSmallDomain, R"((define (problem p) (:domain other)
  (:objects v1 - vehicle w1 w2 - waypoint x - nosuchtype)
  (:init (at v1 w1) (at w1 v1) (= (d w1 w2) 3) (= (d w1 w2) 4) (at v1) (gone w1)
         (= (missing) 1))
  (:goal (and (at v1 w2) (at v9 w2)))
  (:metric minimize (total-time)))
)");
  EXPECT_EQ(
      e, (std::vector<std::string>{
             "p.pddl:2:43: undefined type 'nosuchtype'",
             "p.pddl:3:25: argument 1 of 'at' must be of type vehicle, not waypoint",
             "p.pddl:3:28: argument 2 of 'at' must be of type waypoint, not vehicle",
             "p.pddl:3:48: (d w1 w2) is given two different values",
             "p.pddl:3:64: predicate 'at' takes 2 arguments, got 1",
             "p.pddl:3:72: undefined predicate 'gone'", "p.pddl:4:13: undefined function 'missing'",
             "p.pddl:5:30: undefined constant or object 'v9'"}));
}

// A fluent given a value again: the same value is harmless, another one is an error at each
// later element that differs from the first value; fluents with other arguments are separate.
TEST(PddlParser, ReportsEachConflictingFluentValueInFileOrder) {
  auto e = errorsOf(kSmallDomain, R"((define (problem p) (:domain t)
  (:objects w1 w2 w3 - waypoint)
  (:init (= (d w1 w2) 3) (= (d w2 w1) 4) (= (d w1 w2) 3) (= (D W1 W2) 5)
         (= (d w2 w1) 4) (= (d w1 w3) 1) (= (d w1 w2) 6) (= (d w1 w3) 1.0)))
)");
  EXPECT_EQ(e, (std::vector<std::string>{"p.pddl:3:58: (d w1 w2) is given two different values",
                                         "p.pddl:4:42: (d w1 w2) is given two different values"}));
}

// The real benchmark files: every IPC temporal domain and problem, and the PANDORA domains of
// the paper's authors, parse, check, and survive a round trip. Skipped without ../shared.
TEST(PddlConformance, IpcAndPandoraFilesLoadAndRoundTrip) {
  fs::path root = test_support::sharedBenchmarks();
  if (!fs::exists(root)) GTEST_SKIP() << "no benchmarks at " << root;
  std::size_t domains = 0, problems = 0;
  auto roundTrip = [&](const Domain& d) {
    std::string once = writeDomain(d);
    EXPECT_EQ(writeDomain(parseDomain(once, d.file + " (written)")), once) << d.file;
  };
  auto loadSet = [&](const fs::path& domainFile, const std::vector<fs::path>& problemFiles) {
    try {
      Domain d = parseDomainFile(domainFile.string());
      ++domains;
      roundTrip(d);
      for (const auto& p : problemFiles) {
        Problem pr = parseProblemFile(p.string(), d);
        ++problems;
        std::string once = writeProblem(pr);
        EXPECT_EQ(writeProblem(parseProblem(once, d, "written")), once) << p;
      }
    } catch (const base::InputError& e) {
      ADD_FAILURE() << e.diagnostics()[0].format();
    }
  };
  for (const auto& entry : fs::recursive_directory_iterator(root / "ipc")) {
    if (entry.path().filename() != "domain.pddl") continue;
    fs::path dir = entry.path().parent_path();
    std::vector<fs::path> ps;
    for (const char* sub : {"instances", "../problems"})
      if (fs::exists(dir / sub))
        for (const auto& p : fs::directory_iterator(dir / sub))
          if (p.path().extension() == ".pddl") ps.push_back(p.path());
    std::sort(ps.begin(), ps.end());
    loadSet(entry.path(), ps);
  }
  fs::path pandora = root / "auv-pandora";
  for (const char* d : {"domain_fixed.pddl", "domain_flex.pddl", "pandora_domain_persistent.pddl"})
    loadSet(pandora / d, {});
  loadSet(pandora / "pandora_domain_persistent.pddl", {pandora / "pandora_problem_Mission0.pddl"});
  std::printf("parsed %zu domains and %zu problems\n", domains, problems);
  EXPECT_GT(domains, 20u);
  EXPECT_GT(problems, 500u);
}
