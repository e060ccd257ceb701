// SPDX-License-Identifier: MIT
/// @file viewer/isometric.hpp
/// Isometric drawing of a Keva structure (for docs, and for checking a structure file at a glance), as SVG or,
/// through `viewer/raster.hpp`, as PNG: both render the same list of flat-shaded polygons.
///
/// Projection (z up, viewed from the +x +y side, 30 degrees above): u = (x - y) cos 30, v = (x + y) sin 30 - z.
/// Each plank contributes its three visible faces, cut into near-square pieces along their long side and
/// drawn back to front by the depth x + y + z of each piece's centre (the painter's algorithm; the pieces make
/// depth-order errors between neighbouring planks rare and small).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <plankton/core/pose.hpp>
#include <plankton/keva/structure.hpp>

namespace plankton::viewer {

/// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;  ///< channels
  /// "#rrggbb".
  [[nodiscard]] std::string hex() const {
    char s[8];
    std::snprintf(s, sizeof s, "#%02x%02x%02x", r, g, b);
    return s;
  }
  /// Channels multiplied by `k` (clamped).
  [[nodiscard]] Rgb scaled(double k) const noexcept {
    auto c = [k](std::uint8_t x) { return static_cast<std::uint8_t>(std::clamp(std::lround(x * k), 0L, 255L)); };
    return {c(r), c(g), c(b)};
  }
};

/// One filled polygon of a drawing, in pixel coordinates (y down), with the edges to outline.
struct DrawPolygon {
  std::vector<Eigen::Vector2d> points;  ///< convex polygon, pixel coordinates
  Rgb fill;                             ///< fill colour
  std::vector<std::pair<int, int>> outline;  ///< point index pairs drawn as edges
  int plank = -1;                       ///< plank index (-1: the table)
};

/// A drawing: size in pixels and polygons in drawing order.
struct Drawing {
  int width = 0, height = 0;            ///< pixels
  Rgb background{255, 255, 255};        ///< background colour
  Rgb edge{40, 34, 26};                 ///< outline colour
  double edge_width = 1.0;              ///< outline width (px)
  std::vector<DrawPolygon> polygons;    ///< back to front
  std::string title;                    ///< caption (drawn at the top left)
};

/// Options of `isometric_drawing`.
struct IsometricOptions {
  int width = 640;                      ///< image width (px); the height follows the structure's shape
  double margin = 24;                   ///< margin (px)
  bool table = true;                    ///< draw the table surface under the footprint
  bool title = true;                    ///< caption "name (N planks)"
};

/// Isometric projection (u, v) of a point, in metres (v down).
[[nodiscard]] inline Eigen::Vector2d isometric_project(const Vec3& p) noexcept {
  const double c = std::sqrt(3.0) / 2.0;
  return {(p.x() - p.y()) * c, (p.x() + p.y()) * 0.5 - p.z()};
}

