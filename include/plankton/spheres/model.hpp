// SPDX-License-Identifier: MIT
/// @file spheres/model.hpp
/// `SphereRobot`: an immutable sphere-approximated robot built from generated `RobotData` (robots.hpp). FK is
/// flattened at construction into one operation per configuration joint: it computes the first link of each rigid
/// body (fixed joints, frozen joints and constant parents folded into one constant transform; axis-aligned rotations
/// applied as two column updates), and the spheres of the body's other links are given in that link's frame, in the
/// spirit of VAMP's compiled FK (Thomason, Kingston & Kavraki, ICRA 2024). Self-collision
/// pairs: links with spheres on different rigid bodies, minus SRDF disabled pairs and `RobotOptions::allowed_pairs`.
/// @sa docs/spheres.md
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <plankton/core/error.hpp>
#include <plankton/core/pose.hpp>
#include <plankton/spheres/robot_data.hpp>

namespace plankton::spheres {

/// Construction options of a `SphereRobot`.
struct RobotOptions {
  std::vector<std::string> config;                              ///< configuration joints (empty: the data's group)
  std::vector<std::pair<std::string, double>> frozen;           ///< frozen joint values (override the data's)
  std::vector<std::pair<std::string, std::string>> allowed_pairs;  ///< extra disabled link pairs (names)
  double continuous_range = std::numbers::pi;                   ///< continuous joints plan in [-range, range]
  double padding = 1e-5;  ///< added to every sphere radius (m): covers the float rounding of FK and tests
};

/// How a moving link's joint moves it (after the constant transform).
enum class Motion : std::uint8_t {
  rotate_axis,     ///< rotation about a coordinate axis (two column updates)
  rotate_general,  ///< rotation about an arbitrary unit axis (Rodrigues)
  translate,       ///< prismatic
};

/// One FK step: `T_link = T_parent * C * Motion(multiplier * q[q] + offset)` (parent -1: C is in the base frame).
struct FkOp {
  int link = 0;                 ///< link computed
  int parent = -1;              ///< moving parent link, or -1 (C already contains the constant parent pose)
  std::array<float, 12> c{};    ///< constant transform: rotation row-major (9), translation (3)
  Motion motion = Motion::rotate_axis;  ///< kind of motion
  int axis = 2;                 ///< rotate_axis: coordinate axis 0, 1, 2
  float sign = 1;               ///< rotate_axis: +1 or -1 (axis direction)
  std::array<float, 3> dir{};   ///< rotate_general / translate: unit axis
  int q = 0;                    ///< configuration index
  float multiplier = 1;         ///< mimic multiplier (1 for configuration joints)
  float offset = 0;             ///< mimic offset
};

/// A node of a link's sphere tree: a sphere (in the group's `LinkSpheres::frame`) holding every fine sphere below it,
/// and its children `[first, first + count)`: at most 8 nodes (contiguous in `SphereRobot::nodes()`), or, for a leaf,
/// at most 8 fine spheres (contiguous in `SphereRobot::fine()`).
struct SphereNode {
  std::array<float, 4> s{};  ///< centre (the group's frame), radius
  int first = 0;             ///< first child node, or first fine sphere (leaf)
  int count = 0;             ///< number of children
  bool leaf = false;         ///< the children are fine spheres
};

/// Spheres of one link: a tree of bounding spheres (`root`, whose sphere is the coarse one) over the fine spheres
/// `[first, first + count)`, all given in the frame of link `frame`: the link itself, or, for a link rigidly attached
/// to a moving one, the first link of its rigid body (the child of the nearest configuration joint), so FK computes
/// only the bodies (`SphereRobot::in_frame`).
struct LinkSpheres {
  int link = 0;                 ///< link index
  int frame = 0;                ///< link whose frame the spheres and nodes are given in
  int first = 0;                ///< first fine sphere
  int count = 0;                ///< number of fine spheres
  int root = 0;                 ///< root node (index into `SphereRobot::nodes()`)
  int node_first = 0;           ///< first node of this link's tree
  int node_count = 0;           ///< number of nodes
  std::array<float, 4> coarse{};///< coarse sphere: centre (`frame`), radius (= the root's sphere)
  bool moving = false;          ///< the link's pose depends on the configuration
  int body = 0;                 ///< rigid body (index into `SphereRobot::bodies()`)
};

/// The links with spheres of one rigid body (they share `frame`): a sphere holding their coarse spheres, for an
/// early exit before the per-link tests.
struct BodySpheres {
  int frame = 0;                ///< link whose frame `s` and the groups' spheres are given in
  std::array<float, 4> s{};     ///< centre (`frame`), radius: holds every coarse sphere of `groups`
  std::vector<int> groups;      ///< its groups (indices into `SphereRobot::groups()`), ascending
  bool moving = false;          ///< the body moves with the configuration
};

/// An immutable sphere robot: kinematic tree, FK program, spheres, self-collision pairs, limits.
class SphereRobot {
 public:
  /// Build from generated data; unknown joint/link names throw `plankton.spheres.unknown_joint` / `.unknown_link`.
  explicit SphereRobot(const RobotData& data, const RobotOptions& opt = {}) : data_(&data) { build(opt); }

