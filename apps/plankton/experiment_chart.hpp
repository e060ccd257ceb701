// SPDX-License-Identifier: MIT
/// @file apps/plankton/experiment_chart.hpp
/// The chart of `plankton experiment` (thesis Figure 5.2): per structure, the task-planning and refinement times
/// of the completed runs as a strip plot with median bars, log-scaled time axis, axis labels and a legend.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace plankton {

/// Times of one structure's completed runs (seconds).
struct ExperimentSeries {
  std::string name;               ///< structure
  std::vector<double> planning;   ///< task planning time per run
  std::vector<double> refinement; ///< refinement time per run
};

/// SVG document of the strip plot (self-contained, no scripts).
[[nodiscard]] inline std::string experiment_chart_svg(const std::vector<ExperimentSeries>& series, const std::string& title) {
  const double W = 760, H = 420, left = 70, right = 150, top = 40, bottom = 60;
  const double pw = W - left - right, ph = H - top - bottom;
  double lo = 1e300, hi = 0;
  for (const auto& s : series)
    for (const auto* v : {&s.planning, &s.refinement})
      for (double x : *v)
        if (x > 0) {
          lo = std::min(lo, x);
          hi = std::max(hi, x);
        }
  if (!(hi > 0)) {
    lo = 1e-3;
    hi = 1;
  }
  const double d0 = std::floor(std::log10(lo)), d1 = std::max(d0 + 1, std::ceil(std::log10(hi)));
  auto ypos = [&](double x) {
    const double l = std::log10(std::max(x, std::pow(10.0, d0)));
    return top + ph * (1 - (l - d0) / (d1 - d0));
  };
  std::ostringstream o;
  char b[256];
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << left + pw / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << title << "</text>\n";
  // y axis: decades with grid lines
  for (double d = d0; d <= d1 + 1e-9; d += 1) {
    const double y = ypos(std::pow(10.0, d));
    std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", left, y, left + pw, y);
    o << b;
    std::snprintf(b, sizeof b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%g</text>\n", left - 6, y + 4, std::pow(10.0, d));
    o << b;
  }
  std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", left, top, left, top + ph);
  o << b;
  std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n", left, top + ph, left + pw, top + ph);
  o << b;
  std::snprintf(b, sizeof b, "<text transform=\"translate(18 %.1f) rotate(-90)\" text-anchor=\"middle\">time per run (s, log scale)</text>\n",
                top + ph / 2);
  o << b;
  std::snprintf(b, sizeof b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">structure</text>\n", left + pw / 2, H - 14);
  o << b;
  const char* colours[2] = {"#1f77b4", "#d62728"};
  const double slot = series.empty() ? pw : pw / static_cast<double>(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    const double cx = left + slot * (static_cast<double>(i) + 0.5);
    std::snprintf(b, sizeof b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s (n=%zu)</text>\n", cx, top + ph + 18,
                  series[i].name.c_str(), series[i].refinement.size());
    o << b;
    const std::vector<double>* v[2] = {&series[i].planning, &series[i].refinement};
    for (int k = 0; k < 2; ++k) {
      const double x0 = cx + (k == 0 ? -0.2 : 0.2) * slot;
      for (std::size_t j = 0; j < v[k]->size(); ++j) {
        // deterministic horizontal jitter so equal times stay visible
        const double jit = (static_cast<double>((j * 7919) % 17) / 16.0 - 0.5) * 0.16 * slot;
        std::snprintf(b, sizeof b, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\" fill-opacity=\"0.6\"/>\n", x0 + jit,
                      ypos((*v[k])[j]), colours[k]);
        o << b;
      }
      if (!v[k]->empty()) {
        std::vector<double> s = *v[k];
        std::sort(s.begin(), s.end());
        const double med = s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
        std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-width=\"2\"/>\n",
                      x0 - 0.12 * slot, ypos(med), x0 + 0.12 * slot, ypos(med));
        o << b;
      }
    }
  }
  // legend
  const char* labels[2] = {"task planning", "refinement"};
  for (int k = 0; k < 2; ++k) {
    const double y = top + 14 + 20.0 * k;
    std::snprintf(b, sizeof b, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/><text x=\"%.1f\" y=\"%.1f\">%s</text>\n", left + pw + 14, y,
                  colours[k], left + pw + 24, y + 4, labels[k]);
    o << b;
  }
  std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-width=\"2\"/><text x=\"%.1f\" y=\"%.1f\">median</text>\n",
                left + pw + 8, top + 54, left + pw + 20, top + 54, left + pw + 24, top + 58);
  o << b;
  o << "</svg>\n";
  return o.str();
}

}  // namespace plankton
