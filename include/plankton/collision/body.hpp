// SPDX-License-Identifier: MIT
/// @file collision/body.hpp
/// A posed collision primitive (`Body`): the geometry, its shared FCL geometry, one FCL collision object and
/// cached world-frame data (tight AABB, capsule segment), plus the narrowphase tests between two bodies.
///
/// Narrowphase (yes/no tests): sphere/capsule pairs ("swept spheres") use the exact segment-segment distance,
/// swept sphere vs box the exact segment-box distance, box vs box the separating-axis test
/// (detail/analytic.hpp); a pair with a cylinder is first bounded by the cylinder's circumscribed capsule and box
/// (either apart: no contact) and inscribed capsule and box (touching: contact) and only goes to FCL
/// (`fcl::collide`, libccd) when the bounds do not decide; meshes go to FCL. Distances use the
/// closed form for swept-sphere pairs and `fcl::distance` otherwise.
/// `Narrowphase::fcl` sends every pair to FCL (the reference; tests compare both).
#pragma once

#include <fcl/fcl.h>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>

#include <plankton/collision/detail/analytic.hpp>
#include <plankton/collision/geometry.hpp>
#include <plankton/core/pose.hpp>

namespace plankton::collision {

/// Which narrowphase answers a pair test.
enum class Narrowphase : std::uint8_t {
  analytic,  ///< closed-form swept-sphere test for sphere/capsule pairs, FCL for the rest (default)
  fcl,       ///< FCL for every pair (reference)
};

/// A collision primitive placed in the world. Owns one `fcl::CollisionObjectd` (mutable: not thread-safe to
/// `set_pose` concurrently); the FCL geometry is shared and immutable.
class Body {
 public:
  /// Body of geometry `g` at `pose` (builds the FCL geometry).
  explicit Body(Geometry g, const Pose& pose = Pose::Identity()) : Body(std::move(g), nullptr, pose) {}
  /// Body that reuses an existing FCL geometry of `g` (copies of worlds/robots share geometry this way).
  Body(Geometry g, std::shared_ptr<fcl::CollisionGeometryd> shared, const Pose& pose)
      : geometry_(std::move(g)),
        fcl_geometry_(shared ? std::move(shared) : make_fcl_geometry(geometry_)),
        object_(std::make_unique<fcl::CollisionObjectd>(fcl_geometry_, Pose::Identity())),
        half_(local_half_extents(geometry_)),
        swept_(geometry_.kind == ShapeKind::sphere || geometry_.kind == ShapeKind::capsule),
        cylinder_(geometry_.kind == ShapeKind::cylinder) {
    set_pose(pose);
    sync();
  }
  /// Copy: shares the FCL geometry, new FCL object (user data copied).
  Body(const Body& o) : Body(o.geometry_, o.fcl_geometry_, o.pose_) {
    object_->setUserData(o.object_->getUserData());
    sync();
  }
  /// Copy-assign (shares geometry).
  Body& operator=(const Body& o) {
    if (this != &o) *this = Body(o);
    return *this;
  }
  /// Move (the FCL object keeps its address).
  Body(Body&&) noexcept = default;
  /// Move-assign.
  Body& operator=(Body&&) noexcept = default;
  ~Body() = default;

  /// Place the body: updates the tight AABB and the capsule segment now, the FCL object's transform and AABB
  /// lazily (on the next `fcl_object()` call), since the analytic narrowphase never needs them.
  void set_pose(const Pose& T) noexcept {
    pose_ = T;
    fcl_dirty_ = true;
    aabb_ = world_aabb(half_, T);
    if (swept_ || cylinder_) {
      const Vec3 axis = T.linear().col(2) * (geometry_.kind == ShapeKind::sphere ? 0.0 : geometry_.length / 2);
      p0_ = T.translation() - axis;
      p1_ = T.translation() + axis;
    }
  }

  /// The geometry description.
  [[nodiscard]] const Geometry& geometry() const noexcept { return geometry_; }
  /// Current pose (world/base frame).
  [[nodiscard]] const Pose& pose() const noexcept { return pose_; }
  /// Tight world-frame AABB.
  [[nodiscard]] const Aabb& aabb() const noexcept { return aabb_; }
  /// The FCL object, brought in sync with the pose first (so a body is not safe to share between threads
  /// right after `set_pose`; call `sync()` once before sharing).
  [[nodiscard]] const fcl::CollisionObjectd& fcl_object() const noexcept {
    sync();
    return *object_;
  }
  /// Mutable FCL object (for FCL broadphase queries), in sync with the pose.
  [[nodiscard]] fcl::CollisionObjectd& fcl_object() noexcept {
    sync();
    return *object_;
  }
  /// Push the pose into the FCL object (transform + FCL AABB) if it changed.
  void sync() const noexcept {
    if (!fcl_dirty_) return;
    object_->setTransform(pose_);
    object_->computeAABB();
    fcl_dirty_ = false;
  }
  /// The shared FCL geometry.
  [[nodiscard]] const std::shared_ptr<fcl::CollisionGeometryd>& fcl_geometry() const noexcept { return fcl_geometry_; }
  /// True for spheres and capsules (segment + radius).
  [[nodiscard]] bool swept_sphere() const noexcept { return swept_; }
  /// True for cylinders (their axis segment is kept too, for the capsule bounds of `intersect`).
  [[nodiscard]] bool cylinder() const noexcept { return cylinder_; }
  /// Capsule segment start (sphere: centre; cylinder: centre of the bottom disc).
  [[nodiscard]] const Vec3& segment_start() const noexcept { return p0_; }
  /// Capsule segment end (sphere: centre; cylinder: centre of the top disc).
  [[nodiscard]] const Vec3& segment_end() const noexcept { return p1_; }
  /// Swept-sphere radius.
  [[nodiscard]] double radius() const noexcept { return geometry_.radius; }

