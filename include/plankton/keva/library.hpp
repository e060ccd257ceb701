// SPDX-License-Identifier: MIT
/// @file keva/library.hpp
/// The parametric structure library, addressable by name with parameters: `tower:12`, `pi`, `double-pi`,
/// `triple-pi`, `spiral-tower:24:7.5deg`, `bridge:11`, `wall:3:4`, `house`, `stairs:4`, `pyramid:3`.
/// Each builder places planks exactly (settled, resting on z = 0); docs/keva.md sketches them.
#pragma once

#include <plankton/core/error.hpp>
#include <plankton/keva/structure.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace plankton::keva {

/// One library entry: name, parameter syntax, summary.
struct LibraryEntry {
  std::string name;       ///< e.g. "tower"
  std::string syntax;     ///< e.g. "tower[:N]"
  std::string summary;    ///< one line
};

/// All library entries, in documentation order.
[[nodiscard]] inline const std::vector<LibraryEntry>& library_entries() {
  static const std::vector<LibraryEntry> e{
      {"tower", "tower[:N]", "log-cabin tower of sideways pairs, N planks (default 12, lab tower)"},
      {"pi", "pi", "two vertical legs and a horizontal top (3 planks)"},
      {"double-pi", "double-pi", "a pi on a pi (6 planks)"},
      {"triple-pi", "triple-pi", "three stacked pis (9 planks)"},
      {"spiral-tower", "spiral-tower[:N[:ANGLEdeg]]", "sideways pairs, each layer turned 90 deg + ANGLE (default 24, 7.5deg)"},
      {"bridge", "bridge[:N]", "sideways corbel bridge: two stepped piers and a top plank, N odd (default 11)"},
      {"wall", "wall[:W[:H]]", "wall of sideways planks end to end, W per row, H rows, rows staggered by 1/3 (default 3:4)"},
      {"house", "house", "four vertical posts, two beams, three roof planks, a ridge (10 planks)"},
      {"stairs", "stairs[:N]", "N steps of flat planks, step k is k planks high (default 4: 10 planks)"},
      {"pyramid", "pyramid[:N]", "crossed sideways levels of N, N-1, ..., 1 planks (N <= 4, default 3)"},
  };
  return e;
}

namespace detail {

[[noreturn]] inline void library_error(const std::string& spec, const std::string& id, const std::string& what) {
  std::string valid;
  for (const auto& e : library_entries()) valid += (valid.empty() ? "" : ", ") + e.syntax;
  ::plankton::detail::throw_input_error(id, SourceLocation{"", 0, 0, spec}, what + " (valid: " + valid + ")");
}

inline std::vector<std::string> split_spec(std::string_view s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ':') out.push_back(cur), cur.clear();
    else cur += c;
  }
  out.push_back(cur);
  return out;
}

inline long parse_count(const std::string& spec, const std::string& v, long lo, long hi) {
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || n < lo || n > hi)
    library_error(spec, "plankton.keva.library.bad_parameter",
                  "parameter '" + v + "' of '" + spec + "' must be an integer in [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
  return n;
}

constexpr double kPi = 3.14159265358979323846;

/// "p<k>" (snprintf: GCC 12 warns falsely on `"p" + std::to_string(k)` under -O2).
inline std::string pid(int k) {
  char b[24];
  std::snprintf(b, sizeof b, "p%d", k);
  return b;
}

}  // namespace detail

/// Log-cabin tower: layer k holds two parallel sideways planks 90 mm apart, turned 90 deg from layer k-1
/// (an odd N ends with one plank centred on top).
[[nodiscard]] inline Structure make_tower(int n, const PlankSize& P = {}, double turn = 0.5 * detail::kPi,
                                          double separation = 0.09, const std::string& name = "tower") {
  Structure s;
  s.name = name;
  s.size = P;
  for (int k = 0; 2 * k < n; ++k) {
    const double yaw = k * turn;
    const Vec3 across(-std::sin(yaw), std::cos(yaw), 0);
    const double z = P.width / 2 + k * P.width;
    const bool single = 2 * k + 1 == n;
    for (int j = 0; j < (single ? 1 : 2); ++j) {
      const double off = single ? 0.0 : (j == 0 ? -0.5 : 0.5) * separation;
      s.add(detail::pid(2 * k + j + 1), Orientation::sideways, yaw, across * off + Vec3(0, 0, z));
    }
  }
  return s;
}