  /// Robot name.
  [[nodiscard]] std::string_view name() const noexcept { return data_->name; }
  /// Degrees of freedom.
  [[nodiscard]] int dof() const noexcept { return static_cast<int>(qjoints_.size()); }
  /// Configuration joint names.
  [[nodiscard]] const std::vector<std::string>& joint_names() const noexcept { return qnames_; }
  /// Lower position limits (configuration order).
  [[nodiscard]] const std::vector<double>& lower() const noexcept { return lower_; }
  /// Upper position limits.
  [[nodiscard]] const std::vector<double>& upper() const noexcept { return upper_; }
  /// Number of links.
  [[nodiscard]] int link_count() const noexcept { return static_cast<int>(data_->links.size()); }
  /// Name of link `i`.
  [[nodiscard]] std::string_view link_name(int i) const noexcept { return data_->links[static_cast<std::size_t>(i)]; }
  /// Index of the link called `n`, -1 if none.
  [[nodiscard]] int link_index(std::string_view n) const noexcept {
    for (std::size_t i = 0; i < data_->links.size(); ++i)
      if (data_->links[i] == n) return static_cast<int>(i);
    return -1;
  }
  /// Pose of link `link` in the frame its spheres are given in (`LinkSpheres::frame`): its pose in its rigid body's
  /// first link for a moving link, the identity for a link that never moves.
  [[nodiscard]] Pose in_frame(int link) const noexcept {
    const auto l = static_cast<std::size_t>(link);
    return moving_[l] ? rel_[l] : Pose::Identity();
  }
  /// FK program: one step per configuration joint (tree order), computing the first link of each rigid body.
  [[nodiscard]] const std::vector<FkOp>& fk_ops() const noexcept { return ops_; }
  /// Pose of a link that does not move (rotation row-major, translation), base frame.
  [[nodiscard]] const std::array<float, 12>& static_pose(int link) const noexcept { return static_[static_cast<std::size_t>(link)]; }
  /// Whether link `i` moves with the configuration.
  [[nodiscard]] bool moving(int link) const noexcept { return moving_[static_cast<std::size_t>(link)] != 0; }
  /// Links with spheres.
  [[nodiscard]] const std::vector<LinkSpheres>& groups() const noexcept { return groups_; }
  /// Rigid bodies with spheres (distal bodies last, like their groups).
  [[nodiscard]] const std::vector<BodySpheres>& bodies() const noexcept { return bodies_; }
  /// Fine spheres (in their group's `LinkSpheres::frame`, padded): x, y, z, r, index-aligned.
  [[nodiscard]] const std::vector<std::array<float, 4>>& fine() const noexcept { return fine_; }
  /// Sphere-tree nodes (the group's frame), grouped by link (`LinkSpheres::node_first`).
  [[nodiscard]] const std::vector<SphereNode>& nodes() const noexcept { return nodes_; }
  /// Self-collision pairs (indices into `groups()`).
  [[nodiscard]] const std::vector<std::pair<int, int>>& self_pairs() const noexcept { return pairs_; }
  /// Number of spheres (fine, coarse).
  [[nodiscard]] std::pair<int, int> sphere_count() const noexcept {
    return {static_cast<int>(fine_.size()), static_cast<int>(groups_.size())};
  }

