// SPDX-License-Identifier: MIT
/// @file kinematics/urdf.hpp
/// Runtime URDF loader (pugixml; compiled only with `PLANKTON_WITH_URDF`, i.e. when linking `plankton::urdf`):
/// builds a `SerialChain<Eigen::Dynamic>` from the joints on the path between a base and a tip link, for robots
/// plankton has no compiled model of. Collision `box`/`cylinder`/`sphere` geometry on the path links becomes
/// `Shape`s (meshes are skipped). Bad input throws `InputError` with ids `plankton.kinematics.urdf.*` and a
/// `file:line:col (element/attribute)` location.
#pragma once

#ifdef PLANKTON_WITH_URDF

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include <plankton/core/error.hpp>
#include <plankton/kinematics/serial_chain.hpp>

namespace plankton::kinematics {

/// Options of the URDF loader.
struct UrdfOptions {
  double continuous_range = std::numbers::pi;  ///< continuous joints get [-range, range] for planning
  Pose tcp_offset = Pose::Identity();           ///< TCP in the tip link frame
  bool collision_shapes = true;                 ///< read box/cylinder/sphere collision geometry of path links
};

namespace detail {

/// 1-based line and column of a byte offset in `text`.
inline SourceLocation urdf_location(const std::string& file, const std::string& text, std::ptrdiff_t offset,
                                    std::string field) {
  SourceLocation loc{file, 1, 1, std::move(field)};
  if (offset < 0) {
    loc.line = 0;
    loc.column = 0;
    return loc;
  }
  for (std::ptrdiff_t i = 0; i < offset && i < static_cast<std::ptrdiff_t>(text.size()); ++i) {
    if (text[static_cast<std::size_t>(i)] == '\n') {
      ++loc.line;
      loc.column = 1;
    } else {
      ++loc.column;
    }
  }
  return loc;
}

/// Reads elements of one URDF document, throwing located errors.
class UrdfReader {
 public:
  UrdfReader(std::string file, const std::string& text) : file_(std::move(file)), text_(text) {}
  [[noreturn]] void fail(const std::string& what, const pugi::xml_node& n, const std::string& field,
                         const std::string& msg) const {
    ::plankton::detail::throw_input_error("plankton.kinematics.urdf." + what, urdf_location(file_, text_, n.offset_debug(), field), msg);
  }
  [[nodiscard]] std::string attr(const pugi::xml_node& n, const char* name, const std::string& ctx) const {
    const pugi::xml_attribute a = n.attribute(name);
    if (!a) fail("missing_attribute", n, ctx + "/@" + name, "<" + std::string(n.name()) + "> needs attribute '" + name + "'");
    return a.value();
  }
  [[nodiscard]] double number(const pugi::xml_node& n, const char* name, double def, const std::string& ctx) const {
    const pugi::xml_attribute a = n.attribute(name);
    if (!a) return def;
    return parse(a.value(), n, ctx + "/@" + name);
  }
  [[nodiscard]] double parse(const std::string& s, const pugi::xml_node& n, const std::string& field) const {
    const char* b = s.c_str();
    char* e = nullptr;
    const double v = std::strtod(b, &e);
    while (e && (*e == ' ' || *e == '\t' || *e == '\n' || *e == '\r')) ++e;
    if (e == b || (e && *e != '\0') || !std::isfinite(v))
      fail("bad_number", n, field, "'" + s + "' is not a finite number");
    return v;
  }
  [[nodiscard]] Vec3 vec3(const pugi::xml_node& n, const char* name, const Vec3& def, const std::string& ctx) const {
    const pugi::xml_attribute a = n.attribute(name);
    if (!a) return def;
    std::istringstream is(a.value());
    std::vector<std::string> tok;
    for (std::string t; is >> t;) tok.push_back(t);
    if (tok.size() != 3)
      fail("bad_vector", n, ctx + "/@" + name, "'" + std::string(a.value()) + "' must be three numbers");
    return Vec3(parse(tok[0], n, ctx + "/@" + name), parse(tok[1], n, ctx + "/@" + name),
                parse(tok[2], n, ctx + "/@" + name));
  }
  [[nodiscard]] Pose origin(const pugi::xml_node& parent, const std::string& ctx) const {
    const pugi::xml_node o = parent.child("origin");
    if (!o) return Pose::Identity();
    return pose_from_xyz_rpy(vec3(o, "xyz", Vec3::Zero(), ctx + "/origin"), vec3(o, "rpy", Vec3::Zero(), ctx + "/origin"));
  }

