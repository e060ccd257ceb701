// SPDX-License-Identifier: MIT
// docs/index.md "Embed plankton in your robot stack": your own robot, validity checker, pose generator and
// structure format, each plugged in through a concept (compiled by ctest's build, not run).
#include <plankton/keva.hpp>
#include <plankton/kinematics.hpp>
#include <plankton/motion.hpp>
#include <plankton/tamp/generator.hpp>

#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

using namespace plankton;

// 1. Your robot: URDF-style joints in a ChainSpec (or load_urdf at run time); SerialChain models the Robot concept.
kinematics::SerialChain<3> my_arm() {
  using namespace plankton::kinematics;
  ChainSpec spec;
  spec.base = "base";
  spec.joints = {
      make_joint("shoulder", JointType::revolute, "base", "upper", {0, 0, 0.3}, {0, 0, 0}, {0, 0, 1}, -3, 3, 2, 4),
      make_joint("elbow", JointType::revolute, "upper", "fore", {0, 0, 0.1}, {1.5707963267948966, 0, 0}, {0, 0, 1}, -2, 2, 2, 4),
      make_joint("wrist", JointType::revolute, "fore", "hand", {0.35, 0, 0}, {0, 0, 0}, {0, 0, 1}, -2.5, 2.5, 2, 4),
      make_joint("tool", JointType::fixed, "hand", "tip", {0.2, 0, 0}, {0, 0, 0})};
  spec.shapes = {{"fore", Shape::capsule_from_segment({0, 0, 0}, {0.35, 0, 0}, 0.04)}};
  return SerialChain<3>(spec);
}
static_assert(kinematics::assert_robot<kinematics::SerialChain<3>>());

// 2. Your validity checker: anything with `bool is_valid(const State&)` (here: the tool stays above a table).
struct AboveTable {
  const kinematics::SerialChain<3>* arm;
  double table_z = 0.05;
  bool is_valid(const Eigen::Vector3d& q) const { return arm->tcp(q).translation().z() > table_z; }
};

// 3. Your pose generator: a lazy, seeded source of candidates (the tamp::Generator concept).
struct RingOfGrasps {
  using value_type = Pose;
  int k = 0, n = 8;
  std::optional<Pose> next() {
    if (k >= n) return std::nullopt;
    return Pose(rotation(Vec3::UnitZ(), 2 * 3.141592653589793 * k++ / n));
  }
};
static_assert(tamp::Generator<RingOfGrasps>);

// 4. Your structure format: one plank per line "name orientation yaw_deg x y z" -> keva::Structure, validated.
keva::Structure parse_my_format(const std::string& text) {
  keva::Structure s;
  s.name = "mine";
  std::istringstream in(text);
  std::string name, orient;
  double yaw = 0, x = 0, y = 0, z = 0;
  while (in >> name >> orient >> yaw >> x >> y >> z)
    s.add(name, keva::orientation_from_string(orient, name), yaw * 3.141592653589793 / 180, Vec3(x, y, z));
  return s;
}

int main() {
  const auto arm = my_arm();
  const motion::JointSpace<3> space(arm.lower(), arm.upper());
  AboveTable table{&arm};
  motion::DiscreteMotionValidator<motion::JointSpace<3>, AboveTable> checker(space, table, 0.01);
  motion::RrtConnect<motion::JointSpace<3>, decltype(checker)> planner(space, checker, motion::RrtConnectSettings{});
  const auto result = planner.solve(motion::make_problem<Eigen::Vector3d>({0.0, 0.5, 0.0}, {1.0, 0.5, 0.5}),
                                    Budget::of_seconds(0.5), /*seed=*/1);
  RingOfGrasps grasps;
  int n = 0;
  while (grasps.next()) ++n;
  const auto s = parse_my_format("a horizontal 0 0 0 0.003875\nb horizontal 90 0 0 0.011625\n");
  const auto st = keva::check_stability(s, keva::analyse(s));
  std::printf("path %s, %d grasps, structure %s\n", result.ok() ? "found" : "not found", n, st.stable ? "stable" : "unstable");
  return result.ok() && st.stable ? 0 : 1;
}