  /// Double-precision pose of every link (base frame) for configuration `q` (dof values).
  void link_poses(const double* q, std::vector<Pose>& out) const {
    out.assign(data_->links.size(), Pose::Identity());
    for (const JointRow& j : data_->joints) {
      const std::size_t ji = static_cast<std::size_t>(&j - data_->joints.data());
      const double v = joint_value(ji, q);
      out[static_cast<std::size_t>(j.child)] = out[static_cast<std::size_t>(j.parent)] * origin(j) * motion(j, v);
    }
  }

 private:
  static Pose origin(const JointRow& j) {
    return pose_from_xyz_rpy(Vec3(j.xyz[0], j.xyz[1], j.xyz[2]), Vec3(j.rpy[0], j.rpy[1], j.rpy[2]));
  }
  static Vec3 axis_of(const JointRow& j) { return Vec3(j.axis[0], j.axis[1], j.axis[2]).normalized(); }
  static Pose motion(const JointRow& j, double v) {
    Pose m = Pose::Identity();
    if (j.kind == JointKind::revolute || j.kind == JointKind::continuous) m.linear() = Eigen::AngleAxisd(v, axis_of(j)).toRotationMatrix();
    else if (j.kind == JointKind::prismatic) m.translation() = v * axis_of(j);
    return m;
  }
  [[nodiscard]] double joint_value(std::size_t ji, const double* q) const {
    const int qi = qindex_[ji];
    return qi >= 0 ? mult_[ji] * q[qi] + off_[ji] : value_[ji];
  }
  static std::array<float, 12> pack(const Pose& p) {
    std::array<float, 12> a{};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) a[static_cast<std::size_t>(3 * r + c)] = static_cast<float>(p.linear()(r, c));
      a[static_cast<std::size_t>(9 + r)] = static_cast<float>(p.translation()(r));
    }
    return a;
  }
  int joint_index(std::string_view n, const char* field) const {
    for (std::size_t i = 0; i < data_->joints.size(); ++i)
      if (data_->joints[i].name == n) return static_cast<int>(i);
    ::plankton::detail::throw_input_error("plankton.spheres.unknown_joint", {std::string(data_->name), 0, 0, field},
                                          "robot '" + std::string(data_->name) + "' has no joint '" + std::string(n) + "'");
  }
  void build(const RobotOptions& opt);
  void build_joints(const RobotOptions& opt);
  void build_spheres(const RobotOptions& opt);
  void build_tree(LinkSpheres& g, std::vector<std::array<float, 4>> own);
  void build_bodies();

  const RobotData* data_;
  std::vector<std::string> qnames_;
  std::vector<int> qjoints_;
  std::vector<double> lower_, upper_;
  std::vector<int> qindex_;         // per joint: configuration index or -1
  std::vector<double> mult_, off_, value_;
  std::vector<FkOp> ops_;
  std::vector<std::array<float, 12>> static_;
  std::vector<char> moving_;
  std::vector<int> body_;   // per link: first link of its rigid body (-1: the base)
  std::vector<Pose> rel_;   // per link: pose in its body's first link (moving) or in the base (static)
  std::vector<LinkSpheres> groups_;
  std::vector<BodySpheres> bodies_;
  std::vector<std::array<float, 4>> fine_;
  std::vector<SphereNode> nodes_;
  std::vector<std::pair<int, int>> pairs_;
};

