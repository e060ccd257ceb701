// SPDX-License-Identifier: MIT
// The compiled collision fits of the shipped robots: they bound the official collision meshes (when
// ../shared/robots is present), ABB's calibration pose and plankton's tuck pose are collision-free with only the
// SRDF pairs plus `yumi_checker_settings()`, random self-collision rates stay near the mesh rates, and Fetch's
// zero and official tuck poses are collision-free with its SRDF pairs only.
#include <catch2/catch.hpp>
#include <plankton/collision.hpp>
#include <plankton/kinematics/fetch.hpp>
#include <plankton/kinematics/yumi.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "support.hpp"

using namespace plankton;
using namespace plankton::collision;
using kinematics::Arm;
using kinematics::Shape;
using kinematics::ShapeType;
using kinematics::Yumi;
using C7 = Eigen::Matrix<double, 7, 1>;

namespace {
Yumi::Config both_arms(const C7& l, const C7& r) {
  Yumi::Config q = Yumi::Config::Zero();
  q.head<7>() = l;
  q.segment<7>(7) = r;
  return q;
}

// Vertices of a binary STL file.
std::vector<Vec3> stl_vertices(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  const std::vector<char> d((std::istreambuf_iterator<char>(f)), {});
  std::vector<Vec3> out;
  if (d.size() < 84) return out;
  std::uint32_t n = 0;
  std::memcpy(&n, d.data() + 80, 4);
  if (84 + 50 * static_cast<std::size_t>(n) != d.size()) return out;
  for (std::uint32_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      float v[3];
      std::memcpy(v, d.data() + 84 + 50 * static_cast<std::size_t>(i) + 12 + 12 * static_cast<std::size_t>(k), 12);
      out.emplace_back(v[0], v[1], v[2]);
    }
  return out;
}

bool inside(const Shape& s, const Vec3& p_link, double tol) {
  const Vec3 p = s.origin.inverse() * p_link;
  switch (s.type) {
    case ShapeType::box: return (p.cwiseAbs() - s.half_extents).maxCoeff() <= tol;
    case ShapeType::sphere: return p.norm() <= s.radius + tol;
    case ShapeType::capsule: {
      const double z = std::clamp(p.z(), -s.length / 2, s.length / 2);
      return (p - Vec3(0, 0, z)).norm() <= s.radius + tol;
    }
    case ShapeType::cylinder: return std::abs(p.z()) <= s.length / 2 + tol && p.head<2>().norm() <= s.radius + tol;
  }
  return false;
}

bool is_pair(const StateReport& r, const std::string& a, const std::string& b) {
  return (r.a == a && r.b == b) || (r.a == b && r.b == a);
}
}  // namespace

TEST_CASE("YuMi fits: every collision-mesh vertex lies inside its link's primitives", "[collision][yumi][fits]") {
  PLANKTON_REQUIRE_SHARED("robots");
  const auto dir = plankton::test::shared_dir() / "robots/yumi/meshes";
  const Yumi y;
  const std::map<std::string, std::string> mesh = {
      {"yumi_body", "coarse/body.stl"},          {"yumi_link_1_l", "coarse/link_1.stl"},
      {"yumi_link_2_l", "coarse/link_2.stl"},    {"yumi_link_3_l", "coarse/link_3.stl"},
      {"yumi_link_4_l", "coarse/link_4.stl"},    {"yumi_link_5_l", "coarse/link_5.stl"},
      {"yumi_link_6_l", "coarse/link_6.stl"},    {"yumi_link_7_l", "coarse/link_7.stl"},
      {"yumi_link_3_r", "coarse/link_3.stl"},    {"gripper_l_base", "gripper/coarse/base.stl"},
      {"gripper_r_finger_l", "gripper/coarse/finger.stl"}};
  for (const auto& [link, file] : mesh) {
    const auto pts = stl_vertices((dir / file).string());
    REQUIRE(pts.size() > 100);
    const auto& shapes = y.link(y.link_index(link)).shapes;
    REQUIRE_FALSE(shapes.empty());
    int outside = 0;
    for (const auto& p : pts) {
      bool in = false;
      for (const auto& s : shapes) in = in || inside(s, p, 1e-7);
      outside += !in;
    }
    INFO(link << ": " << outside << " of " << pts.size() << " vertices outside");
    CHECK(outside == 0);
  }
}