 private:
  Geometry geometry_;
  std::shared_ptr<fcl::CollisionGeometryd> fcl_geometry_;
  std::unique_ptr<fcl::CollisionObjectd> object_;
  Vec3 half_;
  bool swept_;
  bool cylinder_;
  Pose pose_ = Pose::Identity();
  Aabb aabb_{};
  Vec3 p0_{0, 0, 0}, p1_{0, 0, 0};
  mutable bool fcl_dirty_ = true;
};

namespace detail {
/// Squared distance between segment p-q (world frame) and the box of pose `box` and half extents `half` (exact).
[[nodiscard]] inline double segment_posed_box_dist2(const Vec3& p, const Vec3& q, const Pose& box, const Vec3& half) noexcept {
  const Pose inv = box.inverse(Eigen::Isometry);
  return segment_box_dist2(inv * p, inv * q, half);
}
/// Squared distance between a swept sphere's segment and a box body (exact).
[[nodiscard]] inline double swept_box_dist2(const Body& s, const Body& box) noexcept {
  return segment_posed_box_dist2(s.segment_start(), s.segment_end(), box.pose(), box.geometry().half_extents);
}
/// A convex stand-in for (part of) a body in the cylinder bounds: a capsule (segment p-q, radius r) or a box.
struct Proxy {
  bool box = false;
  Vec3 p{0, 0, 0}, q{0, 0, 0};
  double r = 0;
  const Pose* pose = nullptr;  // box: its pose (the body's, not copied)
  Vec3 half{0, 0, 0};
};
/// A capsule proxy.
[[nodiscard]] inline Proxy capsule_proxy(const Vec3& p, const Vec3& q, double r) noexcept {
  Proxy x;
  x.p = p;
  x.q = q;
  x.r = r;
  return x;
}
/// A box proxy.
[[nodiscard]] inline Proxy box_proxy(const Pose& pose, const Vec3& half) noexcept {
  Proxy x;
  x.box = true;
  x.pose = &pose;
  x.half = half;
  return x;
}
/// Whether two proxies intersect (exact closed forms; touching counts).
[[nodiscard]] inline bool proxies_meet(const Proxy& a, const Proxy& b) noexcept {
  if (!a.box && !b.box) return segment_segment_dist2(a.p, a.q, b.p, b.q) <= (a.r + b.r) * (a.r + b.r);
  if (a.box && b.box) return obb_overlap(*a.pose, a.half, *b.pose, b.half);
  const Proxy& c = a.box ? b : a;
  const Proxy& x = a.box ? a : b;
  return segment_posed_box_dist2(c.p, c.q, *x.pose, x.half) <= c.r * c.r;
}
/// Up to two proxies of a body: itself for spheres, capsules and boxes; for a cylinder (radius r, height h)
/// the circumscribed capsule and box (`outer`), or the inscribed capsule (if h > 2r) and box (`!outer`).
/// Returns the count (0 for meshes).
[[nodiscard]] inline int body_proxies(const Body& b, bool outer, std::array<Proxy, 2>& out) noexcept {
  const Geometry& g = b.geometry();
  switch (g.kind) {
    case ShapeKind::sphere:
    case ShapeKind::capsule: out[0] = capsule_proxy(b.segment_start(), b.segment_end(), g.radius); return 1;
    case ShapeKind::box: out[0] = box_proxy(b.pose(), g.half_extents); return 1;
    case ShapeKind::cylinder: {
      const double r = g.radius, h = g.length;
      if (outer) {
        out[0] = capsule_proxy(b.segment_start(), b.segment_end(), r);
        out[1] = box_proxy(b.pose(), Vec3(r, r, h / 2));
        return 2;
      }
      int n = 0;
      const double s = r * 0.70710678118654752;  // the square inscribed in the disc
      out[n++] = box_proxy(b.pose(), Vec3(s, s, h / 2));
      if (h > 2 * r) {
        const Vec3 axis = b.segment_end() - b.segment_start();
        out[n++] = capsule_proxy(b.segment_start() + (r / h) * axis, b.segment_end() - (r / h) * axis, r);
      }
      return n;
    }
    case ShapeKind::mesh: return 0;
  }
  return 0;
}
/// Pairs with a cylinder decided without GJK where bounds allow: apart if any circumscribed proxies are apart,
/// in contact if any inscribed proxies touch; 1 = collide, 0 = apart, -1 = undecided (FCL answers). Exact in both
/// decided cases (every proxy of `outer` contains its body, every inscribed one lies inside it).
[[nodiscard]] inline int cylinder_bounds(const Body& a, const Body& b) noexcept {
  std::array<Proxy, 2> pa, pb;
  const int na = body_proxies(a, true, pa), nb = body_proxies(b, true, pb);
  if (na == 0 || nb == 0) return -1;  // meshes
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j)
      if (!proxies_meet(pa[static_cast<std::size_t>(i)], pb[static_cast<std::size_t>(j)])) return 0;
  const int ia = body_proxies(a, false, pa), ib = body_proxies(b, false, pb);
  for (int i = 0; i < ia; ++i)
    for (int j = 0; j < ib; ++j)
      if (proxies_meet(pa[static_cast<std::size_t>(i)], pb[static_cast<std::size_t>(j)])) return 1;
  return -1;
}
}  // namespace detail

