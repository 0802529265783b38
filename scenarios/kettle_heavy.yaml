# A heavy kettle (2.5 kg) stands out on the table (x 0.78 m, as in
# kettle_sweep.yaml: from 0.95 m its pregrasp_rotate step finds no plan) with
# its handle turned to the side (Chang & Pollard, §IV): the handle is
# reachable directly, but only in postures with a small payload margin; turning the kettle about the
# vertical first gives a grasping posture with a larger margin.
# `tandem pregrasp kettle_heavy.yaml --object kettle` prints both.
name: kettle_heavy
seed: 12
robot:
  urdf: assets/robots/panda/panda.urdf
  base: {xyz: [0.10, 0.0, 0.74]}
  joints:
    panda_joint2: "-45deg"
    panda_joint4: "-135deg"
    panda_joint6: "90deg"
    panda_joint7: "45deg"
    panda_finger_joint1: 0.04
  arm: {base_link: panda_link0, tip_link: panda_hand_tcp}
  gripper: {finger_joints: [panda_finger_joint1], max_width: 0.08, finger_depth: 0.045}
supports:
  - name: table
    box: [1.30, 1.20, 0.74]
    pose: {xyz: [0.50, 0.0, 0.37]}
    color: [0.62, 0.47, 0.33, 1]
objects:
  - name: kettle
    mesh: assets/objects/kettle.obj
    mass: 2.5
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.78, 0.0, 0.741], rpy: [0, 0, "90deg"]}
    color: [0.75, 0.75, 0.78, 1]
sequence:
  - {task: pregrasp_rotate, object: kettle}
