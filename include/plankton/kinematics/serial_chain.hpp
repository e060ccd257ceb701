// SPDX-License-Identifier: MIT
/// @file kinematics/serial_chain.hpp
/// `SerialChain<N>`: a robot model built from URDF-style joints (origin xyz + rpy, axis, type, limits).
///
/// The model is a kinematic tree (one frame per link) whose N actuated joints form the configuration; the
/// TCP is fixed to one link. Joints that are movable but not in the configuration are *frozen*: they keep a
/// value stored in the model (the other YuMi arm, gripper fingers, Fetch head), settable with `set_frozen`.
/// Joints may mimic another joint (`value = multiplier * q_master + offset`).
///
/// FK follows the URDF convention `T_parent_child(q) = Trans(xyz) Rot(rpy) Motion(axis, q)` (REP-103). The
/// fixed transforms are precomputed, links whose pose cannot change are cached at construction, rotations about
/// the coordinate axes are applied as two column updates, and `fk` never allocates (the workspace owns the
/// pose array), in the spirit of VAMP (Thomason et al., 2024) and Pinocchio (Carpentier et al., 2019). The TCP
/// Jacobian is the geometric one: column i = [z_i x (p_tcp - p_i); z_i] for revolute, [z_i; 0] for prismatic
/// joints (Siciliano et al., *Robotics*, 2009, eq. 3.30).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <plankton/core/error.hpp>
#include <plankton/core/pose.hpp>
#include <plankton/core/random.hpp>
#include <plankton/kinematics/robot.hpp>
#include <plankton/kinematics/shape.hpp>

namespace plankton::kinematics {

/// URDF joint types.
enum class JointType : std::uint8_t {
  fixed,       ///< no motion
  revolute,    ///< rotation about `axis`, limited
  continuous,  ///< rotation about `axis`, unlimited in the URDF (models give it a finite planning range)
  prismatic,   ///< translation along `axis`
};

/// One URDF-style joint: the edge from `parent` link to `child` link.
struct JointSpec {
  std::string name;                  ///< joint name (URDF)
  JointType type = JointType::fixed; ///< joint type
  std::string parent;                ///< parent link name
  std::string child;                 ///< child link name
  Pose origin = Pose::Identity();    ///< `origin xyz rpy`: child joint frame in the parent link frame
  Vec3 axis = Vec3::UnitZ();         ///< motion axis in the joint frame (normalised on construction)
  double lower = 0;                  ///< lower position limit (rad or m)
  double upper = 0;                  ///< upper position limit
  double velocity = 0;               ///< velocity limit (rad/s or m/s)
  double acceleration = 0;           ///< acceleration limit (not in URDF; from the model's documentation)
  double value = 0;                  ///< value used when the joint is frozen (not in the configuration)
  std::string mimic;                 ///< name of the joint this one mimics (empty: none)
  double multiplier = 1;             ///< mimic multiplier
  double offset = 0;                 ///< mimic offset
};

/// Shorthand for a URDF joint from `xyz`/`rpy` arrays (the "few lines" way to describe an arm).
[[nodiscard]] inline JointSpec make_joint(std::string name, JointType type, std::string parent, std::string child,
                                          const Vec3& xyz, const Vec3& rpy, const Vec3& axis = Vec3::UnitZ(),
                                          double lower = 0, double upper = 0, double velocity = 0,
                                          double acceleration = 0) {
  JointSpec j;
  j.name = std::move(name);
  j.type = type;
  j.parent = std::move(parent);
  j.child = std::move(child);
  j.origin = pose_from_xyz_rpy(xyz, rpy);
  j.axis = axis;
  j.lower = lower;
  j.upper = upper;
  j.velocity = velocity;
  j.acceleration = acceleration;
  return j;
}

/// Everything a `SerialChain` is built from.
struct ChainSpec {
  std::string base;                          ///< root link name (the base frame)
  std::vector<JointSpec> joints;             ///< tree edges; every parent must appear before its children
  std::vector<std::string> config;           ///< configuration joints in order; empty: every movable non-mimic joint
  std::string tcp_link;                      ///< link the TCP is fixed to (empty: the last joint's child)
  Pose tcp_offset = Pose::Identity();        ///< TCP in the `tcp_link` frame
  std::vector<std::pair<std::string, Shape>> shapes;              ///< (link, collision primitive)
  std::vector<std::pair<std::string, std::string>> allowed_pairs; ///< SRDF `disable_collisions` (link names)
  std::vector<std::string> gripper_links;    ///< finger links (ignored against a held object)
};

/// Link poses of one FK query (base frame); allocate once with `make_workspace()`, reuse across queries.
struct ChainWorkspace {
  std::vector<Pose> poses;  ///< pose of every link, indexed like `link(i)`
  /// Pose of link `i` in the base frame (valid after `fk`).
  [[nodiscard]] const Pose& link_pose(int i) const noexcept { return poses[static_cast<std::size_t>(i)]; }
};

/// A kinematic tree with `N` configuration joints (Eigen::Dynamic for runtime chains), TCP and collision data.
template <int N>
class SerialChain {
 public:
  static constexpr int dof = N;                       ///< compile-time DOF (Eigen::Dynamic: see `num_dof()`)
  using Config = Eigen::Matrix<double, N, 1>;         ///< configuration vector, URDF chain order
  using Jacobian = Eigen::Matrix<double, 6, N>;       ///< 6 x dof, rows (linear, angular)
  using Workspace = ChainWorkspace;                   ///< per-query link poses

