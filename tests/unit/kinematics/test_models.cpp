// SPDX-License-Identifier: MIT
// Robot models: concept conformance, FK against the KINEMATICS.md reference tables and an independent
// URDF-chain product, Jacobian against finite differences, collision data, frozen joints, spec errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <plankton/kinematics.hpp>

using namespace plankton;
using namespace plankton::kinematics;

static_assert(assert_robot<YumiArm>());
static_assert(assert_robot<Yumi>());
static_assert(assert_robot<Fetch>());
static_assert(assert_robot<SerialChain<Eigen::Dynamic>>());
static_assert(YumiArm::dof == 7 && Fetch::dof == 8 && Yumi::dof == 16);

namespace {

struct RefRow {
  const char* robot;
  double q[8];
  const char* frame;
  double p[3];
  double quat[4];  // x y z w
};

// Reference values of ../shared/robots/KINEMATICS.md §1.6 (YuMi) and §2.5 (Fetch), printed there to 6 decimals.
// clang-format off
const RefRow kRef[] = {
#include "fk_reference.inc"
};
// clang-format on

// The calibration pose is printed rounded; it is defined in degrees (j2 = -130, j7 = +-135, j3 = 30, j5 = 40).
double exact(double v) {
  const double deg = v * 180.0 / M_PI;
  const double r = std::round(deg);
  return std::abs(deg - r) < 1e-3 && std::abs(r) > 1 ? r * M_PI / 180.0 : v;
}

template <class R>
Pose frame_pose(const R& r, const typename R::Config& q, const std::string& frame) {
  if (frame.rfind("TCP", 0) == 0) return r.tcp(q);
  auto ws = r.make_workspace();
  r.fk(q, ws);
  const int i = r.link_index(frame);
  REQUIRE(i >= 0);
  return ws.link_pose(i);
}

void check_ref(const Pose& T, const RefRow& row) {
  INFO(row.robot << " " << row.frame);
  for (int k = 0; k < 3; ++k) CHECK(T.translation()[k] == Approx(row.p[k]).margin(1e-6));
  Quat q(T.rotation());
  Quat r(row.quat[3], row.quat[0], row.quat[1], row.quat[2]);
  if (q.coeffs().dot(r.coeffs()) < 0) q.coeffs() = -q.coeffs();
  for (int k = 0; k < 4; ++k) CHECK(q.coeffs()[k] == Approx(r.coeffs()[k]).margin(1e-6));
}

// Independent FK: the plain URDF product Trans(xyz) Rz Ry Rx AngleAxis(q, axis) along the parent links.
template <class Rows>
Pose naive_fk(const Rows& rows, const std::string& base, const std::string& link,
              const std::vector<std::pair<std::string, double>>& values) {
  for (const auto& r : rows) {
    if (link != r.child) continue;
    double v = 0;
    std::string driver = r.mimic[0] ? std::string(r.mimic) : std::string(r.name);
    for (const auto& [n, x] : values)
      if (n == driver) v = r.mimic[0] ? r.multiplier * x + r.offset : x;
    Pose T = Pose::Identity();
    T.translation() = Vec3(r.xyz[0], r.xyz[1], r.xyz[2]);
    T.linear() = (Eigen::AngleAxisd(r.rpy[2], Vec3::UnitZ()) * Eigen::AngleAxisd(r.rpy[1], Vec3::UnitY()) *
                  Eigen::AngleAxisd(r.rpy[0], Vec3::UnitX()))
                     .toRotationMatrix();
    const Vec3 axis = Vec3(r.axis[0], r.axis[1], r.axis[2]).normalized();
    Pose M = Pose::Identity();
    if (r.type == JointType::prismatic) M.translation() = axis * v;
    else if (r.type != JointType::fixed) M.linear() = Eigen::AngleAxisd(v, axis).toRotationMatrix();
    return naive_fk(rows, base, r.parent, values) * T * M;
  }
  REQUIRE(link == base);
  return Pose::Identity();
}

template <class R>
std::vector<std::pair<std::string, double>> named(const R& r, const typename R::Config& q) {
  std::vector<std::pair<std::string, double>> v;
  for (int i = 0; i < r.num_dof(); ++i) v.emplace_back(std::string(r.joint_names()[static_cast<std::size_t>(i)]), q[i]);
  return v;
}

template <class R>
void check_jacobian(const R& r, Rng& rng, int samples) {
  int bad = 0;
  for (int s = 0; s < samples; ++s) {
    const auto q = r.random_config(rng);
    const auto J = r.jacobian(q);
    const double h = 1e-6;
    for (int i = 0; i < r.num_dof(); ++i) {
      auto qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Pose Tp = r.tcp(qp), Tm = r.tcp(qm);
      Eigen::Matrix<double, 6, 1> fd;
      fd.head<3>() = (Tp.translation() - Tm.translation()) / (2 * h);
      const Eigen::AngleAxisd aa(Eigen::Matrix3d(Tp.linear() * Tm.linear().transpose()));
      fd.tail<3>() = aa.angle() * aa.axis() / (2 * h);
      if ((fd - J.col(i)).cwiseAbs().maxCoeff() > 1e-6) ++bad;
    }
  }
  CHECK(bad == 0);
}

}  // namespace

