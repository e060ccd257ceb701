// SPDX-License-Identifier: MIT
// Runtime URDF loader: same chains as the compiled models (when ../shared/robots is present) and located errors.
#include <catch2/catch.hpp>

#include <plankton/kinematics.hpp>

#include "support.hpp"

#ifdef PLANKTON_WITH_URDF

using namespace plankton;
using namespace plankton::kinematics;

TEST_CASE("URDF loader builds the same chains as the compiled models", "[kinematics][urdf]") {
  PLANKTON_REQUIRE_SHARED("robots");
  const auto dir = plankton::test::shared_dir() / "robots";
  Rng rng(1);
  for (Arm arm : {Arm::left, Arm::right}) {
    const std::string s = arm == Arm::left ? "l" : "r";
    UrdfOptions o;
    o.tcp_offset = translation(0, 0, yumi_tcp_z);
    const auto chain = load_urdf((dir / "yumi/urdf/yumi.urdf").string(), "yumi_body", "gripper_" + s + "_base", o);
    const YumiArm model(arm);
    REQUIRE(chain.num_dof() == 7);
    for (int i = 0; i < 7; ++i) CHECK(chain.joint_names()[static_cast<std::size_t>(i)] == model.joint_names()[static_cast<std::size_t>(i)]);
    CHECK(chain.lower().isApprox(Eigen::VectorXd(model.lower())));
    CHECK(chain.max_velocity().isApprox(Eigen::VectorXd(model.max_velocity())));
    for (int k = 0; k < 500; ++k) {
      const auto q = model.random_config(rng);
      const Eigen::VectorXd qd = q;
      REQUIRE((chain.tcp(qd).matrix() - model.tcp(q).matrix()).cwiseAbs().maxCoeff() < 1e-12);
      REQUIRE((chain.jacobian(qd) - model.jacobian(q)).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
  const auto fchain = load_urdf((dir / "fetch/robots/fetch.urdf").string(), "base_link", "gripper_link");
  const Fetch fetch;
  REQUIRE(fchain.num_dof() == 8);
  CHECK(fchain.joint_names()[0] == "torso_lift_joint");
  CHECK(fchain.lower()[3] == Approx(-M_PI));  // continuous: default planning range
  for (int k = 0; k < 500; ++k) {
    const auto q = fetch.random_config(rng);
    const Eigen::VectorXd qd = q;
    REQUIRE((fchain.tcp(qd).matrix() - fetch.tcp(q).matrix()).cwiseAbs().maxCoeff() < 1e-12);
  }
  // The numeric solver works on the loaded chain.
  const auto ik = make_ik(fchain);
  const Fetch::Config q = fetch.random_config(rng);
  IkOptions io;
  io.budget = Budget::of_iterations(300);
  const auto res = ik.ik_near(fchain.tcp(Eigen::VectorXd(q)), Eigen::VectorXd(fchain.lower() + fchain.upper()) / 2, io);
  CHECK(res.ok());
}

namespace {
std::string expect_error(const std::string& text, const std::string& base = "a", const std::string& tip = "c") {
  try {
    (void)parse_urdf(text, base, tip, {}, "test.urdf");
  } catch (const InputError& e) {
    return e.id() + " @ " + e.location().to_string();
  }
  return "no error";
}
const char* kGood = R"(<robot name="r">
  <link name="a"/><link name="b"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision></link>
  <link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="2"/></joint>
  <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" velocity="1"/></joint>
</robot>)";
}  // namespace

TEST_CASE("URDF loader: a small valid document", "[kinematics][urdf]") {
  const auto c = parse_urdf(kGood, "a", "c");
  CHECK(c.num_dof() == 2);
  const int b = c.link_index("b");
  REQUIRE(c.link(b).shapes.size() == 1);
  CHECK(c.link(b).shapes[0].type == ShapeType::box);
  CHECK(c.link(b).shapes[0].half_extents.z() == Approx(0.15));
  Eigen::VectorXd q(2);
  q << 0.3, 0.2;
  CHECK((c.tcp(q).translation() - Vec3(0.2 * std::cos(0.3), 0.2 * std::sin(0.3), 0.1)).norm() < 1e-12);
}

TEST_CASE("URDF loader: malformed inputs give located errors", "[kinematics][urdf]") {
  std::string s = kGood;
  CHECK(expect_error("<robot><link name=\"a\"></robot>").rfind("plankton.kinematics.urdf.xml @ test.urdf:1:", 0) == 0);
  CHECK(expect_error("<nothing/>").rfind("plankton.kinematics.urdf.no_robot", 0) == 0);
  CHECK(expect_error(kGood, "a", "zz").rfind("plankton.kinematics.urdf.unknown_link", 0) == 0);
  CHECK(expect_error(kGood, "c", "a").rfind("plankton.kinematics.urdf.no_path", 0) == 0);
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = kGood;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::string e1 = expect_error(with("type=\"revolute\"", "type=\"floating\""));
  CHECK(e1.rfind("plankton.kinematics.urdf.unsupported_joint_type @ test.urdf:4:", 0) == 0);
  CHECK(e1.find("joint[j1]/@type") != std::string::npos);
  const std::string e2 = expect_error(with("lower=\"-1\"", "lower=\"-1x\""));
  CHECK(e2.rfind("plankton.kinematics.urdf.bad_number", 0) == 0);
  CHECK(e2.find("joint[j1]/limit/@lower") != std::string::npos);
  CHECK(expect_error(with("xyz=\"0 0 1\"", "xyz=\"0 0\"")).rfind("plankton.kinematics.urdf.bad_vector", 0) == 0);
  CHECK(expect_error(with("xyz=\"0 0 1\"", "xyz=\"0 0 0\"")).rfind("plankton.kinematics.urdf.bad_axis", 0) == 0);
  CHECK(expect_error(with("<limit lower=\"-1\" upper=\"1\" velocity=\"2\"/>", "")).rfind("plankton.kinematics.urdf.missing_limit", 0) == 0);
  CHECK(expect_error(with("lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\"")).rfind("plankton.kinematics.urdf.bad_limits", 0) == 0);
  CHECK(expect_error(with("<joint name=\"j1\" type", "<joint type")).rfind("plankton.kinematics.urdf.missing_attribute", 0) == 0);
  try {
    (void)load_urdf("/nonexistent/robot.urdf", "a", "b");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.id() == "plankton.kinematics.urdf.file_not_found");
  }
}

#else
TEST_CASE("URDF loader is disabled in this build", "[kinematics][urdf]") {
  WARN("skipped: built without PLANKTON_WITH_URDF (pugixml)");
}
#endif