  /// Build from a spec; throws `InputError` (`plankton.kinematics.chain.*`) for inconsistent specs.
  explicit SerialChain(const ChainSpec& spec) { build(spec); }

  /// Runtime DOF (equals `N` unless dynamic).
  [[nodiscard]] int num_dof() const noexcept { return static_cast<int>(qnames_.size()); }
  /// A workspace sized for this model.
  [[nodiscard]] Workspace make_workspace() const {
    Workspace ws;
    ws.poses.assign(frames_.size(), Pose::Identity());
    return ws;
  }
  /// Configuration joint names (URDF), configuration order.
  [[nodiscard]] std::span<const std::string_view> joint_names() const noexcept { return qnames_; }
  /// Lower position limits.
  [[nodiscard]] const Config& lower() const noexcept { return lower_; }
  /// Upper position limits.
  [[nodiscard]] const Config& upper() const noexcept { return upper_; }
  /// Velocity limits.
  [[nodiscard]] const Config& max_velocity() const noexcept { return vel_; }
  /// Acceleration limits.
  [[nodiscard]] const Config& max_acceleration() const noexcept { return acc_; }
  /// Number of links (frames), the base is link 0.
  [[nodiscard]] int link_count() const noexcept { return static_cast<int>(links_.size()); }
  /// Link `i`: name, parent, shapes.
  [[nodiscard]] const LinkInfo& link(int i) const noexcept { return links_[static_cast<std::size_t>(i)]; }
  /// Index of the link called `name`, -1 if none.
  [[nodiscard]] int link_index(std::string_view name) const noexcept {
    for (std::size_t i = 0; i < links_.size(); ++i)
      if (links_[i].name == name) return static_cast<int>(i);
    return -1;
  }
  /// Configuration index of joint `name`, -1 if it is not a configuration joint.
  [[nodiscard]] int joint_index(std::string_view name) const noexcept {
    for (std::size_t i = 0; i < qnames_.size(); ++i)
      if (qnames_[i] == name) return static_cast<int>(i);
    return -1;
  }
  /// Link the TCP is fixed to.
  [[nodiscard]] int tcp_link() const noexcept { return tcp_link_; }
  /// TCP in the `tcp_link()` frame.
  [[nodiscard]] const Pose& tcp_offset() const noexcept { return tcp_offset_; }
  /// Finger link indices.
  [[nodiscard]] std::span<const int> gripper_links() const noexcept { return gripper_; }
  /// True if links `a` and `b` need not be checked against each other (adjacent, SRDF-disabled, or a == b).
  [[nodiscard]] bool allowed_collision(int a, int b) const noexcept {
    const auto n = links_.size();
    if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= n || static_cast<std::size_t>(b) >= n) return false;
    return acm_[static_cast<std::size_t>(a) * n + static_cast<std::size_t>(b)] != 0;
  }

