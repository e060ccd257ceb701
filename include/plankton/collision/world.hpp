// SPDX-License-Identifier: MIT
/// @file collision/world.hpp
/// The collision world: static objects with string ids in an FCL dynamic AABB tree
/// (`fcl::DynamicAABBTreeCollisionManagerd`), with add / remove / pose updates and queries against a `Body`.
///
/// **Thread safety.** `const` queries (`collides`, `first_hit`, `distance`, ...) only read the tree and
/// the objects, so any number of threads may query one `World` while nobody mutates it. Mutating calls
/// (`add`, `remove`, `set_pose`) need exclusive access. A copy (`World w2 = w;`) shares every FCL *geometry*
/// (immutable) and rebuilds the FCL objects and the tree: O(n log n), no geometry is rebuilt.
#pragma once

#include <fcl/fcl.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <plankton/collision/body.hpp>
#include <plankton/collision/geometry.hpp>
#include <plankton/core/error.hpp>
#include <plankton/core/pose.hpp>

namespace plankton::collision {

/// One static object of a world.
struct WorldObject {
  std::string id;  ///< unique id ("work_table", "plank_3")
  Body body;       ///< geometry + pose + FCL object
};

/// Closest pair found by a distance query.
struct DistanceReport {
  double distance = std::numeric_limits<double>::infinity();  ///< separation (<= 0: contact); inf if nothing
  std::string a;                                               ///< first id (query side)
  std::string b;                                               ///< second id (world side)
  Vec3 point_a{0, 0, 0};                                       ///< closest point on a
  Vec3 point_b{0, 0, 0};                                       ///< closest point on b
};

/// Static obstacles with ids, kept in an FCL dynamic AABB tree.
class World {
 public:
  /// Worlds with at most this many objects are scanned linearly (tight AABBs); larger ones use the FCL tree.
  static constexpr std::size_t linear_threshold = 16;

  World() = default;
  /// Copy: shares FCL geometries, rebuilds objects and the broadphase tree.
  World(const World& o) { copy_from(o); }
  /// Copy-assign (see copy constructor).
  World& operator=(const World& o) {
    if (this != &o) {
      manager_.clear();
      objects_.clear();
      copy_from(o);
      ++version_;  // the contents changed: caches keyed on version() must not survive an assignment
    }
    return *this;
  }
  /// Move: the tree keeps pointing at the same (heap-allocated) objects.
  World(World&& o) noexcept { *this = std::move(o); }
  /// Move-assign.
  World& operator=(World&& o) noexcept {
    if (this != &o) {
      manager_.clear();
      objects_ = std::move(o.objects_);
      o.manager_.clear();
      rebuild();
      version_ = std::max(version_, o.version_) + 1;
      ++o.version_;
    }
    return *this;
  }
  ~World() { manager_.clear(); }

  /// Add an object; throws `InputError` `plankton.collision.duplicate_id` / `plankton.collision.invalid_geometry`.
  void add(std::string id, const Geometry& g, const Pose& pose) {
    if (find_index(id)) throw InputError("plankton.collision.duplicate_id", {"", 0, 0, id}, "object id '" + id + "' already exists");
    validate(g, id);
    add_body(std::move(id), Body(g, pose));
  }
  /// Add an already built body (its FCL geometry is reused).
  void add(std::string id, Body body) {
    if (find_index(id)) throw InputError("plankton.collision.duplicate_id", {"", 0, 0, id}, "object id '" + id + "' already exists");
    validate(body.geometry(), id);
    add_body(std::move(id), std::move(body));
  }
  /// Remove an object; returns false if the id is unknown.
  bool remove(std::string_view id) {
    auto i = find_index(id);
    if (!i) return false;
    manager_.unregisterObject(&objects_[*i]->body.fcl_object());
    objects_.erase(objects_.begin() + static_cast<std::ptrdiff_t>(*i));
    ++version_;
    return true;
  }
  /// Remove and return an object (e.g. a plank being picked up); nullopt if unknown.
  std::optional<WorldObject> take(std::string_view id) {
    auto i = find_index(id);
    if (!i) return std::nullopt;
    manager_.unregisterObject(&objects_[*i]->body.fcl_object());
    WorldObject out = std::move(*objects_[*i]);
    objects_.erase(objects_.begin() + static_cast<std::ptrdiff_t>(*i));
    out.body.fcl_object().setUserData(nullptr);
    ++version_;
    return out;
  }
  /// Move an object; throws `InputError` `plankton.collision.unknown_id`.
  void set_pose(std::string_view id, const Pose& pose) {
    auto i = find_index(id);
    if (!i) throw InputError("plankton.collision.unknown_id", {"", 0, 0, std::string(id)}, "no object '" + std::string(id) + "'");
    objects_[*i]->body.set_pose(pose);
    objects_[*i]->body.sync();
    manager_.update(&objects_[*i]->body.fcl_object());
    ++version_;
  }
  /// Remove every object.
  void clear() {
    manager_.clear();
    objects_.clear();
    ++version_;
  }
  /// Incremented by every mutation (add/remove/take/set_pose/clear): lets users cache per-world results.
  [[nodiscard]] std::uint64_t version() const noexcept { return version_; }