TEST_CASE("FK matches the KINEMATICS.md reference tables", "[kinematics][fk]") {
  const YumiArm left(Arm::left), right(Arm::right);
  const Fetch fetch;
  int checked = 0;
  for (const auto& row : kRef) {
    const std::string robot = row.robot;
    if (robot == "fetch") {
      Fetch::Config q;
      for (int i = 0; i < 8; ++i) q[i] = row.q[i];
      check_ref(frame_pose(fetch, q, row.frame), row);
    } else {
      YumiArm::Config q;
      for (int i = 0; i < 7; ++i) q[i] = exact(row.q[i]);
      check_ref(frame_pose(robot == "yumi_left" ? left : right, q, row.frame), row);
    }
    ++checked;
  }
  CHECK(checked == 54);
}

TEST_CASE("FK equals an independent URDF-chain product to 1e-12", "[kinematics][fk]") {
  Rng rng(11);
  const YumiArm left(Arm::left, 0.013);
  const Fetch fetch(0.021);
  for (int s = 0; s < 200; ++s) {
    const auto q = left.random_config(rng);
    auto ws = left.make_workspace();
    left.fk(q, ws);
    auto values = named(left, q);
    const auto other = left.other_arm();
    for (int i = 0; i < 7; ++i) values.emplace_back(kinematics::detail::yumi_arm_joints(Arm::right)[static_cast<std::size_t>(i)], other[i]);
    values.emplace_back("gripper_l_joint", 0.013);
    values.emplace_back("gripper_r_joint", 0.013);
    for (int i = 0; i < left.link_count(); ++i) {
      const Pose T = naive_fk(kinematics::detail::yumi_data::joints, "yumi_body", std::string(left.link(i).name), values);
      REQUIRE((T.matrix() - ws.link_pose(i).matrix()).cwiseAbs().maxCoeff() < 1e-12);
    }
    const auto qf = fetch.random_config(rng);
    auto wf = fetch.make_workspace();
    fetch.fk(qf, wf);
    auto vf = named(fetch, qf);
    vf.emplace_back("l_gripper_finger_joint", 0.021);
    vf.emplace_back("r_gripper_finger_joint", 0.021);
    for (int i = 0; i < fetch.link_count(); ++i) {
      const Pose T = naive_fk(kinematics::detail::fetch_data::joints, "base_link", std::string(fetch.link(i).name), vf);
      REQUIRE((T.matrix() - wf.link_pose(i).matrix()).cwiseAbs().maxCoeff() < 1e-12);
    }
    // tcp() (path-only FK) agrees with the full FK.
    REQUIRE((left.tcp(q).matrix() - (ws.link_pose(left.tcp_link()) * left.tcp_offset()).matrix()).norm() < 1e-14);
    REQUIRE((fetch.tcp(qf).matrix() - wf.link_pose(fetch.tcp_link()).matrix()).norm() < 1e-14);
  }
}

TEST_CASE("the whole YuMi and the arm views agree", "[kinematics][fk]") {
  const Yumi whole;
  const YumiArm left(Arm::left), right(Arm::right);
  Rng rng(5);
  for (int s = 0; s < 50; ++s) {
    Yumi::Config q = whole.random_config(rng);
    const YumiArm::Config ql = q.head<7>(), qr = q.segment<7>(7);
    CHECK((whole.tcp(q, Arm::left).matrix() - left.tcp(ql).matrix()).norm() < 1e-12);
    CHECK((whole.tcp(q, Arm::right).matrix() - right.tcp(qr).matrix()).norm() < 1e-12);
    CHECK((whole.tcp(q).matrix() - left.tcp(ql).matrix()).norm() < 1e-12);
  }
  CHECK(whole.joint_names()[14] == "gripper_l_joint");
  CHECK(whole.joint_names()[2] == "yumi_joint_7_l");
  CHECK(left.joint_names()[2] == "yumi_joint_7_l");
  CHECK(right.joint_names()[6] == "yumi_joint_6_r");
}