  /// Set the value of a frozen (non-configuration) joint, e.g. a finger or the other arm; mimics follow.
  /// Throws `InputError` `plankton.kinematics.chain.unknown_joint` if no frozen joint has that name.
  void set_frozen(std::string_view joint, double value) {
    bool found = false;
    for (auto& f : frames_) {
      if (f.joint_name == joint && f.qi < 0 && f.kind != Kind::fixed) {
        f.offset = value;
        found = true;
      }
    }
    if (!found)
      ::plankton::detail::throw_input_error("plankton.kinematics.chain.unknown_joint", {"<model>", 0, 0, std::string(joint)},
                                "no frozen (non-configuration) joint named '" + std::string(joint) + "'");
    for (auto& f : frames_)
      if (f.mimic_frozen >= 0) f.offset = f.mimic_mult * frames_[static_cast<std::size_t>(f.mimic_frozen)].offset +
                                          f.mimic_off;
    update_constant_frames();
  }
  /// Current value of a frozen joint (NaN if none has that name).
  [[nodiscard]] double frozen(std::string_view joint) const noexcept {
    for (const auto& f : frames_)
      if (f.joint_name == joint && f.qi < 0 && f.kind != Kind::fixed) return f.offset;
    return std::numeric_limits<double>::quiet_NaN();
  }

  /// Pose of every link in the base frame into `ws` (no allocation; `ws` from `make_workspace()`).
  void fk(const Config& q, Workspace& ws) const noexcept {
    const std::size_t n = frames_.size();
    ws.poses[0] = Pose::Identity();
    for (std::size_t k = 1; k < n; ++k) {
      const Frame& f = frames_[k];
      if (f.constant) {
        ws.poses[k] = f.const_pose;
      } else {
        ws.poses[k] = ws.poses[static_cast<std::size_t>(f.parent)] * f.origin;
        apply_motion(ws.poses[k], f, value_of(f, q));
      }
    }
  }
  /// Pose of the TCP-carrying link (computed along the TCP path only).
  [[nodiscard]] Pose tcp_link_pose(const Config& q) const noexcept {
    Pose T = Pose::Identity();
    for (int k : tcp_path_) {
      const Frame& f = frames_[static_cast<std::size_t>(k)];
      T = T * f.origin;
      apply_motion(T, f, value_of(f, q));
    }
    return T;
  }
  /// TCP pose in the base frame.
  [[nodiscard]] Pose tcp(const Config& q) const noexcept { return tcp_link_pose(q) * tcp_offset_; }
  /// Geometric TCP Jacobian (6 x dof; rows linear then angular; base frame).
  [[nodiscard]] Jacobian jacobian(const Config& q) const noexcept {
    Pose T;
    Jacobian J(6, num_dof());
    tcp_and_jacobian(q, T, J);
    return J;
  }
  /// TCP pose and Jacobian in one pass (what the IK solvers use). `J` must be 6 x dof.
  void tcp_and_jacobian(const Config& q, Pose& tcp_pose, Jacobian& J) const noexcept {
    J.setZero();
    Pose T = Pose::Identity();
    // First pass: joint axes (stored in the angular rows) and joint origins (temporarily in the linear rows).
    for (int k : tcp_path_) {
      const Frame& f = frames_[static_cast<std::size_t>(k)];
      T = T * f.origin;
      if (f.qi >= 0) {
        const Vec3 z = T.linear() * f.axis;
        if (f.kind == Kind::prismatic) {
          J.col(f.qi).template head<3>() += f.mimic_mult * z;
        } else {
          J.col(f.qi).template tail<3>() += f.mimic_mult * z;
          // Moment of the axis about the base origin: p_tcp x z is added after the pass (linear = z x (p - o)).
          J.col(f.qi).template head<3>() -= f.mimic_mult * z.cross(T.translation());
        }
      }
      apply_motion(T, f, value_of(f, q));
    }
    tcp_pose = T * tcp_offset_;
    const Vec3 p = tcp_pose.translation();
    for (int i = 0; i < J.cols(); ++i) {
      if (is_revolute_col_[static_cast<std::size_t>(i)])
        J.col(i).template head<3>() += J.col(i).template tail<3>().cross(p);
    }
  }