/// Pi structures: `storeys` pis stacked (legs vertical, 77.5 mm apart as in the lab's file, top horizontal).
[[nodiscard]] inline Structure make_pi(int storeys, const PlankSize& P = {}, const std::string& name = "pi") {
  Structure s;
  s.name = name;
  s.size = P;
  const double d = 0.0775;
  double z0 = 0;
  int id = 1;
  for (int k = 0; k < storeys; ++k) {
    for (double y : {-d / 2, d / 2})
      s.add(detail::pid(id++), Orientation::vertical, 0.5 * detail::kPi, Vec3(0, y, z0 + P.length / 2));
    s.add(detail::pid(id++), Orientation::horizontal, 0.5 * detail::kPi, Vec3(0, 0, z0 + P.length + P.thickness / 2));
    z0 += P.length + P.thickness;
  }
  return s;
}

/// Corbel bridge of sideways planks along y: two piers of (n-1)/2 planks, each step 15 mm further in,
/// and one top plank that overlaps each pier's top plank by a third of its length.
[[nodiscard]] inline Structure make_bridge(int n, const PlankSize& P = {}, double step = 0.015) {
  Structure s;
  s.name = "bridge:" + std::to_string(n);
  s.size = P;
  const int k = (n - 1) / 2;
  const double gap = P.length / 3;  // between the inner ends of the piers' top planks
  const double top_centre = gap / 2 + P.length / 2;  // |y| of each pier's top plank
  int id = 1;
  for (int l = 0; l < k; ++l) {
    const double y = top_centre + (k - 1 - l) * step;
    const double z = P.width / 2 + l * P.width;
    s.add(detail::pid(id++), Orientation::sideways, 0.5 * detail::kPi, Vec3(0, -y, z));
    s.add(detail::pid(id++), Orientation::sideways, 0.5 * detail::kPi, Vec3(0, y, z));
  }
  s.add(detail::pid(id), Orientation::sideways, 0.5 * detail::kPi, Vec3(0, 0, P.width / 2 + k * P.width));
  return s;
}

/// Wall of sideways planks end to end along x: W per row, H rows, odd rows shifted by a third of a length.
[[nodiscard]] inline Structure make_wall(int w, int h, const PlankSize& P = {}) {
  Structure s;
  s.name = "wall:" + std::to_string(w) + ":" + std::to_string(h);
  s.size = P;
  int id = 1;
  for (int r = 0; r < h; ++r) {
    const double shift = (r % 2) ? P.length / 3 : 0.0;
    for (int c = 0; c < w; ++c)
      s.add(detail::pid(id++), Orientation::sideways, 0.0,
            Vec3((c - 0.5 * (w - 1)) * P.length + shift, 0, P.width / 2 + r * P.width));
  }
  return s;
}

/// House: four vertical posts, two horizontal beams (each on two posts), three roof planks across the beams,
/// a sideways ridge plank on the middle roof plank.
[[nodiscard]] inline Structure make_house(const PlankSize& P = {}) {
  Structure s;
  s.name = "house";
  s.size = P;
  const double dx = 0.04, dy = 0.0775 / 2;
  int id = 1;
  for (double x : {-dx, dx})
    for (double y : {-dy, dy}) s.add(detail::pid(id++), Orientation::vertical, 0.5 * detail::kPi, Vec3(x, y, P.length / 2));
  for (double x : {-dx, dx})
    s.add(detail::pid(id++), Orientation::horizontal, 0.5 * detail::kPi, Vec3(x, 0, P.length + P.thickness / 2));
  const double zr = P.length + P.thickness + P.thickness / 2;
  for (int k = -1; k <= 1; ++k)
    s.add(detail::pid(id++), Orientation::horizontal, 0.0, Vec3(0, k * (P.width + 0.002), zr));
  s.add(detail::pid(id), Orientation::sideways, 0.0, Vec3(0, 0, zr + P.thickness / 2 + P.width / 2));
  return s;
}

/// Stairs: N columns of flat planks (length along y) side by side along x, column k is k + 1 planks high.
[[nodiscard]] inline Structure make_stairs(int n, const PlankSize& P = {}) {
  Structure s;
  s.name = "stairs:" + std::to_string(n);
  s.size = P;
  int id = 1;
  for (int c = 0; c < n; ++c)
    for (int h = 0; h <= c; ++h)
      s.add(detail::pid(id++), Orientation::horizontal, 0.5 * detail::kPi,
            Vec3((c - 0.5 * (n - 1)) * (P.width + 0.001), 0, P.thickness / 2 + h * P.thickness));
  return s;
}

