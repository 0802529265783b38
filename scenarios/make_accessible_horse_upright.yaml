# make_accessible (Pandey et al. 2012, §V and Fig. 9(c)-(d): "initially the
# toy horse was ... laying by its side"; "the robot autonomously selected the
# grasp, which facilitated the synthesized final placement"): the toy horse
# lies tipped over near the robot, out of the seated person's reach. The
# planner must pick a grasp that works both where the horse lies and where it
# ends standing upright (make_accessible keeps the top within 10° of up) on a
# place the person sees and reaches with the least effort: the box's top.
#
# The horse lies on its head and forelegs (its second stable placement, top
# 68° from up), not flat on its flank: lying on a flank, 1 of its 200 gripper
# grasps picks it without touching the table, and that grasp (across the body,
# from the flank) cannot set it down standing (no IK or a collision at every
# upright placement), so no plan exists for that start with this gripper.
name: make_accessible_horse_upright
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
  - name: box
    mesh: assets/supports/box.obj
    pose: {xyz: [0.70, 0.32, 0.74]}
    color: [0.92, 0.92, 0.88, 1]
objects:
  - name: toy_horse
    mesh: assets/objects/toy_horse.obj
    mass: 0.15
    front: [1, 0, 0]
    top: [0, 0, 1]
    # Tipped forward 67.3° about y onto the facet with normal (0.92, 0, -0.39).
    pose: {xyz: [0.40, -0.25, 0.765], rpy: [0, "67.3deg", 0]}
    color: [0.55, 0.35, 0.20, 1]
sequence:
  - {task: make_accessible, object: toy_horse, agent: alice}
expectations:
  success: true
  objects:
    - {object: toy_horse, on_support: box, reachable_by: alice, min_clearance: 0.05, max_settle_motion: 0.01, max_top_tilt: "10deg"}
