# give without the simultaneous-grasp constraint (Pandey et al.
# 2012, §V Fig. 8(d)): the same hand-over as give_bottle.yaml, but the robot
# takes the most stable grasp, at the bottle's centre (within 1 cm of its
# centre of mass), leaving the person less room for her hand.
name: give_bottle_centre
seed: 7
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
humans:
  - name: alice
    pose: {xyz: [1.20, 0.0, 0.0], rpy: [0, 0, "180deg"]}
    posture: sitting
    stature: 1.70
    eye_pitch: "25deg"
supports:
  - name: table
    box: [1.00, 1.20, 0.74]
    pose: {xyz: [0.35, 0.0, 0.37]}
    color: [0.62, 0.47, 0.33, 1]
objects:
  - name: bottle
    mesh: assets/objects/bottle.obj
    mass: 0.40
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.42, 0.28, 0.741]}
    color: [0.95, 0.80, 0.10, 1]
sequence:
  - task: give
    object: bottle
    agent: alice
    params: {use_simultaneous: false}
expectations:
  success: true
  objects:
    - {object: bottle, held: true, faces_eye: alice, reachable_by: alice, max_grasp_offset: 0.01}
