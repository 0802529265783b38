# Scene warnings: the tool frame is turned 90° about its x axis, so its z (the
# approach) is across the flange; the run goes on (tests/cli/cli_tests.cmake). Its
# one step fails at once: pre-grasp rotation needs a Panda-class arm.
name: turned_tool
robot:
  urdf: ../../../../scenarios/assets/robots/ur5/ur5.urdf
  base: {xyz: [0.10, 0.0, 0.74]}
  joints: {shoulder_lift_joint: "-90deg", elbow_joint: "90deg"}
  arm: {base_link: base_link, tip_link: tool0, tool: {rpy: ["90deg", 0, 0]}}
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
