// SPDX-License-Identifier: MIT
// SVG chart writer: box statistics, axes and ticks, log scale, the document.
#include <catch2/catch.hpp>

#include <plankton/viewer/svg_chart.hpp>

#include <regex>

namespace pv = plankton::viewer;

namespace {
std::size_t occurrences(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("svg chart: box statistics use type-7 quartiles and Tukey whiskers", "[viewer][chart]") {
  const auto b = pv::box_stats({7, 1, 3, 2, 5, 4, 6});  // sorted 1..7
  CHECK(b.n == 7);
  CHECK(b.min == 1);
  CHECK(b.max == 7);
  CHECK(b.median == 4);
  CHECK(b.q1 == 2.5);
  CHECK(b.q3 == 5.5);
  CHECK(b.whisker_lo == 1);
  CHECK(b.whisker_hi == 7);
  const auto o = pv::box_stats({1, 2, 3, 4, 100});  // 100 is beyond q3 + 1.5 IQR = 4 + 3
  CHECK(o.whisker_hi == 4);
  CHECK(o.max == 100);
  CHECK(pv::box_stats({}).n == 0);
  CHECK(pv::quantile_sorted({10, 20}, 0.5) == 15);
}

TEST_CASE("svg chart: linear axes get nice ticks that cover the data", "[viewer][chart]") {
  const auto a = pv::ValueAxis::fit(0.3, 9.2, false);
  CHECK(a.lo == 0);
  CHECK(a.hi == 10);
  const auto t = a.ticks();
  REQUIRE(t.size() >= 3);
  CHECK(t.front() == 0);
  CHECK(t.back() == Approx(10));
  CHECK(pv::ValueAxis::nice_step(10, 5) == 2);
  CHECK(pv::ValueAxis::nice_step(0.7, 5) == Approx(0.1));
  CHECK(pv::ValueAxis::label(0.5) == "0.5");
  CHECK(pv::ValueAxis::label(20) == "20");
  CHECK(pv::ValueAxis::label(1e-4) == "1e-04");
  pv::ValueAxis px = a;
  px.px_lo = 400;
  px.px_hi = 0;
  CHECK(px.to_px(0) == 400);
  CHECK(px.to_px(10) == 0);
  CHECK(px.to_px(5) == 200);
}

TEST_CASE("svg chart: log axes span whole decades", "[viewer][chart]") {
  auto a = pv::ValueAxis::fit(0.02, 300, true);
  CHECK(a.lo == Approx(0.01));
  CHECK(a.hi == Approx(1000));
  const auto t = a.ticks();
  REQUIRE(t.size() == 6);  // 0.01 .. 1000, decades only (5 decades)
  CHECK(t[2] == Approx(1));
  a.px_lo = 500;
  a.px_hi = 0;
  CHECK(a.to_px(1) == Approx(300));  // 2 of 5 decades up
  const auto narrow = pv::ValueAxis::fit(1.5, 40, true).ticks();  // 1 .. 100: 1 2 5 10 20 50 100
  CHECK(narrow.size() == 7);
}

TEST_CASE("svg chart: the document has title, labels, legend and one box per series and category", "[viewer][chart]") {
  pv::CategoryChart c({.title = "time per structure <pi & tower>", .x_label = "structure", .y_label = "seconds", .log_y = true});
  for (int i = 1; i <= 10; ++i) {
    c.add("tower", "planning", 0.01 * i);
    c.add("tower", "refinement", 1.0 * i);
    c.add("pi", "planning", 0.02 * i);
  }
  c.add("pi", "refinement", 3.0);
  CHECK(c.categories() == std::vector<std::string>{"tower", "pi"});
  CHECK(c.series() == std::vector<std::string>{"planning", "refinement"});
  const std::string s = c.svg();
  CHECK(s.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
  CHECK(s.find("time per structure &lt;pi &amp; tower&gt;") != std::string::npos);
  CHECK(s.find("seconds (log scale)") != std::string::npos);
  CHECK(s.find(">structure</text>") != std::string::npos);
  CHECK(occurrences(s, "class=\"series\"") == 4);
  CHECK(occurrences(s, "class=\"median\"") == 4);
  CHECK(occurrences(s, "<circle") == 31);
  CHECK(occurrences(s, "class=\"category\"") == 2);
  CHECK(s.find(">planning</text>") != std::string::npos);
  CHECK(s.find(">refinement</text>") != std::string::npos);
  CHECK(s.find(">0.01</text>") != std::string::npos);   // lowest decade tick (data min 0.01)
  CHECK(s.find(">10</text>") != std::string::npos);     // highest decade tick
  // the refinement median of tower (5.5) is drawn above (smaller y than) the planning median (0.055)
  const auto ax = c.value_axis();
  CHECK(ax.to_px(5.5) < ax.to_px(0.055));
  CHECK(c.x_of(0, 0) < c.x_of(0, 1));
  CHECK(c.x_of(0, 1) < c.x_of(1, 0));
}

TEST_CASE("svg chart: bad values are rejected with a stable id", "[viewer][chart]") {
  pv::ChartOptions lo;
  lo.log_y = true;
  pv::CategoryChart log(lo);
  CHECK_THROWS_WITH(log.add("a", "b", 0.0), Catch::Contains("positive"));
  pv::CategoryChart lin;
  try {
    lin.add("a", "b", std::nan(""));
    FAIL("no throw");
  } catch (const plankton::InputError& e) {
    CHECK(e.id() == "plankton.viewer.chart.value");
  }
  lin.add("a", "b", -2);
  lin.add("a", "b", 3);
  const auto ax = lin.value_axis();
  CHECK(ax.lo <= -2);
  CHECK(ax.hi >= 3);
  CHECK_FALSE(lin.svg().empty());
}