namespace detail {

/// Bounding sphere of spheres: the centre starts at the mean of the centres and steps towards the farthest point of
/// the farthest sphere with step 1 / (i + 1) (Badoiu & Clarkson 2003, extended to balls); the radius then holds all.
inline std::array<float, 4> bound_spheres(const std::vector<std::array<float, 4>>& s) {
  double c[3] = {0, 0, 0};
  for (const auto& x : s)
    for (int k = 0; k < 3; ++k) c[k] += x[static_cast<std::size_t>(k)] / static_cast<double>(s.size());
  auto reach = [&](const std::array<float, 4>& x) { return std::hypot(x[0] - c[0], x[1] - c[1], x[2] - c[2]) + x[3]; };
  for (int i = 1; i <= 100 && s.size() > 1; ++i) {
    const auto& f = *std::max_element(s.begin(), s.end(), [&](const auto& a, const auto& b) { return reach(a) < reach(b); });
    const double d = std::hypot(f[0] - c[0], f[1] - c[1], f[2] - c[2]);
    for (int k = 0; k < 3; ++k) {
      const double far = f[static_cast<std::size_t>(k)] + (d > 0 ? f[3] * (f[static_cast<std::size_t>(k)] - c[k]) / d : 0.0);
      c[k] += (far - c[k]) / (i + 1);
    }
  }
  double r = 0;
  for (const auto& x : s) r = std::max(r, reach(x));
  return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), static_cast<float>(r * (1 + 1e-6) + 1e-7)};
}

/// Split `s` into at most `k` parts of about equal size: the largest part is halved at the median of its widest
/// centre coordinate until there are `k` parts (a k-d split, Bentley 1975).
inline std::vector<std::vector<std::array<float, 4>>> split_spheres(std::vector<std::array<float, 4>> s, std::size_t k) {
  std::vector<std::vector<std::array<float, 4>>> parts{std::move(s)};
  while (parts.size() < k) {
    auto big = std::max_element(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
    if (big->size() < 2) break;
    std::vector<std::array<float, 4>> p = std::move(*big);
    int axis = 0;
    float best = -1;
    for (int a = 0; a < 3; ++a) {
      const auto [lo, hi] = std::minmax_element(p.begin(), p.end(), [a](const auto& x, const auto& y) { return x[a] < y[a]; });
      if ((*hi)[a] - (*lo)[a] > best) {
        best = (*hi)[a] - (*lo)[a];
        axis = a;
      }
    }
    std::stable_sort(p.begin(), p.end(), [axis](const auto& x, const auto& y) { return x[axis] < y[axis]; });
    const auto half = static_cast<std::ptrdiff_t>(p.size() / 2);
    *big = std::vector<std::array<float, 4>>(p.begin(), p.begin() + half);
    parts.emplace_back(p.begin() + half, p.end());
  }
  return parts;
}

}  // namespace detail

inline void SphereRobot::build(const RobotOptions& opt) {
  build_joints(opt);
  build_spheres(opt);
}

