// SPDX-License-Identifier: MIT
/// @file viewer/svg_chart.hpp
/// A small SVG chart writer for experiment results: a category chart (one group per category, one box + strip
/// of points per series, e.g. planning vs refinement time per structure, like thesis Figure 5.2) with axes,
/// "nice" ticks (Heckbert, "Nice numbers for graph labels", Graphics Gems 1990), labels, title, legend and an
/// optional log scale. Boxes: quartiles with linear interpolation (Hyndman & Fan 1996, type 7), whiskers to the
/// most extreme point within 1.5 IQR (Tukey), every value drawn as a point (deterministic jitter).
///
/// ```
/// plankton::viewer::CategoryChart c({.title = "time per structure", .y_label = "seconds", .log_y = true});
/// c.add("pi", "planning", 0.02);
/// c.add("pi", "refinement", 1.4);
/// std::ofstream("times.svg") << c.svg();
/// ```
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <plankton/core/error.hpp>

namespace plankton::viewer {

/// Five-number summary of a sample (plus the whisker ends and the count).
struct BoxStats {
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;  ///< order statistics (type-7 quartiles)
  double whisker_lo = 0, whisker_hi = 0;                 ///< most extreme values within 1.5 IQR of the box
  std::size_t n = 0;                                     ///< sample size
};

/// Quantile `p` in [0, 1] of sorted `v` (type 7: linear interpolation between order statistics).
[[nodiscard]] inline double quantile_sorted(const std::vector<double>& v, double p) noexcept {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = (static_cast<double>(v.size()) - 1) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// Box statistics of `values` (any order; NaN-free). An empty sample gives n = 0 and zeros.
[[nodiscard]] inline BoxStats box_stats(std::vector<double> values) {
  BoxStats b;
  b.n = values.size();
  if (values.empty()) return b;
  std::sort(values.begin(), values.end());
  b.min = values.front();
  b.max = values.back();
  b.q1 = quantile_sorted(values, 0.25);
  b.median = quantile_sorted(values, 0.5);
  b.q3 = quantile_sorted(values, 0.75);
  const double iqr = b.q3 - b.q1, lo = b.q1 - 1.5 * iqr, hi = b.q3 + 1.5 * iqr;
  b.whisker_lo = b.q1;
  b.whisker_hi = b.q3;
  for (double x : values) {
    if (x >= lo) b.whisker_lo = std::min(b.whisker_lo, x);
    if (x <= hi) b.whisker_hi = std::max(b.whisker_hi, x);
  }
  return b;
}

/// A value axis: linear or log10, mapping data values to pixels, with tick positions and labels.
struct ValueAxis {
  double lo = 0, hi = 1;   ///< data range shown (log: both > 0)
  bool log = false;        ///< log10 scale
  double px_lo = 0, px_hi = 100;  ///< pixel of `lo` and of `hi` (SVG y grows downwards: px_lo > px_hi)

  /// Pixel of value `v`.
  [[nodiscard]] double to_px(double v) const noexcept {
    const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
    const double x = log ? std::log10(v) : v;
    return px_lo + (x - a) / (b - a) * (px_hi - px_lo);
  }

  /// "Nice" step for a range divided into about `n` intervals: 1, 2 or 5 times a power of ten (Heckbert).
  [[nodiscard]] static double nice_step(double range, int n) noexcept {
    const double raw = range / std::max(1, n);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / mag;
    return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
  }

  /// Axis for data in [dmin, dmax]: linear ranges are widened to nice multiples (and include 0 when the data
  /// is non-negative and close to it); log ranges to whole decades.
  [[nodiscard]] static ValueAxis fit(double dmin, double dmax, bool log_scale, int n_ticks = 5) {
    ValueAxis a;
    a.log = log_scale;
    if (!(dmin <= dmax)) dmin = dmax = 1;
    if (log_scale) {
      a.lo = std::pow(10.0, std::floor(std::log10(dmin)));
      a.hi = std::pow(10.0, std::ceil(std::log10(dmax)));
      if (a.hi <= a.lo) a.hi = a.lo * 10;
      return a;
    }
    if (dmin >= 0 && dmin <= 0.5 * dmax) dmin = 0;
    if (dmax == dmin) {
      dmax = dmin + (dmin == 0 ? 1 : std::abs(dmin) * 0.5);
      dmin = dmin - (dmin == 0 ? 0 : std::abs(dmin) * 0.5);
    }
    const double step = nice_step(dmax - dmin, n_ticks);
    a.lo = std::floor(dmin / step) * step;
    a.hi = std::ceil(dmax / step) * step;
    return a;
  }

  /// Tick values: nice linear steps; for log, each decade (plus 2 and 5 when the range spans <= 2 decades).
  [[nodiscard]] std::vector<double> ticks(int n_ticks = 5) const {
    std::vector<double> t;
    if (log) {
      const int d0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9)), d1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
      for (int d = d0; d <= d1; ++d)
        for (double m : (d1 - d0 <= 2 ? std::vector<double>{1, 2, 5} : std::vector<double>{1})) {
          const double v = m * std::pow(10.0, d);
          if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
        }
      return t;
    }
    const double step = nice_step(hi - lo, n_ticks);
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) t.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    return t;
  }

  /// Short label of a tick value ("0.5", "20", "1e-03", "1e+04").
  [[nodiscard]] static std::string label(double v) {
    char b[32];
    const double a = std::abs(v);
    if (v != 0 && (a < 1e-3 || a >= 1e5)) std::snprintf(b, sizeof b, "%.0e", v);
    else std::snprintf(b, sizeof b, "%g", v);
    return b;
  }
};

