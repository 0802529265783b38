# make_accessible (Pandey et al. 2012, §V and Fig. 9(a)-(b): "JIDO found a
# stable placement at the top of an object other than the table plane,
# because that was the least effort reachable place by the human"): the
# person sits back from the table, so reaching any place on the table needs
# a lean of the torso, but the top of the box at the table's edge is within
# the arm's reach. The least-effort place is on the box.
name: make_accessible_box_top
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
    pose: {xyz: [1.42, 0.0, 0.0], rpy: [0, 0, "180deg"]}
    posture: sitting
    stature: 1.70
    eye_pitch: "25deg"
supports:
  - name: table
    box: [1.00, 1.20, 0.74]
    pose: {xyz: [0.35, 0.0, 0.37]}
    color: [0.62, 0.47, 0.33, 1]
  - name: box
    mesh: assets/supports/box.obj
    pose: {xyz: [0.72, 0.0, 0.74]}
    color: [0.92, 0.92, 0.88, 1]
objects:
  - name: mug
    mesh: assets/objects/mug.obj
    mass: 0.30
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.35, -0.30, 0.741]}
    color: [0.80, 0.20, 0.15, 1]
sequence:
  - {task: make_accessible, object: mug, agent: alice}
expectations:
  success: true
  objects:
    - {object: mug, on_support: box, reachable_by: alice, min_clearance: 0.05, max_settle_motion: 0.01, max_top_tilt: "10deg"}