  /// True if every entry of `q` is within limits (widened by `tol`).
  [[nodiscard]] bool within_limits(const Config& q, double tol = 1e-9) const noexcept {
    for (int i = 0; i < num_dof(); ++i)
      if (!(q[i] >= lower_[i] - tol && q[i] <= upper_[i] + tol)) return false;
    return true;
  }
  /// Clamp `q` into the limits.
  void clamp(Config& q) const noexcept {
    for (int i = 0; i < num_dof(); ++i) q[i] = std::clamp(q[i], lower_[i], upper_[i]);
  }
  /// Uniform random configuration within limits.
  [[nodiscard]] Config random_config(Rng& rng) const noexcept {
    Config q(num_dof());
    for (int i = 0; i < num_dof(); ++i) q[i] = rng.uniform(lower_[i], upper_[i]);
    return q;
  }
  /// True if configuration entry `i` is a rotation (revolute/continuous).
  [[nodiscard]] bool is_revolute(int i) const noexcept { return is_revolute_col_[static_cast<std::size_t>(i)] != 0; }
  /// True if configuration entry `i` came from a URDF `continuous` joint (its range is a planning choice).
  [[nodiscard]] bool is_continuous(int i) const noexcept { return is_continuous_col_[static_cast<std::size_t>(i)] != 0; }
  /// Set the position limits of configuration entry `i` (e.g. the planning range of a continuous joint).
  void set_limits(int i, double lo, double hi) noexcept {
    lower_[i] = lo;
    upper_[i] = hi;
  }

 private:
  enum class Kind : std::uint8_t { fixed, revolute, prismatic };
  enum class AxisKind : std::uint8_t { x, y, z, general };
  struct Frame {
    int parent = -1;
    Pose origin = Pose::Identity();
    Kind kind = Kind::fixed;
    AxisKind axis_kind = AxisKind::z;
    Vec3 axis = Vec3::UnitZ();  // unit axis; for x/y/z kinds the sign is folded into mimic_mult/axis_sign
    double axis_sign = 1;       // +-1 for x/y/z kinds
    int qi = -1;                // configuration index driving this joint, -1 if frozen/fixed
    double mimic_mult = 1;      // value = mimic_mult * q[qi] + offset (qi >= 0), or offset (frozen)
    double offset = 0;
    int mimic_frozen = -1;      // frame index of a frozen master joint this frame mimics
    double mimic_off = 0;
    bool constant = false;      // pose independent of q (cached in const_pose)
    Pose const_pose = Pose::Identity();
    std::string joint_name;
  };

  [[nodiscard]] static double value_of(const Frame& f, const Config& q) noexcept {
    return f.qi >= 0 ? f.mimic_mult * q[f.qi] + f.offset : f.offset;
  }
  static void apply_motion(Pose& T, const Frame& f, double v) noexcept {
    switch (f.kind) {
      case Kind::fixed: return;
      case Kind::prismatic: T.translation() += T.linear() * (f.axis * v); return;
      case Kind::revolute: break;
    }
    const double a = f.axis_sign * v;
    const double c = std::cos(a), s = std::sin(a);
    auto R = T.linear();
    switch (f.axis_kind) {
      case AxisKind::x: {
        const Vec3 c1 = R.col(1), c2 = R.col(2);
        R.col(1) = c * c1 + s * c2;
        R.col(2) = c * c2 - s * c1;
        return;
      }
      case AxisKind::y: {
        const Vec3 c0 = R.col(0), c2 = R.col(2);
        R.col(0) = c * c0 - s * c2;
        R.col(2) = s * c0 + c * c2;
        return;
      }
      case AxisKind::z: {
        const Vec3 c0 = R.col(0), c1 = R.col(1);
        R.col(0) = c * c0 + s * c1;
        R.col(1) = c * c1 - s * c0;
        return;
      }
      case AxisKind::general:
        T.linear() = T.linear() * Eigen::AngleAxisd(a, f.axis).toRotationMatrix();
        return;
    }
  }

  [[noreturn]] static void fail(const std::string& what, const std::string& field, const std::string& msg) {
    ::plankton::detail::throw_input_error("plankton.kinematics.chain." + what, {"<chain spec>", 0, 0, field}, msg);
  }