/// The isometric drawing of `s`.
[[nodiscard]] inline Drawing isometric_drawing(const keva::Structure& s, const IsometricOptions& opt = {}) {
  Drawing d;
  d.title = opt.title ? s.name + " (" + std::to_string(s.count()) + " planks)" : "";
  struct Piece {
    std::array<Vec3, 4> c;
    double depth;
    Rgb fill;
    std::array<bool, 4> edge;  // edge k joins c[k], c[k+1]
    int plank;
  };
  std::vector<Piece> pieces;
  const Vec3 eye = Vec3(1, 1, 1).normalized();
  const Vec3 light = Vec3(0.35, 0.8, 1.0).normalized();
  static const Rgb wood[] = {{214, 176, 120}, {201, 160, 104}, {224, 190, 138}, {190, 150, 98}};
  const Vec3 h = s.size.half_extents();
  for (std::size_t i = 0; i < s.count(); ++i) {
    const Pose& T = s.planks[i].pose;
    for (int ax = 0; ax < 3; ++ax)
      for (int sg : {-1, 1}) {
        const Vec3 n = T.linear().col(ax) * sg;
        if (n.dot(eye) <= 1e-9) continue;
        const int a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
        // face corners in the plank frame: centre + sg*h[ax]*e_ax +- h[a1] e_a1 +- h[a2] e_a2
        const int along = h[a1] >= h[a2] ? a1 : a2, across = along == a1 ? a2 : a1;
        const int pieces_n = std::max(1, static_cast<int>(std::ceil(h[along] / std::max(h[across], 1e-6) - 1e-9)));
        const double shade = 0.62 + 0.38 * std::max(0.0, n.dot(light));
        const Rgb col = wood[i % 4].scaled(shade);
        for (int k = 0; k < pieces_n; ++k) {
          const double s0 = -h[along] + 2 * h[along] * k / pieces_n, s1 = -h[along] + 2 * h[along] * (k + 1) / pieces_n;
          auto corner = [&](double sa, double sc) {
            Vec3 p = Vec3::Zero();
            p[ax] = sg * h[ax];
            p[along] = sa;
            p[across] = sc;
            return Vec3(T * p);
          };
          Piece pc;
          pc.c = {corner(s0, -h[across]), corner(s1, -h[across]), corner(s1, h[across]), corner(s0, h[across])};
          pc.edge = {true, k == pieces_n - 1, true, k == 0};
          Vec3 m = Vec3::Zero();
          for (const auto& p : pc.c) m += p;
          m /= 4;
          pc.depth = m.dot(eye);
          pc.fill = col;
          pc.plank = static_cast<int>(i);
          pieces.push_back(pc);
        }
      }
  }
  std::stable_sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.depth < b.depth; });
  // fit to the image
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  const keva::Bounds b = s.bounds();
  const double pad = 0.25 * std::max({b.size().x(), b.size().y(), 0.05});
  std::array<Vec3, 4> table{Vec3(b.min.x() - pad, b.min.y() - pad, 0), Vec3(b.max.x() + pad, b.min.y() - pad, 0),
                            Vec3(b.max.x() + pad, b.max.y() + pad, 0), Vec3(b.min.x() - pad, b.max.y() + pad, 0)};
  auto grow = [&](const Vec3& p) {
    const auto q = isometric_project(p);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  for (const auto& pc : pieces)
    for (const auto& p : pc.c) grow(p);
  if (opt.table)
    for (const auto& p : table) grow(p);
  if (pieces.empty() && !opt.table) {
    lo = {0, 0};
    hi = {1, 1};
  }
  const double top = opt.title ? 22.0 : 0.0;
  const double scale = (opt.width - 2 * opt.margin) / std::max(1e-9, hi.x() - lo.x());
  d.width = opt.width;
  d.height = static_cast<int>(std::ceil((hi.y() - lo.y()) * scale + 2 * opt.margin + top));
  auto px = [&](const Vec3& p) {
    const auto q = isometric_project(p);
    return Eigen::Vector2d(opt.margin + (q.x() - lo.x()) * scale, opt.margin + top + (q.y() - lo.y()) * scale);
  };
  if (opt.table) {
    DrawPolygon t;
    for (const auto& p : table) t.points.push_back(px(p));
    t.fill = {226, 230, 236};
    d.polygons.push_back(std::move(t));
  }
  for (const auto& pc : pieces) {
    DrawPolygon p;
    for (const auto& c : pc.c) p.points.push_back(px(c));
    p.fill = pc.fill;
    p.plank = pc.plank;
    for (int k = 0; k < 4; ++k)
      if (pc.edge[static_cast<std::size_t>(k)]) p.outline.emplace_back(k, (k + 1) % 4);
    d.polygons.push_back(std::move(p));
  }
  d.edge_width = std::clamp(scale * 0.0006, 0.6, 2.0);
  return d;
}

/// The drawing as an SVG document.
[[nodiscard]] inline std::string drawing_svg(const Drawing& d) {
  auto f = [](double v) {
    char b[24];
    std::snprintf(b, sizeof b, "%.2f", v);
    return std::string(b);
  };
  auto esc = [](const std::string& s) {
    std::string o;
    for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
    return o;
  };
  std::string o = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(d.width) + "\" height=\"" +
                  std::to_string(d.height) + "\" viewBox=\"0 0 " + std::to_string(d.width) + " " + std::to_string(d.height) + "\">\n";
  o += "<title>" + esc(d.title) + "</title>\n<rect width=\"100%\" height=\"100%\" fill=\"" + d.background.hex() + "\"/>\n";
  for (const auto& p : d.polygons) {
    o += "<polygon points=\"";
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      if (k) o += ' ';
      o += f(p.points[k].x());
      o += ',';
      o += f(p.points[k].y());
    }
    // the fill's own colour as a hairline stroke hides the seams between the pieces of one face
    o += "\" fill=\"" + p.fill.hex() + "\" stroke=\"" + p.fill.hex() + "\" stroke-width=\"0.6\" stroke-linejoin=\"round\"";
    if (p.plank >= 0) o += " data-plank=\"" + std::to_string(p.plank) + "\"";
    o += "/>";
    if (!p.outline.empty()) {
      o += "<path d=\"";
      for (const auto& [a, b] : p.outline) {
        const auto& pa = p.points[static_cast<std::size_t>(a)];
        const auto& pb = p.points[static_cast<std::size_t>(b)];
        o += 'M';
        o += f(pa.x());
        o += ' ';
        o += f(pa.y());
        o += 'L';
        o += f(pb.x());
        o += ' ';
        o += f(pb.y());
      }
      o += "\" stroke=\"" + d.edge.hex() + "\" stroke-width=\"" + f(d.edge_width) + "\" stroke-linecap=\"round\" fill=\"none\"/>";
    }
    o += "\n";
  }
  if (!d.title.empty())
    o += "<text x=\"10\" y=\"18\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"14\" fill=\"#333\">" +
         esc(d.title) + "</text>\n";
  o += "</svg>\n";
  return o;
}

}  // namespace plankton::viewer