 private:
  std::string file_;
  const std::string& text_;
};

}  // namespace detail

/// Build the chain `base` -> `tip` from URDF text (`file` names it in errors).
[[nodiscard]] inline SerialChain<Eigen::Dynamic> parse_urdf(const std::string& text, const std::string& base,
                                                            const std::string& tip, const UrdfOptions& opt = {},
                                                            const std::string& file = "<string>") {
  pugi::xml_document doc;
  const pugi::xml_parse_result pr = doc.load_buffer(text.data(), text.size());
  if (!pr)
    ::plankton::detail::throw_input_error("plankton.kinematics.urdf.xml", detail::urdf_location(file, text, pr.offset, ""),
                              std::string("malformed XML: ") + pr.description());
  const detail::UrdfReader rd(file, text);
  const pugi::xml_node robot = doc.child("robot");
  if (!robot)
    ::plankton::detail::throw_input_error("plankton.kinematics.urdf.no_robot", detail::urdf_location(file, text, 0, "robot"),
                              "the document has no <robot> root element");
  // Links (for existence checks and collision geometry) and joints by child link.
  std::vector<pugi::xml_node> links, joints;
  for (pugi::xml_node l : robot.children("link")) {
    (void)rd.attr(l, "name", "link");
    links.push_back(l);
  }
  for (pugi::xml_node j : robot.children("joint")) joints.push_back(j);
  auto find_link = [&](const std::string& n) -> pugi::xml_node {
    for (const auto& l : links)
      if (n == l.attribute("name").value()) return l;
    return {};
  };
  if (!find_link(base))
    ::plankton::detail::throw_input_error("plankton.kinematics.urdf.unknown_link", {file, 0, 0, "base"},
                              "base link '" + base + "' is not in the URDF");
  if (!find_link(tip))
    ::plankton::detail::throw_input_error("plankton.kinematics.urdf.unknown_link", {file, 0, 0, "tip"},
                              "tip link '" + tip + "' is not in the URDF");
  // Walk from the tip up to the base.
  std::vector<pugi::xml_node> path;
  std::string cur = tip;
  while (cur != base) {
    pugi::xml_node found;
    for (const auto& j : joints) {
      const pugi::xml_node c = j.child("child");
      if (!c) rd.fail("missing_element", j, "joint/child", "<joint> needs a <child> element");
      if (rd.attr(c, "link", "joint/child") == cur) {
        found = j;
        break;
      }
    }
    if (!found)
      ::plankton::detail::throw_input_error("plankton.kinematics.urdf.no_path", {file, 0, 0, "tip"},
                                "link '" + tip + "' is not below '" + base + "' (no joint has child '" + cur + "')");
    if (path.size() > joints.size()) rd.fail("cycle", found, "joint", "the joint graph has a cycle");
    path.push_back(found);
    const pugi::xml_node p = found.child("parent");
    if (!p) rd.fail("missing_element", found, "joint/parent", "<joint> needs a <parent> element");
    cur = rd.attr(p, "link", "joint/parent");
  }
  std::reverse(path.begin(), path.end());

  ChainSpec spec;
  spec.base = base;
  spec.tcp_link = tip;
  spec.tcp_offset = opt.tcp_offset;
  for (const auto& j : path) {
    JointSpec js;
    js.name = rd.attr(j, "name", "joint");
    const std::string ctx = "joint[" + js.name + "]";
    const std::string type = rd.attr(j, "type", ctx);
    if (type == "fixed") js.type = JointType::fixed;
    else if (type == "revolute") js.type = JointType::revolute;
    else if (type == "continuous") js.type = JointType::continuous;
    else if (type == "prismatic") js.type = JointType::prismatic;
    else
      rd.fail("unsupported_joint_type", j, ctx + "/@type",
              "joint type '" + type + "' is not supported (fixed, revolute, continuous, prismatic)");
    js.parent = rd.attr(j.child("parent"), "link", ctx + "/parent");
    js.child = rd.attr(j.child("child"), "link", ctx + "/child");
    js.origin = rd.origin(j, ctx);
    if (js.type != JointType::fixed) {
      const pugi::xml_node ax = j.child("axis");
      js.axis = ax ? rd.vec3(ax, "xyz", Vec3::UnitX(), ctx + "/axis") : Vec3::UnitX();
      if (!(js.axis.norm() > 1e-12)) rd.fail("bad_axis", ax ? ax : j, ctx + "/axis/@xyz", "the joint axis is zero");
      const pugi::xml_node lim = j.child("limit");
      if (js.type == JointType::continuous) {
        js.lower = -opt.continuous_range;
        js.upper = opt.continuous_range;
        js.velocity = lim ? rd.number(lim, "velocity", 0, ctx + "/limit") : 0;
      } else {
        if (!lim) rd.fail("missing_limit", j, ctx + "/limit", "a " + type + " joint needs a <limit> element");
        js.lower = rd.number(lim, "lower", 0, ctx + "/limit");
        js.upper = rd.number(lim, "upper", 0, ctx + "/limit");
        js.velocity = rd.number(lim, "velocity", 0, ctx + "/limit");
        if (js.lower > js.upper) rd.fail("bad_limits", lim, ctx + "/limit", "lower limit is above the upper limit");
      }
      if (const pugi::xml_node m = j.child("mimic")) {
        js.mimic = rd.attr(m, "joint", ctx + "/mimic");
        js.multiplier = rd.number(m, "multiplier", 1, ctx + "/mimic");
        js.offset = rd.number(m, "offset", 0, ctx + "/mimic");
        bool on_path = false;
        for (const auto& o : path) on_path = on_path || js.mimic == o.attribute("name").value();
        if (!on_path) js.mimic.clear();  // master outside the chain: the joint becomes a configuration joint
      }
    }
    spec.joints.push_back(std::move(js));
  }
  if (opt.collision_shapes) {
    std::vector<std::string> names{base};
    for (const auto& js : spec.joints) names.push_back(js.child);
    for (const auto& n : names) {
      const pugi::xml_node l = find_link(n);
      for (pugi::xml_node c : l.children("collision")) {
        const std::string ctx = "link[" + n + "]/collision";
        const Pose o = rd.origin(c, ctx);
        const pugi::xml_node g = c.child("geometry");
        if (!g) continue;
        Shape s;
        if (const pugi::xml_node b = g.child("box")) {
          s.type = ShapeType::box;
          s.half_extents = 0.5 * rd.vec3(b, "size", Vec3::Zero(), ctx + "/geometry/box");
        } else if (const pugi::xml_node cy = g.child("cylinder")) {
          s.type = ShapeType::cylinder;
          s.radius = rd.parse(rd.attr(cy, "radius", ctx + "/geometry/cylinder"), cy, ctx + "/geometry/cylinder/@radius");
          s.length = rd.parse(rd.attr(cy, "length", ctx + "/geometry/cylinder"), cy, ctx + "/geometry/cylinder/@length");
        } else if (const pugi::xml_node sp = g.child("sphere")) {
          s.type = ShapeType::sphere;
          s.radius = rd.parse(rd.attr(sp, "radius", ctx + "/geometry/sphere"), sp, ctx + "/geometry/sphere/@radius");
        } else {
          continue;  // meshes: not represented as primitives
        }
        s.origin = o;
        spec.shapes.emplace_back(n, s);
      }
    }
  }
  return SerialChain<Eigen::Dynamic>(spec);
}

/// Build the chain `base` -> `tip` from a URDF file.
[[nodiscard]] inline SerialChain<Eigen::Dynamic> load_urdf(const std::string& path, const std::string& base,
                                                           const std::string& tip, const UrdfOptions& opt = {}) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    ::plankton::detail::throw_input_error("plankton.kinematics.urdf.file_not_found", {path, 0, 0, ""},
                              "cannot open URDF file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_urdf(ss.str(), base, tip, opt, path);
}

}  // namespace plankton::kinematics

#endif  // PLANKTON_WITH_URDF