/// Options of a chart.
struct ChartOptions {
  std::string title;              ///< title above the plot
  std::string x_label;            ///< label under the category axis
  std::string y_label;            ///< label of the value axis
  bool log_y = false;             ///< log10 value axis (every value must be > 0)
  double width = 760, height = 440;  ///< SVG size (px)
  bool boxes = true;              ///< draw boxes and whiskers
  bool points = true;             ///< draw every value as a point (strip plot)
};

/// XML-escape text for SVG.
[[nodiscard]] inline std::string svg_escape(std::string_view s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

/// Box + strip chart of several series per category (categories and series keep their insertion order).
class CategoryChart {
 public:
  /// A chart with options `o`.
  explicit CategoryChart(ChartOptions o = {}) : opt_(std::move(o)) {}

  /// Add one value of `series` in `category`. @throws InputError `plankton.viewer.chart.value` for a non-finite
  /// value, or one <= 0 on a log axis.
  void add(const std::string& category, const std::string& series, double value) {
    if (!std::isfinite(value) || (opt_.log_y && value <= 0))
      plankton::detail::throw_input_error("plankton.viewer.chart.value", {"<chart>", 0, 0, category + "/" + series},
                                          opt_.log_y ? "log-scale values must be positive and finite" : "values must be finite");
    index(categories_, category);
    index(series_, series);
    data_[{category, series}].push_back(value);
  }
  /// Fix the colour of a series (CSS colour); default colours otherwise.
  void set_color(const std::string& series, std::string color) { colors_[series] = std::move(color); }

  /// Categories in insertion order.
  [[nodiscard]] const std::vector<std::string>& categories() const noexcept { return categories_; }
  /// Series in insertion order.
  [[nodiscard]] const std::vector<std::string>& series() const noexcept { return series_; }
  /// Values of (category, series), empty if none.
  [[nodiscard]] std::vector<double> values(const std::string& category, const std::string& series) const {
    const auto it = data_.find({category, series});
    return it == data_.end() ? std::vector<double>{} : it->second;
  }
  /// The value axis the chart draws (range fitted to the data, pixels of the plot area).
  [[nodiscard]] ValueAxis value_axis() const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& [k, v] : data_)
      for (double x : v) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    if (!(lo <= hi)) lo = hi = 1;
    ValueAxis a = ValueAxis::fit(lo, hi, opt_.log_y);
    a.px_lo = opt_.height - margin_bottom;
    a.px_hi = margin_top;
    return a;
  }
  /// Horizontal pixel centre of (category c, series s) by index.
  [[nodiscard]] double x_of(std::size_t c, std::size_t s) const noexcept {
    const double w = (opt_.width - margin_left - margin_right) / static_cast<double>(std::max<std::size_t>(1, categories_.size()));
    const double slot = w * 0.8 / static_cast<double>(std::max<std::size_t>(1, series_.size()));
    return margin_left + w * (static_cast<double>(c) + 0.1) + slot * (static_cast<double>(s) + 0.5);
  }

  /// The SVG document.
  [[nodiscard]] std::string svg() const {
    const double W = opt_.width, H = opt_.height;
    const ValueAxis ax = value_axis();
    std::string o;
    auto f = [](double v) {
      char b[32];
      std::snprintf(b, sizeof b, "%.1f", v);
      return std::string(b);
    };
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + f(W) + "\" height=\"" + f(H) + "\" viewBox=\"0 0 " + f(W) + " " + f(H) +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
    o += "<title>" + svg_escape(opt_.title) + "</title>\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
    if (!opt_.title.empty())
      o += "<text x=\"" + f(W / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">" + svg_escape(opt_.title) + "</text>\n";
    const double x0 = margin_left, x1 = W - margin_right, y0 = ax.px_lo, y1 = ax.px_hi;
    // grid + ticks
    o += "<g class=\"y-axis\">\n";
    for (double t : ax.ticks()) {
      const double y = ax.to_px(t);
      o += "<line x1=\"" + f(x0) + "\" x2=\"" + f(x1) + "\" y1=\"" + f(y) + "\" y2=\"" + f(y) + "\" stroke=\"#e4e7eb\"/>";
      o += "<line x1=\"" + f(x0 - 5) + "\" x2=\"" + f(x0) + "\" y1=\"" + f(y) + "\" y2=\"" + f(y) + "\" stroke=\"#333\"/>";
      o += "<text class=\"tick\" x=\"" + f(x0 - 8) + "\" y=\"" + f(y + 4) + "\" text-anchor=\"end\">" + ValueAxis::label(t) + "</text>\n";
    }
    o += "</g>\n";
    o += "<line x1=\"" + f(x0) + "\" x2=\"" + f(x0) + "\" y1=\"" + f(y0) + "\" y2=\"" + f(y1) + "\" stroke=\"#333\"/>\n";
    o += "<line x1=\"" + f(x0) + "\" x2=\"" + f(x1) + "\" y1=\"" + f(y0) + "\" y2=\"" + f(y0) + "\" stroke=\"#333\"/>\n";
    if (!opt_.y_label.empty())
      o += "<text x=\"18\" y=\"" + f((y0 + y1) / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " + f((y0 + y1) / 2) + ")\">" +
           svg_escape(opt_.y_label) + (opt_.log_y ? " (log scale)" : "") + "</text>\n";
    if (!opt_.x_label.empty())
      o += "<text x=\"" + f((x0 + x1) / 2) + "\" y=\"" + f(H - 12) + "\" text-anchor=\"middle\">" + svg_escape(opt_.x_label) + "</text>\n";
    // categories
    const double cw = (x1 - x0) / static_cast<double>(std::max<std::size_t>(1, categories_.size()));
    const double bw = std::min(40.0, cw * 0.8 / static_cast<double>(std::max<std::size_t>(1, series_.size())) * 0.7);
    for (std::size_t c = 0; c < categories_.size(); ++c) {
      const double cx = x0 + cw * (static_cast<double>(c) + 0.5);
      o += "<line x1=\"" + f(x0 + cw * static_cast<double>(c + 1)) + "\" x2=\"" + f(x0 + cw * static_cast<double>(c + 1)) + "\" y1=\"" + f(y0) +
           "\" y2=\"" + f(y0 + 5) + "\" stroke=\"#333\"/>";
      o += "<text class=\"category\" x=\"" + f(cx) + "\" y=\"" + f(y0 + 18) + "\" text-anchor=\"middle\">" + svg_escape(categories_[c]) + "</text>\n";
      for (std::size_t s = 0; s < series_.size(); ++s) {
        const auto it = data_.find({categories_[c], series_[s]});
        if (it == data_.end()) continue;
        const std::string col = color_of(s);
        const double x = x_of(c, s);
        const BoxStats b = box_stats(it->second);
        o += "<g class=\"series\" data-series=\"" + svg_escape(series_[s]) + "\" data-category=\"" + svg_escape(categories_[c]) + "\">";
        if (opt_.boxes) {
          o += "<line x1=\"" + f(x) + "\" x2=\"" + f(x) + "\" y1=\"" + f(ax.to_px(b.whisker_lo)) + "\" y2=\"" + f(ax.to_px(b.whisker_hi)) +
               "\" stroke=\"" + col + "\"/>";
          for (double wv : {b.whisker_lo, b.whisker_hi})
            o += "<line x1=\"" + f(x - bw / 4) + "\" x2=\"" + f(x + bw / 4) + "\" y1=\"" + f(ax.to_px(wv)) + "\" y2=\"" + f(ax.to_px(wv)) +
                 "\" stroke=\"" + col + "\"/>";
          const double ytop = ax.to_px(b.q3), ybot = ax.to_px(b.q1);
          o += "<rect x=\"" + f(x - bw / 2) + "\" y=\"" + f(ytop) + "\" width=\"" + f(bw) + "\" height=\"" + f(std::max(0.5, ybot - ytop)) +
               "\" fill=\"" + col + "\" fill-opacity=\"0.25\" stroke=\"" + col + "\"/>";
          o += "<line class=\"median\" x1=\"" + f(x - bw / 2) + "\" x2=\"" + f(x + bw / 2) + "\" y1=\"" + f(ax.to_px(b.median)) + "\" y2=\"" +
               f(ax.to_px(b.median)) + "\" stroke=\"" + col + "\" stroke-width=\"2.5\"/>";
        }
        if (opt_.points) {
          for (std::size_t i = 0; i < it->second.size(); ++i) {
            const double jitter = (static_cast<double>((i * 2654435761u) % 1000) / 1000.0 - 0.5) * bw * 0.8;
            o += "<circle cx=\"" + f(x + jitter) + "\" cy=\"" + f(ax.to_px(it->second[i])) + "\" r=\"2.2\" fill=\"" + col +
                 "\" fill-opacity=\"0.7\"/>";
          }
        }
        o += "</g>\n";
      }
    }
    // legend
    double lx = x0 + 8;
    o += "<g class=\"legend\">";
    for (std::size_t s = 0; s < series_.size(); ++s) {
      o += "<rect x=\"" + f(lx) + "\" y=\"" + f(margin_top - 22) + "\" width=\"12\" height=\"12\" fill=\"" + color_of(s) + "\"/>";
      o += "<text x=\"" + f(lx + 16) + "\" y=\"" + f(margin_top - 12) + "\">" + svg_escape(series_[s]) + "</text>";
      lx += 30 + 7.0 * static_cast<double>(series_[s].size());
    }
    o += "</g>\n</svg>\n";
    return o;
  }

  static constexpr double margin_left = 70, margin_right = 20, margin_top = 58, margin_bottom = 56;  ///< plot margins (px)

 private:
  static void index(std::vector<std::string>& v, const std::string& s) {
    if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
  }
  [[nodiscard]] std::string color_of(std::size_t s) const {
    static const char* palette[] = {"#3b78d8", "#e0782f", "#3f9d4e", "#b3261e", "#7b4fb3", "#8c6d31", "#d45fa0", "#5f6b7a"};
    const auto it = colors_.find(series_[s]);
    return it != colors_.end() ? it->second : palette[s % 8];
  }
  ChartOptions opt_;
  std::vector<std::string> categories_, series_;
  std::map<std::pair<std::string, std::string>, std::vector<double>> data_;
  std::map<std::string, std::string> colors_;
};

}  // namespace plankton::viewer
