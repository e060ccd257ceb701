// SPDX-License-Identifier: MIT
// Kinematics in a few lines: a compiled robot model, FK of every link, the TCP Jacobian, IK with all solutions,
// and a user-described arm with the generic SerialChain and the numeric solver.
#include <cstdio>

#include <plankton/kinematics.hpp>

using namespace plankton;
using namespace plankton::kinematics;

int main() {
  // 1. YuMi, left arm: the planning view (the body, the right arm and both grippers are placed by fk too).
  YumiArm yumi(Arm::left, /*gripper_opening=*/0.01);
  const YumiArm::Config q = yumi_calibration_pose(Arm::left);
  auto ws = yumi.make_workspace();
  yumi.fk(q, ws);  // every link, no allocation
  const auto tcp = pose_to_array(yumi.tcp(q));
  std::printf("YuMi left TCP at the calibration pose: %.4f %.4f %.4f\n", tcp[0], tcp[1], tcp[2]);
  std::printf("links with collision shapes: %d of %d\n", [&] {
    int n = 0;
    for (int i = 0; i < yumi.link_count(); ++i) n += !yumi.link(i).shapes.empty();
    return n;
  }(), yumi.link_count());

  // 2. IK: all distinct solutions within limits, nearest to the seed first, each verified by FK.
  Pose target = yumi.tcp(q);
  target.translation() += Vec3(0.03, 0.0, 0.02);
  const YumiIk yik(yumi);
  IkOptions o;
  o.max_solutions = 8;
  o.budget = Budget::of_seconds(0.05);
  const auto res = yik.ik_all(target, q, o);
  std::printf("YuMi IK: %zu solutions (%s)\n", res.solutions.size(), std::string(to_string(res.status)).c_str());
  if (!res.ok()) return 1;

  // 3. Fetch: closed-form IK with shoulder_pan and torso as free parameters.
  const Fetch fetch;
  Fetch::Config qf;
  qf << 0.2, 0.4, -0.3, 1.0, 1.2, -0.7, 0.9, 1.4;
  const auto fres = FetchIk(fetch).ik_near(fetch.tcp(qf), qf);
  std::printf("Fetch IK from its own seed: %s, |q - q_seed| = %.2e\n", std::string(to_string(fres.status)).c_str(),
              fres.ok() ? (fres.solutions[0] - qf).norm() : -1.0);

  // 4. Your own arm: URDF-style joints (origin xyz, rpy, axis, limits), then FK/Jacobian/numeric IK.
  ChainSpec spec;
  spec.base = "base";
  spec.joints = {
      make_joint("shoulder", JointType::revolute, "base", "upper", {0, 0, 0.3}, {0, 0, 0}, {0, 0, 1}, -3, 3, 2, 4),
      make_joint("elbow", JointType::revolute, "upper", "fore", {0, 0, 0.1}, {1.5707963267948966, 0, 0}, {0, 0, 1}, -2,
                 2, 2, 4),
      make_joint("wrist", JointType::revolute, "fore", "hand", {0.35, 0, 0}, {0, 0, 0}, {0, 0, 1}, -2.5, 2.5, 2, 4),
      make_joint("tool", JointType::fixed, "hand", "tip", {0.2, 0, 0}, {0, 0, 0})};
  const SerialChain<3> arm(spec);
  static_assert(assert_robot<SerialChain<3>>());
  const Eigen::Vector3d qa(0.3, 0.5, -0.4);
  const auto J = arm.jacobian(qa);
  const auto ares = make_ik(arm).ik_near(arm.tcp(qa), Eigen::Vector3d::Zero());
  std::printf("3-DOF arm: Jacobian %dx%d, IK %s\n", static_cast<int>(J.rows()), static_cast<int>(J.cols()),
              std::string(to_string(ares.status)).c_str());
  return fres.ok() ? 0 : 1;
}