/// Pyramid: level l holds N - l parallel sideways planks, crossing the level below (turned 90 deg).
[[nodiscard]] inline Structure make_pyramid(int n, const PlankSize& P = {}) {
  Structure s;
  s.name = "pyramid:" + std::to_string(n);
  s.size = P;
  const double pitch = n > 1 ? std::min(0.05, (P.length - 2 * P.thickness) / (n - 1)) : 0.0;
  int id = 1;
  for (int l = 0; l < n; ++l) {
    const int m = n - l;
    const double yaw = (l % 2) ? 0.5 * detail::kPi : 0.0;
    const Vec3 across(-std::sin(yaw), std::cos(yaw), 0);
    for (int k = 0; k < m; ++k)
      s.add(detail::pid(id++), Orientation::sideways, yaw,
            across * ((k - 0.5 * (m - 1)) * pitch) + Vec3(0, 0, P.width / 2 + l * P.width));
  }
  return s;
}

/// Build a library structure from its spec ("tower:12", "spiral-tower:24:7.5deg", ...); throws
/// `plankton.keva.library.unknown` (listing the valid names) or `plankton.keva.library.bad_parameter`.
[[nodiscard]] inline Structure make_structure(std::string_view spec, const PlankSize& P = {}) {
  const std::string sp(spec);
  const auto parts = detail::split_spec(spec);
  const std::string& name = parts[0];
  auto max_params = [&](std::size_t k) {
    if (parts.size() > k + 1)
      detail::library_error(sp, "plankton.keva.library.bad_parameter",
                            "'" + name + "' takes at most " + std::to_string(k) + " parameter(s)");
  };
  auto count = [&](std::size_t i, long def, long lo, long hi) {
    return static_cast<int>(parts.size() > i ? detail::parse_count(sp, parts[i], lo, hi) : def);
  };
  Structure s;
  if (name == "tower") {
    max_params(1);
    const int n = count(1, 12, 1, 1000);
    s = make_tower(n, P, 0.5 * detail::kPi, 0.09, "tower:" + std::to_string(n));
  } else if (name == "pi" || name == "double-pi" || name == "triple-pi") {
    max_params(0);
    s = make_pi(name == "pi" ? 1 : (name == "double-pi" ? 2 : 3), P, name);
  } else if (name == "spiral-tower") {
    max_params(2);
    const int n = count(1, 24, 1, 1000);
    double step = 7.5;
    if (parts.size() > 2) {
      std::string a = parts[2];
      if (a.size() > 3 && a.substr(a.size() - 3) == "deg") a = a.substr(0, a.size() - 3);
      char* end = nullptr;
      step = std::strtod(a.c_str(), &end);
      if (a.empty() || *end != '\0' || !(step > -45 && step < 45))
        detail::library_error(sp, "plankton.keva.library.bad_parameter",
                              "angle '" + parts[2] + "' must be degrees in (-45, 45), e.g. 7.5deg");
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "spiral-tower:%d:%gdeg", n, step);
    s = make_tower(n, P, (90.0 + step) * detail::kPi / 180.0, 0.05, buf);
  } else if (name == "bridge") {
    max_params(1);
    const int n = count(1, 11, 3, 41);
    if (n % 2 == 0) detail::library_error(sp, "plankton.keva.library.bad_parameter", "a bridge needs an odd plank count");
    s = make_bridge(n, P);
  } else if (name == "wall") {
    max_params(2);
    s = make_wall(count(1, 3, 1, 100), count(2, 4, 1, 100), P);
  } else if (name == "house") {
    max_params(0);
    s = make_house(P);
  } else if (name == "stairs") {
    max_params(1);
    s = make_stairs(count(1, 4, 1, 20), P);
  } else if (name == "pyramid") {
    max_params(1);
    s = make_pyramid(count(1, 3, 1, 4), P);
  } else {
    detail::library_error(sp, "plankton.keva.library.unknown", "unknown structure '" + name + "'");
  }
  return s;
}

/// True if `spec` names a library structure (its part before the first ':').
[[nodiscard]] inline bool is_library_name(std::string_view spec) {
  const std::string name(spec.substr(0, spec.find(':')));
  for (const auto& e : library_entries())
    if (e.name == name) return true;
  return false;
}

}  // namespace plankton::keva