TEST_CASE("Jacobian equals finite differences of FK", "[kinematics][jacobian]") {
  Rng rng(7);
  check_jacobian(YumiArm(Arm::left), rng, 1000);
  check_jacobian(YumiArm(Arm::right), rng, 1000);
  check_jacobian(Fetch(), rng, 1000);
  check_jacobian(Yumi(), rng, 200);
}

TEST_CASE("limits, names and provenance of the models", "[kinematics][models]") {
  const Fetch f;
  CHECK(f.joint_names()[0] == "torso_lift_joint");
  CHECK(f.joint_names()[7] == "wrist_roll_joint");
  CHECK(f.upper()[0] == Approx(0.38615));
  CHECK(f.lower()[3] == Approx(-M_PI));  // continuous joints: planning range [-pi, pi]
  CHECK(f.upper()[5] == Approx(M_PI));
  CHECK(f.max_acceleration()[0] == Approx(0.5));
  CHECK(f.max_acceleration()[6] == Approx(2.5));
  CHECK(f.max_velocity()[1] == Approx(1.256));
  const YumiArm y(Arm::right);
  CHECK(y.lower()[1] == Approx(-2.50454747661));
  CHECK(y.upper()[4] == Approx(5.06145483078));
  CHECK(y.max_velocity()[5] == Approx(6.98131700798));
  CHECK((y.max_acceleration().array() > 0).all());
}

TEST_CASE("collision data: shapes, allowed pairs, gripper links", "[kinematics][collision]") {
  const YumiArm y(Arm::left);
  const int body = y.link_index("yumi_body");
  REQUIRE(body == 0);
  CHECK(y.link(body).shapes.size() == 53);  // mesh cells (tools/gen_robot_data.py yumi_mesh_fits)
  for (int i = 0; i < y.link_count(); ++i) {
    const std::string n(y.link(i).name);
    const auto& sh = y.link(i).shapes;
    if (n.rfind("yumi_link_", 0) == 0 || n.rfind("gripper_", 0) == 0) {
      CHECK(sh.size() >= 1);
      CHECK(sh.size() <= 4);
    }
    for (const auto& s : sh) {  // well-formed primitives of a few centimetres
      CHECK(s.origin.linear().determinant() == Approx(1.0));
      if (s.type == ShapeType::box) CHECK((s.half_extents.array() > 0).all());
      if (s.type != ShapeType::box) CHECK(s.radius > 0.0);
      if (s.type != ShapeType::box) CHECK(s.radius < 0.1);
    }
  }
  const int l1 = y.link_index("yumi_link_1_l"), l2 = y.link_index("yumi_link_2_l"), l4 = y.link_index("yumi_link_4_l");
  const int l6 = y.link_index("yumi_link_6_l"), r6 = y.link_index("yumi_link_6_r");
  // left and right links carry the same primitives (same meshes, same link frames)
  REQUIRE(y.link(l6).shapes.size() == y.link(r6).shapes.size());
  for (std::size_t k = 0; k < y.link(l6).shapes.size(); ++k)
    CHECK(y.link(l6).shapes[k].origin.isApprox(y.link(r6).shapes[k].origin));
  // link 5: base ring, plate, and two cylinders about the joint-5 axis (link-5 y)
  const auto& l5 = y.link(y.link_index("yumi_link_5_l")).shapes;
  REQUIRE(l5.size() == 4);
  CHECK(l5[3].type == ShapeType::cylinder);
  CHECK(std::abs((l5[3].origin.linear() * Vec3::UnitZ()).y()) == Approx(1.0));
  CHECK(y.allowed_collision(l1, l2));  // adjacent
  CHECK(y.allowed_collision(l2, l1));
  CHECK(!y.allowed_collision(l6, r6));
  CHECK(!y.allowed_collision(l1, l6));
  CHECK(y.allowed_collision(y.link_index("gripper_l_base"), l4));  // SRDF "Never"
  REQUIRE(y.gripper_links().size() == 2);
  CHECK(y.link(y.gripper_links()[0]).name == "gripper_l_finger_r");
  const Fetch f;
  const int wheel = f.link_index("r_wheel_link");
  CHECK(f.link(wheel).shapes[0].type == ShapeType::cylinder);
  CHECK(f.allowed_collision(f.link_index("base_link"), f.link_index("bellows_link")));
  CHECK(!f.allowed_collision(f.link_index("gripper_link"), f.link_index("base_link")));
  CHECK(f.link(f.link_index("shoulder_pan_link")).parent == f.link_index("torso_lift_link"));
  // Capsule construction: the segment endpoints map back.
  const Shape c = Shape::capsule_from_segment(Vec3(0, 0, 1), Vec3(1, 0, 1), 0.1);
  CHECK(c.length == Approx(1.0));
  CHECK((c.origin * Vec3(0, 0, 0.5) - Vec3(1, 0, 1)).norm() < 1e-12);
}