/// True if the two bodies intersect (touching counts). Tight-AABB rejection first, then the narrowphase:
/// exact closed forms for sphere/capsule vs sphere/capsule/box and box vs box (analytic mode), FCL for the rest
/// (cylinders, meshes).
[[nodiscard]] inline bool intersect(const Body& a, const Body& b, Narrowphase mode = Narrowphase::analytic) noexcept {
  if (!a.aabb().overlaps(b.aabb())) return false;
  if (mode == Narrowphase::analytic && a.swept_sphere()) {
    const double r = a.radius() + (b.swept_sphere() ? b.radius() : 0.0);
    if (b.swept_sphere())
      return detail::segment_segment_dist2(a.segment_start(), a.segment_end(), b.segment_start(), b.segment_end()) <=
             r * r;
    if (b.geometry().kind == ShapeKind::box) return detail::swept_box_dist2(a, b) <= r * r;
  } else if (mode == Narrowphase::analytic && a.geometry().kind == ShapeKind::box) {
    if (b.swept_sphere()) return detail::swept_box_dist2(b, a) <= b.radius() * b.radius();
    if (b.geometry().kind == ShapeKind::box)
      return detail::obb_overlap(a.pose(), a.geometry().half_extents, b.pose(), b.geometry().half_extents);
  }
  if (mode == Narrowphase::analytic && (a.cylinder() || b.cylinder())) {
    const int d = detail::cylinder_bounds(a, b);
    if (d >= 0) return d == 1;
  }
  fcl::CollisionRequestd req;  // one contact, no contact points: a yes/no answer
  fcl::CollisionResultd res;
  return fcl::collide(&a.fcl_object(), &b.fcl_object(), req, res) > 0;
}

/// Result of a distance query between two bodies.
struct PairDistance {
  double distance = std::numeric_limits<double>::infinity();  ///< >= 0 separation; <= 0 in contact (see below)
  Vec3 point_a{0, 0, 0};                                       ///< closest point on a (world frame)
  Vec3 point_b{0, 0, 0};                                       ///< closest point on b (world frame)
};

/// Separation distance between two bodies. Swept spheres (analytic mode): exact, negative = penetration depth.
/// Other pairs: FCL's distance; FCL reports a non-positive value for intersecting pairs, which we clamp to 0.
[[nodiscard]] inline PairDistance distance(const Body& a, const Body& b, Narrowphase mode = Narrowphase::analytic) noexcept {
  PairDistance out;
  if (mode == Narrowphase::analytic && a.swept_sphere() && b.swept_sphere()) {
    Vec3 ca, cb;
    const double d = std::sqrt(
        detail::segment_segment_dist2(a.segment_start(), a.segment_end(), b.segment_start(), b.segment_end(), &ca, &cb));
    out.distance = d - a.radius() - b.radius();
    const Vec3 n = d > 1e-12 ? Vec3((cb - ca) / d) : Vec3(Vec3::UnitZ());
    out.point_a = ca + n * a.radius();
    out.point_b = cb - n * b.radius();
    return out;
  }
  fcl::DistanceRequestd req(true);
  fcl::DistanceResultd res;
  fcl::distance(&a.fcl_object(), &b.fcl_object(), req, res);
  out.distance = std::max(0.0, res.min_distance);
  if (res.min_distance <= 0) {
    out.distance = 0;
  }
  out.point_a = res.nearest_points[0];
  out.point_b = res.nearest_points[1];
  return out;
}

}  // namespace plankton::collision