  void build(const ChainSpec& spec) {
    names_ = std::make_shared<std::vector<std::string>>();
    auto& pool = *names_;
    pool.reserve(2 * spec.joints.size() + 2);
    if (spec.base.empty()) fail("missing_base", "base", "the chain needs a base link name");
    std::vector<std::string> link_names{spec.base};
    frames_.clear();
    frames_.emplace_back();
    auto find_link = [&](const std::string& n) -> int {
      for (std::size_t i = 0; i < link_names.size(); ++i)
        if (link_names[i] == n) return static_cast<int>(i);
      return -1;
    };
    for (const auto& j : spec.joints) {
      const int p = find_link(j.parent);
      if (p < 0)
        fail("unknown_parent", "joint " + j.name,
             "joint '" + j.name + "': parent link '" + j.parent + "' is not defined before it");
      if (find_link(j.child) >= 0)
        fail("duplicate_link", "joint " + j.name, "joint '" + j.name + "': link '" + j.child + "' already exists");
      if (j.type != JointType::fixed && !(j.axis.norm() > 1e-12))
        fail("bad_axis", "joint " + j.name, "joint '" + j.name + "': axis must be non-zero");
      Frame f;
      f.parent = p;
      f.origin = j.origin;
      f.joint_name = j.name;
      f.kind = j.type == JointType::fixed       ? Kind::fixed
               : j.type == JointType::prismatic ? Kind::prismatic
                                                : Kind::revolute;
      f.axis = j.type == JointType::fixed ? Vec3::UnitZ() : Vec3(j.axis.normalized());
      f.axis_kind = AxisKind::general;
      for (int a = 0; a < 3; ++a) {
        if (std::abs(std::abs(f.axis[a]) - 1.0) < 1e-15) {
          f.axis_kind = static_cast<AxisKind>(a);
          f.axis_sign = f.axis[a] > 0 ? 1.0 : -1.0;
        }
      }
      f.offset = j.value;
      link_names.push_back(j.child);
      frames_.push_back(f);
    }
    // Configuration joints.
    std::vector<std::string> cfg = spec.config;
    if (cfg.empty())
      for (const auto& j : spec.joints)
        if (j.type != JointType::fixed && j.mimic.empty()) cfg.push_back(j.name);
    if constexpr (N != Eigen::Dynamic) {
      if (static_cast<int>(cfg.size()) != N)
        fail("dof_mismatch", "config",
             "the configuration has " + std::to_string(cfg.size()) + " joints, the model type expects " +
                 std::to_string(N));
    }
    const int n = static_cast<int>(cfg.size());
    lower_.resize(n);
    upper_.resize(n);
    vel_.resize(n);
    acc_.resize(n);
    is_revolute_col_.assign(static_cast<std::size_t>(n), 0);
    is_continuous_col_.assign(static_cast<std::size_t>(n), 0);
    auto joint_of = [&](const std::string& name) -> int {
      for (std::size_t i = 0; i < spec.joints.size(); ++i)
        if (spec.joints[i].name == name) return static_cast<int>(i);
      return -1;
    };
    for (int i = 0; i < n; ++i) {
      const int ji = joint_of(cfg[static_cast<std::size_t>(i)]);
      if (ji < 0) fail("unknown_joint", "config", "configuration joint '" + cfg[static_cast<std::size_t>(i)] + "' is not in the chain");
      const JointSpec& j = spec.joints[static_cast<std::size_t>(ji)];
      if (j.type == JointType::fixed) fail("fixed_in_config", "config", "joint '" + j.name + "' is fixed");
      if (!(j.lower <= j.upper))
        fail("bad_limits", "joint " + j.name, "joint '" + j.name + "': lower limit above upper limit");
      Frame& f = frames_[static_cast<std::size_t>(ji) + 1];
      f.qi = i;
      f.offset = 0;
      lower_[i] = j.lower;
      upper_[i] = j.upper;
      vel_[i] = j.velocity;
      acc_[i] = j.acceleration;
      is_revolute_col_[static_cast<std::size_t>(i)] = j.type != JointType::prismatic;
      is_continuous_col_[static_cast<std::size_t>(i)] = j.type == JointType::continuous;
    }
    // Mimic joints.
    for (std::size_t ji = 0; ji < spec.joints.size(); ++ji) {
      const JointSpec& j = spec.joints[ji];
      if (j.mimic.empty()) continue;
      const int mi = joint_of(j.mimic);
      if (mi < 0) fail("unknown_mimic", "joint " + j.name, "joint '" + j.name + "' mimics unknown joint '" + j.mimic + "'");
      Frame& f = frames_[ji + 1];
      const Frame& m = frames_[static_cast<std::size_t>(mi) + 1];
      if (m.qi >= 0) {
        f.qi = m.qi;
        f.mimic_mult = j.multiplier;
        f.offset = j.offset;
      } else {
        f.mimic_frozen = mi + 1;
        f.mimic_mult = j.multiplier;
        f.mimic_off = j.offset;
        f.offset = j.multiplier * m.offset + j.offset;
      }
    }
    // Names and links.
    for (const auto& s : link_names) pool.push_back(s);
    const std::size_t link_pool_end = pool.size();
    for (const auto& s : cfg) pool.push_back(s);
    links_.clear();
    for (std::size_t i = 0; i < link_names.size(); ++i)
      links_.push_back(LinkInfo{std::string_view(pool[i]), frames_[i].parent, {}});
    qnames_.clear();
    for (std::size_t i = link_pool_end; i < pool.size(); ++i) qnames_.emplace_back(pool[i]);
    for (const auto& [ln, shape] : spec.shapes) {
      const int li = find_link(ln);
      if (li < 0) fail("unknown_link", "shapes", "collision shape on unknown link '" + ln + "'");
      links_[static_cast<std::size_t>(li)].shapes.push_back(shape);
    }
    // TCP path.
    tcp_link_ = spec.tcp_link.empty() ? static_cast<int>(link_names.size()) - 1 : find_link(spec.tcp_link);
    if (tcp_link_ < 0) fail("unknown_link", "tcp_link", "TCP link '" + spec.tcp_link + "' is not in the chain");
    tcp_offset_ = spec.tcp_offset;
    tcp_path_.clear();
    for (int k = tcp_link_; k > 0; k = frames_[static_cast<std::size_t>(k)].parent) tcp_path_.push_back(k);
    std::reverse(tcp_path_.begin(), tcp_path_.end());
    // Allowed-collision matrix.
    const std::size_t nl = link_names.size();
    acm_.assign(nl * nl, 0);
    auto allow = [&](std::size_t a, std::size_t b) {
      acm_[a * nl + b] = 1;
      acm_[b * nl + a] = 1;
    };
    for (std::size_t i = 0; i < nl; ++i) {
      allow(i, i);
      if (frames_[i].parent >= 0) allow(i, static_cast<std::size_t>(frames_[i].parent));
    }
    for (const auto& [a, b] : spec.allowed_pairs) {
      const int ia = find_link(a), ib = find_link(b);
      if (ia < 0 || ib < 0) continue;  // SRDF pairs may name links outside this (sub)model
      allow(static_cast<std::size_t>(ia), static_cast<std::size_t>(ib));
    }
    gripper_.clear();
    for (const auto& g : spec.gripper_links) {
      const int gi = find_link(g);
      if (gi < 0) fail("unknown_link", "gripper_links", "gripper link '" + g + "' is not in the chain");
      gripper_.push_back(gi);
    }
    update_constant_frames();
  }

  void update_constant_frames() noexcept {
    for (std::size_t k = 1; k < frames_.size(); ++k) {
      Frame& f = frames_[k];
      const bool parent_const = f.parent == 0 || frames_[static_cast<std::size_t>(f.parent)].constant;
      f.constant = parent_const && f.qi < 0;
      if (f.constant) {
        const Pose P = f.parent == 0 ? Pose(Pose::Identity()) : frames_[static_cast<std::size_t>(f.parent)].const_pose;
        f.const_pose = P * f.origin;
        apply_motion(f.const_pose, f, f.offset);
      }
    }
  }

  std::shared_ptr<std::vector<std::string>> names_;  // storage behind every string_view (shared by copies)
  std::vector<Frame> frames_;
  std::vector<LinkInfo> links_;
  std::vector<std::string_view> qnames_;
  Config lower_, upper_, vel_, acc_;
  std::vector<std::uint8_t> is_revolute_col_, is_continuous_col_;
  int tcp_link_ = 0;
  Pose tcp_offset_ = Pose::Identity();
  std::vector<int> tcp_path_;
  std::vector<std::uint8_t> acm_;
  std::vector<int> gripper_;
};

}  // namespace plankton::kinematics