inline void SphereRobot::build_joints(const RobotOptions& opt) {
  const std::size_t nj = data_->joints.size();
  qindex_.assign(nj, -1);
  mult_.assign(nj, 1.0);
  off_.assign(nj, 0.0);
  value_.assign(nj, 0.0);
  std::vector<std::string> cfg = opt.config;
  if (cfg.empty())
    for (auto n : data_->config) cfg.emplace_back(n);
  for (const auto& n : cfg) {
    const int ji = joint_index(n, "config");
    const JointRow& j = data_->joints[static_cast<std::size_t>(ji)];
    if (j.kind == JointKind::fixed)
      ::plankton::detail::throw_input_error("plankton.spheres.fixed_joint", {std::string(data_->name), 0, 0, "config"},
                                            "joint '" + n + "' is fixed and cannot be a configuration joint");
    qindex_[static_cast<std::size_t>(ji)] = dof();
    qjoints_.push_back(ji);
    qnames_.push_back(n);
    const bool cont = j.kind == JointKind::continuous;
    lower_.push_back(cont ? -opt.continuous_range : j.lower);
    upper_.push_back(cont ? opt.continuous_range : j.upper);
  }
  for (const FrozenRow& f : data_->frozen)
    if (!f.joint.empty()) value_[static_cast<std::size_t>(joint_index(f.joint, "frozen"))] = f.value;
  for (const auto& [n, v] : opt.frozen) value_[static_cast<std::size_t>(joint_index(n, "frozen"))] = v;
  for (std::size_t i = 0; i < nj; ++i) {  // mimic joints follow their master
    const JointRow& j = data_->joints[i];
    if (j.mimic.empty() || qindex_[i] >= 0) continue;
    const auto m = static_cast<std::size_t>(joint_index(j.mimic, "mimic"));
    if (qindex_[m] >= 0) {
      qindex_[i] = qindex_[m];
      mult_[i] = j.multiplier;
      off_[i] = j.offset;
    } else {
      value_[i] = j.multiplier * value_[m] + j.offset;
    }
  }
  const std::size_t nl = data_->links.size();
  static_.assign(nl, pack(Pose::Identity()));
  moving_.assign(nl, 0);
  body_.assign(nl, -1);
  rel_.assign(nl, Pose::Identity());  // pose in the body's frame (moving links) or in the base frame (static ones)
  for (std::size_t ji = 0; ji < nj; ++ji) {
    const JointRow& j = data_->joints[ji];
    const auto p = static_cast<std::size_t>(j.parent), c = static_cast<std::size_t>(j.child);
    if (qindex_[ji] < 0) {  // constant motion folded into the pose relative to the parent's body
      moving_[c] = moving_[p];
      body_[c] = body_[p];
      rel_[c] = rel_[p] * origin(j) * motion(j, value_[ji]);
      if (!moving_[p]) static_[c] = pack(rel_[c]);
      continue;
    }
    // a configuration joint starts a rigid body: T_c = T_body(p) * C * M(q), C = rel(p) * origin
    moving_[c] = 1;
    body_[c] = static_cast<int>(c);
    FkOp op;
    op.link = static_cast<int>(c);
    op.parent = moving_[p] ? body_[p] : -1;
    op.c = pack(rel_[p] * origin(j));
    op.q = qindex_[ji];
    op.multiplier = static_cast<float>(mult_[ji]);
    op.offset = static_cast<float>(off_[ji]);
    const Vec3 ax = axis_of(j);
    for (int k = 0; k < 3; ++k) op.dir[static_cast<std::size_t>(k)] = static_cast<float>(ax(k));
    if (j.kind == JointKind::prismatic) {
      op.motion = Motion::translate;
    } else {
      op.motion = Motion::rotate_general;
      for (int k = 0; k < 3; ++k)
        if (std::abs(std::abs(ax(k)) - 1.0) < 1e-12) {
          op.motion = Motion::rotate_axis;
          op.axis = k;
          op.sign = ax(k) > 0 ? 1.0f : -1.0f;
        }
    }
    ops_.push_back(op);
  }
}

// Sphere tree of one link, breadth first (children contiguous): a node over more than 8 fine spheres gets
// min(8, ceil(n / 8)) children from `split_spheres`; a node over at most 8 is a leaf. The root's sphere is the coarse one.
inline void SphereRobot::build_tree(LinkSpheres& g, std::vector<std::array<float, 4>> own) {
  g.first = static_cast<int>(fine_.size());
  g.node_first = g.root = static_cast<int>(nodes_.size());
  std::vector<std::vector<std::array<float, 4>>> sets{std::move(own)};
  nodes_.push_back({g.coarse, 0, 0, false});
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const auto ni = static_cast<std::size_t>(g.node_first) + i;
    std::vector<std::array<float, 4>> set = std::move(sets[i]);
    if (set.size() <= 8) {
      nodes_[ni].leaf = true;
      nodes_[ni].first = static_cast<int>(fine_.size());
      nodes_[ni].count = static_cast<int>(set.size());
      fine_.insert(fine_.end(), set.begin(), set.end());
      continue;
    }
    const std::size_t n = set.size();
    auto parts = detail::split_spheres(std::move(set), std::min<std::size_t>(8, (n + 7) / 8));
    nodes_[ni].first = static_cast<int>(nodes_.size());
    nodes_[ni].count = static_cast<int>(parts.size());
    for (auto& p : parts) {
      nodes_.push_back({detail::bound_spheres(p), 0, 0, false});
      sets.push_back(std::move(p));
    }
  }
  g.count = static_cast<int>(fine_.size()) - g.first;
  g.node_count = static_cast<int>(nodes_.size()) - g.node_first;
}

