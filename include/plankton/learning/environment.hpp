// SPDX-License-Identifier: MIT
/// @file learning/environment.hpp
/// 2-D workspaces with axis-aligned rectangular obstacles and a rectangular SE(2) robot, a seeded
/// generator of narrow-passage families (walls with gaps, rooms and doors, corridors through a block,
/// random clutter) and JSON save/load. The workspace is [0, width] x [0, height] (metres, y up).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <plankton/core/error.hpp>
#include <plankton/core/random.hpp>
#include <plankton/learning/detail/json.hpp>

namespace plankton::learning {

/// An axis-aligned rectangle [x0, x1] x [y0, y1].
struct Rect {
  double x0 = 0.0;  ///< left
  double y0 = 0.0;  ///< bottom
  double x1 = 0.0;  ///< right
  double y1 = 0.0;  ///< top
  /// Area (0 for degenerate rectangles).
  [[nodiscard]] double area() const noexcept { return std::max(0.0, x1 - x0) * std::max(0.0, y1 - y0); }
  /// True when the closed rectangles overlap with positive area.
  [[nodiscard]] bool overlaps(const Rect& o) const noexcept {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
  /// True when (x, y) lies inside (closed).
  [[nodiscard]] bool contains(double x, double y) const noexcept { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  /// Equality (exact).
  friend bool operator==(const Rect&, const Rect&) = default;
};

/// The family an environment was drawn from.
enum class EnvironmentKind : std::uint8_t {
  wall_gap,   ///< one or two walls across the workspace, each with one narrow gap
  rooms,      ///< four rooms separated by a cross of walls with narrow doors
  corridor,   ///< a thick block across the workspace with a narrow corridor through it
  clutter,    ///< random rectangles (mostly wide passages)
};

/// Stable lowercase name ("wall_gap", "rooms", "corridor", "clutter").
[[nodiscard]] constexpr std::string_view to_string(EnvironmentKind k) noexcept {
  switch (k) {
    case EnvironmentKind::wall_gap: return "wall_gap";
    case EnvironmentKind::rooms: return "rooms";
    case EnvironmentKind::corridor: return "corridor";
    case EnvironmentKind::clutter: return "clutter";
  }
  return "unknown";
}

/// Parse a kind name; false when unknown.
[[nodiscard]] inline bool parse_kind(std::string_view s, EnvironmentKind& out) noexcept {
  for (auto k : {EnvironmentKind::wall_gap, EnvironmentKind::rooms, EnvironmentKind::corridor, EnvironmentKind::clutter})
    if (to_string(k) == s) {
      out = k;
      return true;
    }
  return false;
}

/// A rectangular rigid robot moving in the plane (configuration x, y, theta; the centre is the origin).
struct RectRobot {
  double length = 0.8;  ///< extent along the robot's x axis (metres)
  double width = 0.3;   ///< extent along the robot's y axis (metres)
  /// Equality (exact).
  friend bool operator==(const RectRobot&, const RectRobot&) = default;
};

/// A workspace: bounds, obstacles and the robot that moves in it.
struct Environment {
  std::string name = "env";                      ///< label (file stem)
  EnvironmentKind kind = EnvironmentKind::clutter;  ///< generator family
  std::uint64_t seed = 0;                        ///< generator seed (0 for hand-made environments)
  double width = 10.0;                           ///< workspace x extent
  double height = 10.0;                          ///< workspace y extent
  RectRobot robot{};                             ///< the robot
  std::vector<Rect> obstacles;                   ///< obstacles (may overlap, may touch the border)
  /// Equality (exact).
  friend bool operator==(const Environment&, const Environment&) = default;
};

/// Settings of generate_environment(); lengths in metres.
struct GeneratorSettings {
  double size = 10.0;         ///< square workspace side
  double gap_min = 0.42;      ///< narrowest passage (must exceed the robot width)
  double gap_max = 0.6;       ///< widest narrow passage
  double wall_min = 0.3;      ///< thinnest wall
  double wall_max = 0.6;      ///< thickest wall
  RectRobot robot{};          ///< robot placed in the environment
  int clutter_min = 6;        ///< clutter: fewest rectangles
  int clutter_max = 12;       ///< clutter: most rectangles
};

namespace detail {
// A wall from `a` to `b` along one axis at position `pos` with thickness `t`, with openings
// [gap_lo_k, gap_hi_k] cut out. vertical = wall parallel to y.
inline void add_wall(std::vector<Rect>& out, bool vertical, double pos, double t, double a, double b,
                     std::vector<std::pair<double, double>> gaps) {
  std::sort(gaps.begin(), gaps.end());
  double cur = a;
  auto emit = [&](double lo, double hi) {
    if (hi - lo <= 1e-9) return;
    if (vertical)
      out.push_back({pos - t / 2, lo, pos + t / 2, hi});
    else
      out.push_back({lo, pos - t / 2, hi, pos + t / 2});
  };
  for (const auto& [glo, ghi] : gaps) {
    emit(cur, glo);
    cur = std::max(cur, ghi);
  }
  emit(cur, b);
}
}  // namespace detail

/// Draw an environment of family `kind` from `seed` (same seed, same environment on every platform).
[[nodiscard]] inline Environment generate_environment(EnvironmentKind kind, std::uint64_t seed,
                                                      const GeneratorSettings& gs = {}) {
  Rng rng(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(kind) + 1);
  Environment env;
  env.kind = kind;
  env.seed = seed;
  env.width = env.height = gs.size;
  env.robot = gs.robot;
  env.name = std::string(to_string(kind)) + "_" + std::to_string(seed);
  const double S = gs.size;
  auto gap = [&] { return rng.uniform(gs.gap_min, gs.gap_max); };
  auto wall = [&] { return rng.uniform(gs.wall_min, gs.wall_max); };
  switch (kind) {
    case EnvironmentKind::wall_gap: {
      const int walls = 1 + static_cast<int>(rng.below(2));
      const bool vertical = rng.bernoulli(0.5);
      for (int w = 0; w < walls; ++w) {
        const double pos = walls == 1 ? rng.uniform(0.35 * S, 0.65 * S)
                                      : (w == 0 ? rng.uniform(0.25 * S, 0.4 * S) : rng.uniform(0.6 * S, 0.75 * S));
        const double g = gap();
        const double c = rng.uniform(0.15 * S, 0.85 * S);
        detail::add_wall(env.obstacles, vertical, pos, wall(), 0.0, S, {{c - g / 2, c + g / 2}});
      }
      break;
    }
    case EnvironmentKind::rooms: {
      const double px = rng.uniform(0.35 * S, 0.65 * S), py = rng.uniform(0.35 * S, 0.65 * S);
      const double tx = wall(), ty = wall();
      // vertical wall x = px: doors below and above py; horizontal wall y = py: doors left and right of px
      auto door = [&](double lo, double hi) {
        const double g = gap();
        const double c = rng.uniform(lo + 0.5 + g / 2, hi - 0.5 - g / 2);
        return std::pair<double, double>{c - g / 2, c + g / 2};
      };
      std::vector<std::pair<double, double>> vg{door(0.0, py - ty / 2), door(py + ty / 2, S)};
      std::vector<std::pair<double, double>> hg{door(0.0, px - tx / 2), door(px + tx / 2, S)};
      // close one of the four doors at random (rooms stay connected through the other three)
      const auto closed = rng.below(4);
      if (closed < 2) vg.erase(vg.begin() + static_cast<std::ptrdiff_t>(closed));
      else hg.erase(hg.begin() + static_cast<std::ptrdiff_t>(closed - 2));
      detail::add_wall(env.obstacles, true, px, tx, 0.0, S, vg);
      detail::add_wall(env.obstacles, false, py, ty, 0.0, S, hg);
      break;
    }
    case EnvironmentKind::corridor: {
      const bool vertical = rng.bernoulli(0.5);
      const double thick = rng.uniform(0.15 * S, 0.3 * S);
      const double pos = rng.uniform(0.35 * S, 0.65 * S);
      const double g = gap();
      const double c = rng.uniform(0.2 * S, 0.8 * S);
      detail::add_wall(env.obstacles, vertical, pos, thick, 0.0, S, {{c - g / 2, c + g / 2}});
      break;
    }
    case EnvironmentKind::clutter: {
      const int n = static_cast<int>(rng.integer(gs.clutter_min, gs.clutter_max));
      for (int k = 0; k < n; ++k) {
        const double w = rng.uniform(0.05 * S, 0.2 * S), h = rng.uniform(0.05 * S, 0.2 * S);
        const double x = rng.uniform(0.0, S - w), y = rng.uniform(0.0, S - h);
        env.obstacles.push_back({x, y, x + w, y + h});
      }
      break;
    }
  }
  return env;
}

/// The environment as JSON: {"name", "kind", "seed", "width", "height", "robot": {"length", "width"},
/// "obstacles": [[x0, y0, x1, y1], ...]}.
[[nodiscard]] inline std::string to_json(const Environment& env) {
  using detail::json_number;
  std::ostringstream os;
  os << "{\n  \"name\": " << detail::json_quote(env.name) << ",\n  \"kind\": \"" << to_string(env.kind)
     << "\",\n  \"seed\": " << env.seed << ",\n  \"width\": " << json_number(env.width)
     << ",\n  \"height\": " << json_number(env.height) << ",\n  \"robot\": {\"length\": "
     << json_number(env.robot.length) << ", \"width\": " << json_number(env.robot.width)
     << "},\n  \"obstacles\": [";
  for (std::size_t i = 0; i < env.obstacles.size(); ++i) {
    const Rect& r = env.obstacles[i];
    os << (i ? ",\n    [" : "\n    [") << json_number(r.x0) << ", " << json_number(r.y0) << ", "
       << json_number(r.x1) << ", " << json_number(r.y1) << "]";
  }
  os << (env.obstacles.empty() ? "]\n}\n" : "\n  ]\n}\n");
  return os.str();
}

/// Parse an environment from JSON text (`file` names it in errors).
/// @throws InputError `plankton.learning.json.syntax` (malformed JSON) or `plankton.learning.env.field`
/// (missing/wrong field, with the field path and line/column).
[[nodiscard]] inline Environment environment_from_json(const std::string& text, const std::string& file = "<string>") {
  const detail::JsonValue root = detail::parse_json(text, file);
  using T = detail::JsonValue::Type;
  auto bad = [&](const detail::JsonValue& v, const std::string& field, const std::string& msg) {
    plankton::detail::throw_input_error("plankton.learning.env.field", {file, v.line, v.column, field}, msg);
  };
  if (root.type != T::object) bad(root, "", "expected a JSON object");
  auto number = [&](const detail::JsonValue& obj, const std::string& key, const std::string& path, bool required,
                    double dflt) {
    const detail::JsonValue* v = obj.find(key);
    if (!v) {
      if (required) bad(obj, path, "missing field '" + key + "'");
      return dflt;
    }
    if (v->type != T::number || !std::isfinite(v->number)) bad(*v, path, "expected a finite number");
    return v->number;
  };
  Environment env;
  if (const auto* n = root.find("name")) {
    if (n->type != T::string) bad(*n, "name", "expected a string");
    env.name = n->string;
  }
  if (const auto* k = root.find("kind")) {
    if (k->type != T::string || !parse_kind(k->string, env.kind))
      bad(*k, "kind", "expected one of wall_gap, rooms, corridor, clutter");
  }
  env.seed = static_cast<std::uint64_t>(std::max(0.0, number(root, "seed", "seed", false, 0.0)));
  env.width = number(root, "width", "width", true, 0.0);
  env.height = number(root, "height", "height", true, 0.0);
  if (!(env.width > 0) || !(env.height > 0)) bad(root, "width", "width and height must be > 0");
  if (const auto* r = root.find("robot")) {
    if (r->type != T::object) bad(*r, "robot", "expected an object {\"length\", \"width\"}");
    env.robot.length = number(*r, "length", "robot.length", true, 0.0);
    env.robot.width = number(*r, "width", "robot.width", true, 0.0);
    if (!(env.robot.length > 0) || !(env.robot.width > 0)) bad(*r, "robot", "robot length and width must be > 0");
  }
  const auto* obs = root.find("obstacles");
  if (!obs) bad(root, "obstacles", "missing field 'obstacles'");
  if (obs->type != T::array) bad(*obs, "obstacles", "expected an array of [x0, y0, x1, y1]");
  for (std::size_t i = 0; i < obs->array.size(); ++i) {
    const auto& o = obs->array[i];
    const std::string path = "obstacles[" + std::to_string(i) + "]";
    if (o.type != T::array || o.array.size() != 4) bad(o, path, "expected [x0, y0, x1, y1]");
    double c[4];
    for (int k = 0; k < 4; ++k) {
      const auto& e = o.array[static_cast<std::size_t>(k)];
      if (e.type != T::number || !std::isfinite(e.number)) bad(e, path, "expected four finite numbers");
      c[k] = e.number;
    }
    if (!(c[0] < c[2]) || !(c[1] < c[3])) bad(o, path, "expected x0 < x1 and y0 < y1");
    env.obstacles.push_back({c[0], c[1], c[2], c[3]});
  }
  return env;
}

/// Write `env` as JSON to `path`.
/// @throws InputError `plankton.learning.io` when the file cannot be written.
inline void save_environment(const Environment& env, const std::string& path) {
  std::ofstream f(path);
  if (!f) plankton::detail::throw_input_error("plankton.learning.io", {path, 0, 0, ""}, "cannot write file");
  f << to_json(env);
}

/// Read an environment JSON file.
/// @throws InputError `plankton.learning.io` (unreadable) or the ids of environment_from_json().
[[nodiscard]] inline Environment load_environment(const std::string& path) {
  std::ifstream f(path);
  if (!f) plankton::detail::throw_input_error("plankton.learning.io", {path, 0, 0, ""}, "cannot read file");
  std::stringstream ss;
  ss << f.rdbuf();
  return environment_from_json(ss.str(), path);
}

}  // namespace plankton::learning
