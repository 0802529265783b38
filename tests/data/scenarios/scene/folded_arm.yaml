# Scene warnings: the UR5's elbow folded back, its wrist is down on its
# shoulder (self-collision); the run goes on (tests/cli/cli_tests.cmake). Its
# one step fails at once: pre-grasp rotation needs a Panda-class arm.
name: folded_arm
robot:
  urdf: ../../../../scenarios/assets/robots/ur5/ur5.urdf
  base: {xyz: [0.10, 0.0, 0.74]}
  joints: {shoulder_lift_joint: "-90deg", elbow_joint: "170deg"}
  arm: {base_link: base_link, tip_link: tool0}
supports:
  - name: table
    box: [1.30, 1.20, 0.74]
    pose: {xyz: [0.50, 0.0, 0.37]}
objects:
  - name: kettle
    mesh: ../../../../scenarios/assets/objects/kettle.obj
    mass: 1.2
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.60, 0.0, 0.741]}
sequence:
  - {task: pregrasp_rotate, object: kettle}