  /// Number of objects.
  [[nodiscard]] std::size_t size() const noexcept { return objects_.size(); }
  /// True if there is no object.
  [[nodiscard]] bool empty() const noexcept { return objects_.empty(); }
  /// True if an object has this id.
  [[nodiscard]] bool contains(std::string_view id) const noexcept { return find_index(id).has_value(); }
  /// The object with this id, or nullptr.
  [[nodiscard]] const WorldObject* find(std::string_view id) const noexcept {
    auto i = find_index(id);
    return i ? objects_[*i].get() : nullptr;
  }
  /// The i-th object (insertion order).
  [[nodiscard]] const WorldObject& object(std::size_t i) const noexcept { return *objects_[i]; }
  /// Ids in insertion order.
  [[nodiscard]] std::vector<std::string> ids() const {
    std::vector<std::string> out;
    for (const auto& o : objects_) out.push_back(o->id);
    return out;
  }

  /// The first world object intersecting `query`, or nullptr. `narrow_tests` (optional) counts narrowphase calls;
  /// objects whose id is in `skip` (optional) are ignored. Broadphase: FCL dynamic AABB tree, then tight AABBs.
  [[nodiscard]] const WorldObject* first_hit(const Body& query, Narrowphase mode = Narrowphase::analytic,
                                             std::uint64_t* narrow_tests = nullptr,
                                             const std::vector<std::string>* skip = nullptr) const noexcept {
    if (objects_.empty()) return nullptr;
    HitData d{&query, mode, nullptr, narrow_tests, skip && !skip->empty() ? skip : nullptr};
    if (objects_.size() <= linear_threshold) {  // a flat scan of tight AABBs beats the tree for small worlds
      for (const auto& o : objects_)
        if (test(d, o.get())) return d.hit;
      return nullptr;
    }
    manager_.collide(const_cast<fcl::CollisionObjectd*>(&query.fcl_object()), &d, &hit_callback);
    return d.hit;
  }
  /// True if `query` intersects any object.
  [[nodiscard]] bool collides(const Body& query, Narrowphase mode = Narrowphase::analytic) const noexcept {
    return first_hit(query, mode) != nullptr;
  }
  /// Every object intersecting `query` (ids, insertion order); for reports, not for hot loops.
  [[nodiscard]] std::vector<std::string> all_hits(const Body& query, Narrowphase mode = Narrowphase::analytic,
                                                  const std::vector<std::string>* skip = nullptr) const {
    std::vector<std::string> out;
    for (const auto& o : objects_)
      if ((!skip || std::find(skip->begin(), skip->end(), o->id) == skip->end()) && intersect(query, o->body, mode))
        out.push_back(o->id);
    return out;
  }
  /// Closest world object to `query` (named `query_id` in the report). Exhaustive over objects (exact).
  [[nodiscard]] DistanceReport distance(const Body& query, std::string_view query_id = "",
                                        Narrowphase mode = Narrowphase::analytic) const {
    DistanceReport best;
    for (const auto& o : objects_) {
      const PairDistance d = collision::distance(query, o->body, mode);
      if (d.distance < best.distance) {
        best.distance = d.distance;
        best.a = std::string(query_id);
        best.b = o->id;
        best.point_a = d.point_a;
        best.point_b = d.point_b;
      }
    }
    return best;
  }