TEST_CASE("gripper opening and the other arm are view state", "[kinematics][fk]") {
  YumiArm y(Arm::left);
  const YumiArm::Config q = yumi_calibration_pose(Arm::left);
  auto ws = y.make_workspace();
  y.fk(q, ws);
  const int fr = y.link_index("gripper_l_finger_r"), base = y.link_index("gripper_l_base");
  const Vec3 closed = (ws.link_pose(base).inverse() * ws.link_pose(fr)).translation();
  y.set_gripper(0.02);
  CHECK(y.gripper() == Approx(0.02));
  y.fk(q, ws);
  const Vec3 open = (ws.link_pose(base).inverse() * ws.link_pose(fr)).translation();
  CHECK((open - closed - Vec3(-0.02, 0, 0)).norm() < 1e-12);  // finger_r moves along -x of gripper_l_base
  const int fl = y.link_index("gripper_l_finger_l");
  CHECK((ws.link_pose(base).inverse() * ws.link_pose(fl)).translation().x() == Approx(0.02));  // mimic
  y.set_gripper(1.0);
  CHECK(y.gripper() == Approx(yumi_finger_max));
  const int r7 = y.link_index("yumi_link_7_r");
  const Vec3 before = ws.link_pose(r7).translation();
  y.set_other_arm(YumiArm::Config::Zero());
  y.fk(q, ws);
  CHECK((ws.link_pose(r7).translation() - Vec3(0.564465, 0.001530, 0.418386)).norm() < 1e-6);
  CHECK((ws.link_pose(r7).translation() - before).norm() > 0.1);
  CHECK_THROWS_AS(y.set_frozen("yumi_joint_1_l", 0.0), InputError);  // a configuration joint is not frozen
}

TEST_CASE("SerialChain in a few lines, and spec errors", "[kinematics][chain]") {
  ChainSpec s;
  s.base = "base";
  s.joints = {make_joint("j1", JointType::revolute, "base", "l1", {0, 0, 0.3}, {0, 0, 0}, {0, 0, 1}, -3, 3, 2, 5),
              make_joint("j2", JointType::revolute, "l1", "l2", {0, 0, 0.2}, {0, 0, 0}, {0, 1, 0}, -2, 2, 2, 5),
              make_joint("j3", JointType::prismatic, "l2", "l3", {0.1, 0, 0}, {0, 0, 0}, {1, 0, 0}, 0, 0.5, 1, 2),
              make_joint("tool", JointType::fixed, "l3", "tip", {0.05, 0, 0}, {0, 0, 0})};
  const SerialChain<3> arm(s);
  CHECK(arm.link_count() == 5);
  CHECK(arm.tcp_link() == arm.link_index("tip"));
  const Pose T = arm.tcp(Eigen::Vector3d(0, 0, 0.2));
  CHECK((T.translation() - Vec3(0.35, 0, 0.5)).norm() < 1e-12);
  const Pose T2 = arm.tcp(Eigen::Vector3d(M_PI / 2, 0, 0));
  CHECK((T2.translation() - Vec3(0, 0.15, 0.5)).norm() < 1e-12);
  const SerialChain<Eigen::Dynamic> dyn(s);
  CHECK(dyn.num_dof() == 3);
  Rng rng(3);
  check_jacobian(arm, rng, 100);
  check_jacobian(dyn, rng, 100);
  const SerialChain<3> copy = arm;  // names stay valid in copies (shared storage)
  CHECK(copy.link(2).name == "l2");
  CHECK(copy.joint_names()[1] == "j2");

  auto expect = [](ChainSpec spec, const std::string& id) {
    try {
      SerialChain<Eigen::Dynamic> c(spec);
      FAIL("no error for " << id);
    } catch (const InputError& e) {
      CHECK(e.id() == id);
    }
  };
  ChainSpec bad = s;
  bad.joints[1].parent = "nowhere";
  expect(bad, "plankton.kinematics.chain.unknown_parent");
  bad = s;
  bad.joints[2].child = "l1";
  expect(bad, "plankton.kinematics.chain.duplicate_link");
  bad = s;
  bad.joints[0].axis = Vec3::Zero();
  expect(bad, "plankton.kinematics.chain.bad_axis");
  bad = s;
  bad.joints[0].lower = 4;
  expect(bad, "plankton.kinematics.chain.bad_limits");
  bad = s;
  bad.tcp_link = "nope";
  expect(bad, "plankton.kinematics.chain.unknown_link");
  bad = s;
  bad.config = {"j1", "tool"};
  expect(bad, "plankton.kinematics.chain.fixed_in_config");
  CHECK_THROWS_AS(SerialChain<2>(s), InputError);  // dof mismatch
}
