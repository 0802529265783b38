#pragma once
// The arm model the kinematics and dynamics run on: one serial chain of a
// RobotDescription (base link -> tip link, plus a tool frame), its limits and
// the inertials of the bodies it moves.
//
// Model/data split as in Pinocchio (STYLE.md item 4): RobotModel is built
// once and immutable, so every const member may be called from several
// threads at once; RobotData is the per-thread workspace that the queries
// write into (make one with RobotModel::makeData(), reuse it: the queries do
// not allocate once it is sized).
#include <tandem/planner/kinematics/kinematic_chain.hpp>
#include <tandem/twin/robot_description.hpp>

#include <Eigen/Core>
#include <string>
#include <unordered_map>
#include <vector>

namespace tandem::planner {

/// The lumped inertial of one moving body: the link a chain joint moves plus
/// every link rigidly attached to it that is not itself on the chain.
struct BodyInertial {
  double mass{0.0};                                  ///< kg
  Eigen::Vector3d com{Eigen::Vector3d::Zero()};      ///< m, in the body frame
  Eigen::Matrix3d inertia{Eigen::Matrix3d::Zero()};  ///< kg·m² about com, body-frame axes
};

/// Per-query workspace of one RobotModel (the "data" half). Index s runs over
/// the chain's moving joints, base to tip (s = q index unless a mimic joint
/// follows another chain joint). All vectors are in the chain's base frame.
struct RobotData {
  std::vector<twin::Pose> X_base_body;  ///< the frame of body s (the child link of joint s)
  Eigen::Matrix3Xd axis;                ///< unit joint axis of joint s
  Eigen::Matrix3Xd origin;              ///< a point on the axis of joint s (its joint frame origin), m
  Eigen::Matrix3Xd com;                 ///< COM of body s, m
  twin::Pose X_base_tool{twin::Pose::Identity()};
  Jacobian J;         ///< 6×dof geometric Jacobian of the tool frame
  Eigen::VectorXd q;  ///< the configuration the fields above belong to
};

class RobotModel {
 public:
  /// The chain from `base_link` to `tip_link` of `robot`, with the tool frame
  /// X_tip_tool (seen in the tip link). Links hanging off the chain (a hand,
  /// fingers, sensors) are folded into the chain body they hang from; any
  /// movable joint off the chain is frozen at 0 (a mimic joint at its offset),
  /// as twin::linkPoses does for missing joints. `robot` is copied from.
  ///
  /// Throws std::invalid_argument (naming the links or joints) for the same
  /// cases as KinematicChain: unknown links, base not an ancestor of tip, or
  /// a floating/planar joint on the chain.
  RobotModel(const twin::RobotDescription& robot, const std::string& base_link, const std::string& tip_link,
             const twin::Pose& X_tip_tool = twin::Pose::Identity());

  /// The kinematic chain (FK and Jacobian) this model is built on.
  [[nodiscard]] const KinematicChain& chain() const { return chain_; }
  [[nodiscard]] int dof() const { return chain_.dof(); }
  [[nodiscard]] const std::vector<std::string>& jointNames() const { return chain_.jointNames(); }
  [[nodiscard]] const std::string& robotName() const { return robot_name_; }

  /// Limits, dim dof: positions (rad or m; continuous joints ±2π), velocities
  /// (rad/s or m/s) and efforts (N·m or N). A velocity or effort of 0 means
  /// the URDF did not give one.
  [[nodiscard]] const Eigen::VectorXd& lowerLimits() const { return chain_.lowerLimits(); }
  [[nodiscard]] const Eigen::VectorXd& upperLimits() const { return chain_.upperLimits(); }
  [[nodiscard]] const Eigen::VectorXd& velocityLimits() const { return velocity_; }
  [[nodiscard]] const Eigen::VectorXd& effortLimits() const { return effort_; }

  /// Number of moving joints on the chain (dof() plus mimic followers).
  [[nodiscard]] int segments() const { return static_cast<int>(segments_.size()); }
  /// The lumped inertial of body s (0 ≤ s < segments()), in its body frame.
  [[nodiscard]] const BodyInertial& body(int s) const { return bodies_[s]; }
  /// q index that drives segment s and its multiplier (1 unless mimic).
  [[nodiscard]] int segmentJoint(int s) const { return segments_[s].q_index; }
  [[nodiscard]] double segmentMultiplier(int s) const { return segments_[s].multiplier; }
  [[nodiscard]] bool segmentPrismatic(int s) const { return segments_[s].prismatic; }
  /// X_prev_joint of segment s: the frame of joint s at q = 0, seen in the
  /// previous body's frame (the base link's for s = 0), fixed joints folded in.
  [[nodiscard]] const twin::Pose& segmentOrigin(int s) const { return segments_[s].X_prev_joint; }
  /// Unit axis of segment s in its joint frame.
  [[nodiscard]] const Eigen::Vector3d& segmentAxis(int s) const { return segments_[s].axis; }
  /// The tool frame seen in the last body's frame (fixed tail and X_tip_tool).
  [[nodiscard]] const twin::Pose& lastBodyToTool() const { return X_lastbody_tool_; }
  /// Total mass moved by the chain, kg.
  [[nodiscard]] double movingMass() const;

  /// A workspace sized for this model.
  [[nodiscard]] RobotData makeData() const;

  /// Forward kinematics of every body, the tool pose and (with `jacobian`)
  /// the tool Jacobian, into `data`. q dim dof. Throws std::invalid_argument
  /// on a wrong-sized q or a RobotData made for another model.
  void forwardKinematics(const Eigen::VectorXd& q, RobotData& data, bool jacobian = true) const;

  /// Names of the links whose pose linkPose() gives: the chain's links and
  /// the links folded into them, base first.
  [[nodiscard]] std::vector<std::string> linkNames() const;
  /// X_base_link from the last forwardKinematics(data). Throws
  /// std::invalid_argument naming the link when it is not in linkNames().
  [[nodiscard]] twin::Pose linkPose(const RobotData& data, const std::string& link) const;

 private:
  struct Segment {
    twin::Pose X_prev_joint;  ///< previous body (or base) frame -> this joint frame at q = 0
    Eigen::Vector3d axis;     ///< unit, joint frame
    bool prismatic{false};
    int q_index{0};
    double multiplier{1.0};
    double offset{0.0};
  };
  /// Where a link sits: body −1 is the base (static), else a segment index.
  struct LinkPlace {
    int body{-1};
    twin::Pose X_body_link{twin::Pose::Identity()};
  };
  void checkData(const RobotData& data, const char* what) const;

  KinematicChain chain_;
  std::string robot_name_;
  std::vector<Segment> segments_;
  std::vector<BodyInertial> bodies_;
  twin::Pose X_lastbody_tool_{twin::Pose::Identity()};
  std::vector<std::string> link_order_;
  std::unordered_map<std::string, LinkPlace> links_;
  Eigen::VectorXd velocity_;
  Eigen::VectorXd effort_;
};

}  // namespace tandem::planner