TEST_CASE("YuMi fits: calibration and tuck poses are collision-free with the SRDF pairs and one documented pair",
          "[collision][yumi][fits]") {
  const CheckerSettings preset = yumi_checker_settings();
  REQUIRE(preset.allowed_pairs.size() == 2);  // yumi_link_5_* - yumi_link_7_*, nothing else
  RobotChecker<Yumi> c(Yumi{}, World{}, preset);
  CHECK(c.always_colliding().empty());
  CHECK(c.static_collisions().empty());
  const C7 cl = kinematics::yumi_calibration_pose(Arm::left), cr = kinematics::yumi_calibration_pose(Arm::right);
  INFO(c.explain(both_arms(cl, cr)).describe());
  CHECK(c.is_valid(both_arms(cl, cr)));
  const C7 tl = kinematics::yumi_tuck_configuration(Arm::left), tr = kinematics::yumi_tuck_configuration(Arm::right);
  INFO(c.explain(both_arms(tl, tr)).describe());
  CHECK(c.is_valid(both_arms(tl, tr)));
  CHECK(c.self_clearance(both_arms(tl, tr)).distance > 0.002);
  CHECK((yumi_tuck_pose(Arm::left) - tl).norm() == 0.0);
  // mixed: one arm tucked, the other at calibration
  CHECK(c.is_valid(both_arms(tl, cr)));
  CHECK(c.is_valid(both_arms(cl, tr)));
  // the single-arm views (other arm tucked) agree
  for (Arm a : {Arm::left, Arm::right}) {
    auto arm = yumi_checker(a, World{});
    CHECK(arm.is_valid(kinematics::yumi_tuck_configuration(a)));
    CHECK(arm.is_valid(kinematics::yumi_calibration_pose(a)));
  }
  // the TCP of the tucked arm is beside the body, above its base plate
  const Vec3 t = Yumi{}.tcp(both_arms(tl, tr), Arm::left).translation();
  CHECK(t.y() > 0.15);
  CHECK(t.z() > 0.0);
}

TEST_CASE("YuMi fits: random self-collision rates are near the mesh rates", "[collision][yumi][fits]") {
  // Mesh rates measured with FCL on the official collision meshes (2000 random left-arm configurations, right
  // arm at the calibration pose): body-link 2 0.9%, link 2-link 4 0.2%, link 5-gripper base 9.1%.
  RobotChecker<Yumi> c(Yumi{}, World{}, yumi_checker_settings());
  const C7 cr = kinematics::yumi_calibration_pose(Arm::right);
  Rng rng(2024);
  const int n = 2000;
  int invalid = 0, body_l2 = 0, l2_l4 = 0, l5_g = 0;
  for (int k = 0; k < n; ++k) {
    C7 q;
    for (int i = 0; i < 7; ++i) q[i] = rng.uniform(c.robot().lower()[i], c.robot().upper()[i]);
    const auto r = c.explain(both_arms(q, cr));
    invalid += !r.valid();
    body_l2 += is_pair(r, "yumi_body", "yumi_link_2_l");
    l2_l4 += is_pair(r, "yumi_link_2_l", "yumi_link_4_l");
    l5_g += is_pair(r, "yumi_link_5_l", "gripper_l_base");
  }
  INFO("invalid " << invalid << ", body-l2 " << body_l2 << ", l2-l4 " << l2_l4 << ", l5-gripper " << l5_g << " of " << n);
  // before the mesh fits: body-link 2 65%, link 5-gripper base 42% (first violation), link 2-link 4 16%
  CHECK(body_l2 < n * 0.06);
  CHECK(l2_l4 < n * 0.04);
  CHECK(l5_g < n * 0.5);
  CHECK(invalid < n * 0.75);
  CHECK(invalid > n * 0.10);  // the mesh model itself collides in ~23% of these configurations
}

TEST_CASE("Fetch fits: zero and the official tuck pose are collision-free with the SRDF pairs only", "[collision][fetch][fits]") {
  RobotChecker<kinematics::Fetch> c(kinematics::Fetch{}, World{});  // default settings: robot ACM (SRDF) only
  kinematics::Fetch::Config zero = kinematics::Fetch::Config::Zero(), tuck;
  tuck << 0.05, 1.32, 1.40, -0.20, 1.72, 0.0, 1.66, 0.0;  // fetch_teleop tuck_arm.py
  INFO(c.explain(zero).describe());
  CHECK(c.is_valid(zero));
  INFO(c.explain(tuck).describe());
  CHECK(c.is_valid(tuck));
  CHECK(c.always_colliding().empty());
  CHECK(c.static_collisions().empty());
  // the same with the grippers open
  RobotChecker<kinematics::Fetch> open(kinematics::Fetch(kinematics::fetch_finger_max), World{});
  CHECK(open.is_valid(zero));
  CHECK(open.is_valid(tuck));
}