// Groups that share a frame form a body; its sphere holds their coarse spheres (static links: one body each).
inline void SphereRobot::build_bodies() {
  for (std::size_t i = 0; i < groups_.size(); ++i) {
    LinkSpheres& g = groups_[i];
    auto b = std::find_if(bodies_.begin(), bodies_.end(),
                          [&](const BodySpheres& x) { return g.moving && x.moving && x.frame == g.frame; });
    if (b == bodies_.end()) b = bodies_.insert(bodies_.end(), BodySpheres{g.frame, {}, {}, g.moving});
    b->groups.push_back(static_cast<int>(i));
    g.body = static_cast<int>(b - bodies_.begin());
  }
  for (BodySpheres& b : bodies_) {
    std::vector<std::array<float, 4>> roots;
    for (int gi : b.groups) roots.push_back(groups_[static_cast<std::size_t>(gi)].coarse);
    b.s = roots.size() == 1 ? roots.front() : detail::bound_spheres(roots);
  }
}

inline void SphereRobot::build_spheres(const RobotOptions& opt) {
  const float pad = static_cast<float>(opt.padding);
  for (const SphereRow& c : data_->coarse) {
    LinkSpheres g;
    g.link = c.link;
    g.moving = moving_[static_cast<std::size_t>(c.link)] != 0;
    g.frame = g.moving ? body_[static_cast<std::size_t>(c.link)] : c.link;
    const Pose to = in_frame(c.link);
    auto sphere = [&](const SphereRow& r) {
      const Vec3 x = to * Vec3(r.x, r.y, r.z);
      return std::array<float, 4>{static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z()),
                                  static_cast<float>(r.r) + pad};
    };
    g.coarse = sphere(c);
    std::vector<std::array<float, 4>> own;
    for (const SphereRow& s : data_->fine)
      if (s.link == c.link) own.push_back(sphere(s));
    build_tree(g, std::move(own));
    groups_.push_back(g);
  }
  build_bodies();
  // rigid body of a link: nearest ancestor-or-self whose joint is a configuration joint (-1: the base)
  std::vector<int> body(data_->links.size(), -1);
  for (std::size_t ji = 0; ji < data_->joints.size(); ++ji) {
    const JointRow& j = data_->joints[ji];
    body[static_cast<std::size_t>(j.child)] = qindex_[ji] >= 0 ? j.child : body[static_cast<std::size_t>(j.parent)];
  }
  std::vector<std::pair<int, int>> off;
  for (const PairRow& p : data_->disabled) off.emplace_back(p.a, p.b);
  for (const auto& [a, b] : opt.allowed_pairs) {
    const int ia = link_index(a), ib = link_index(b);
    if (ia < 0 || ib < 0)
      ::plankton::detail::throw_input_error("plankton.spheres.unknown_link", {std::string(data_->name), 0, 0, "allowed_pairs"},
                                            "robot '" + std::string(data_->name) + "' has no link '" + (ia < 0 ? a : b) + "'");
    off.emplace_back(ia, ib);
  }
  auto disabled = [&](int a, int b) {
    for (const auto& [x, y] : off)
      if ((x == a && y == b) || (x == b && y == a)) return true;
    return false;
  };
  for (std::size_t i = 0; i < groups_.size(); ++i)
    for (std::size_t k = i + 1; k < groups_.size(); ++k) {
      const int a = groups_[i].link, b = groups_[k].link;
      if (body[static_cast<std::size_t>(a)] == body[static_cast<std::size_t>(b)] || disabled(a, b)) continue;
      pairs_.emplace_back(static_cast<int>(i), static_cast<int>(k));
    }
}

}  // namespace plankton::spheres
