// The backward pivot screen shared by pregrasp_rotate and the pregrasp sweep.
#include <tandem/planner/pregrasp/pivot_reach.hpp>

#include <algorithm>
#include <stdexcept>

namespace tandem::planner {

PivotPath pivotFromCurrentAngle(const PandaIk& ik, const PivotSetup& setup, const GraspingPosture& posture,
                                double pivot_step, const StateValidity& valid) {
  if (posture.grasp_index >= setup.handle_grasps.size()) {
    throw std::invalid_argument("pivotFromCurrentAngle: grasp_index " + std::to_string(posture.grasp_index) +
                                " out of range (" + std::to_string(setup.handle_grasps.size()) + " handle grasps)");
  }
  if (posture.q.size() != 7) throw std::invalid_argument("pivotFromCurrentAngle: q must be dim 7");
  if (!(pivot_step > 0.0)) throw std::invalid_argument("pivotFromCurrentAngle: pivot_step must be > 0");
  PivotPathOptions o;
  o.angle_step = pivot_step;
  o.track.max_joint_step = PregraspOptions{}.max_joint_jump;
  o.track.sweep.step = 0.01;
  const StateValidity any = valid ? valid : StateValidity([](const Eigen::VectorXd&) { return true; });
  return planPivotPath(ik, setup.X_base_object, setup.pivot_base, setup.handle_grasps[posture.grasp_index],
                       posture.object_angle, 0.0, posture.q[6], posture.q[6], posture.q, any, o);
}

PoseTrackResult approachToGrasp(const PandaIk& ik, const twin::Pose& X_base_tool, double approach_distance,
                                const Eigen::VectorXd& q_grasp, const StateValidity& valid) {
  const twin::Pose X_base_pre = X_base_tool * Eigen::Translation3d(0.0, 0.0, -approach_distance);
  const StateValidity any = valid ? valid : StateValidity([](const Eigen::VectorXd&) { return true; });
  return trackStraightLine(ik, X_base_tool, X_base_pre, q_grasp, any);
}

PivotPath turningPivot(const PandaIk& ik, const twin::Pose& X_base_object0, const Eigen::Vector3d& pivot_base,
                       const twin::Pose& X_object_tool, double angle_from, double angle_to,
                       const Eigen::VectorXd& q_start, double pivot_step, const StateValidity& valid) {
  if (q_start.size() != 7) throw std::invalid_argument("turningPivot: q_start must be dim 7");
  if (!(pivot_step > 0.0)) throw std::invalid_argument("turningPivot: pivot_step must be > 0");
  PivotPathOptions o;
  o.angle_step = pivot_step;
  o.track.max_joint_step = PregraspOptions{}.max_joint_jump;
  o.track.sweep.step = 0.01;
  const StateValidity any = valid ? valid : StateValidity([](const Eigen::VectorXd&) { return true; });
  // The object turns by Δ about the vertical; a tool pointing down turns by
  // −Δ about its own z, which is joint 7's axis on a Panda-class wrist.
  const Eigen::Vector3d z_tool = (X_base_object0 * X_object_tool).linear().col(2);
  const double s = std::clamp(-z_tool.z(), 0.0, 1.0);
  const double q7_to = q_start[6] - s * (angle_to - angle_from);
  PivotPath p = planPivotPath(ik, X_base_object0, pivot_base, X_object_tool, angle_from, angle_to, q_start[6], q7_to,
                              q_start, any, o);
  if (p.track.solved() || s == 0.0) return p;
  return planPivotPath(ik, X_base_object0, pivot_base, X_object_tool, angle_from, angle_to, q_start[6], q_start[6],
                       q_start, any, o);
}

}  // namespace tandem::planner