 private:
  struct HitData {
    const Body* query;
    Narrowphase mode;
    const WorldObject* hit;
    std::uint64_t* narrow_tests;
    const std::vector<std::string>* skip;
  };
  static bool hit_callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    auto* d = static_cast<HitData*>(data);
    fcl::CollisionObjectd* mine = o1 == &d->query->fcl_object() ? o2 : o1;
    return test(*d, static_cast<const WorldObject*>(mine->getUserData()));
  }
  static bool test(HitData& dd, const WorldObject* obj) noexcept {
    HitData* d = &dd;
    if (!obj) return false;
    if (!obj->body.aabb().overlaps(d->query->aabb())) return false;
    if (d->skip && std::find(d->skip->begin(), d->skip->end(), obj->id) != d->skip->end()) return false;
    if (d->narrow_tests) ++*d->narrow_tests;
    if (intersect(*d->query, obj->body, d->mode)) {
      d->hit = obj;
      return true;  // stop
    }
    return false;
  }
  static void validate(const Geometry& g, const std::string& id) {
    auto bad = [&](const std::string& what) {
      throw InputError("plankton.collision.invalid_geometry", {"", 0, 0, id}, what);
    };
    switch (g.kind) {
      case ShapeKind::box:
        if (!(g.half_extents.minCoeff() > 0) || !g.half_extents.allFinite()) bad("box sizes must be positive");
        break;
      case ShapeKind::capsule:
      case ShapeKind::cylinder:
        if (!(g.radius > 0) || !(g.length >= 0) || !std::isfinite(g.radius) || !std::isfinite(g.length))
          bad("radius must be positive and length non-negative");
        break;
      case ShapeKind::sphere:
        if (!(g.radius > 0) || !std::isfinite(g.radius)) bad("radius must be positive");
        break;
      case ShapeKind::mesh:
        if (!g.mesh || g.mesh->triangles.empty()) bad("mesh has no triangles");
        for (const auto& t : g.mesh->triangles)
          for (int v : t)
            if (v < 0 || static_cast<std::size_t>(v) >= g.mesh->vertices.size()) bad("mesh triangle index out of range");
        break;
    }
  }
  [[nodiscard]] std::optional<std::size_t> find_index(std::string_view id) const noexcept {
    for (std::size_t i = 0; i < objects_.size(); ++i)
      if (objects_[i]->id == id) return i;
    return std::nullopt;
  }
  void add_body(std::string id, Body body) {
    auto o = std::make_unique<WorldObject>(WorldObject{std::move(id), std::move(body)});
    o->body.fcl_object().setUserData(o.get());
    manager_.registerObject(&o->body.fcl_object());
    manager_.setup();
    objects_.push_back(std::move(o));
    ++version_;
  }
  void copy_from(const World& o) {
    for (const auto& obj : o.objects_) {
      auto c = std::make_unique<WorldObject>(WorldObject{obj->id, obj->body});
      c->body.fcl_object().setUserData(c.get());
      objects_.push_back(std::move(c));
    }
    rebuild();
  }
  void rebuild() {
    manager_.clear();
    std::vector<fcl::CollisionObjectd*> v;
    v.reserve(objects_.size());
    for (auto& obj : objects_) v.push_back(&obj->body.fcl_object());
    if (!v.empty()) manager_.registerObjects(v);
    manager_.setup();
  }

  std::vector<std::unique_ptr<WorldObject>> objects_;
  std::uint64_t version_ = 0;
  fcl::DynamicAABBTreeCollisionManagerd manager_;
};

}  // namespace plankton::collision
