# Twelve objects on a 1.0 x 1.8 m table in front of a seated person: the robot
# makes three of them accessible in turn (a mug, a bottle and a small box),
# each placement settled with the bodies it touches and kept 5 cm clear of
# the other eleven. The scene make_accessible_three.yaml, lengthened and
# cluttered.
name: make_accessible_twelve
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
    box: [1.00, 1.80, 0.74]
    pose: {xyz: [0.35, 0.0, 0.37]}
    color: [0.62, 0.47, 0.33, 1]
objects:
  - name: mug
    mesh: assets/objects/mug.obj
    mass: 0.30
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.38, 0.00, 0.741]}
    color: [0.80, 0.20, 0.15, 1]
  - name: bottle
    mesh: assets/objects/bottle.obj
    mass: 0.40
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.38, 0.48, 0.741]}
    color: [0.15, 0.55, 0.25, 1]
  - name: small_box
    mesh: assets/objects/small_box.obj
    mass: 0.10
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.38, -0.48, 0.741]}
    color: [0.95, 0.75, 0.10, 1]
  - name: mug_2
    mesh: assets/objects/mug.obj
    mass: 0.30
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.26, 0.24, 0.741]}
    color: [0.80, 0.20, 0.15, 1]
  - name: bottle_2
    mesh: assets/objects/bottle.obj
    mass: 0.40
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.26, -0.24, 0.741]}
    color: [0.15, 0.55, 0.25, 1]
  - name: small_box_2
    mesh: assets/objects/small_box.obj
    mass: 0.10
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.62, 0.24, 0.741]}
    color: [0.95, 0.75, 0.10, 1]
  - name: mug_3
    mesh: assets/objects/mug.obj
    mass: 0.30
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.62, -0.24, 0.741]}
    color: [0.80, 0.20, 0.15, 1]
  - name: bottle_3
    mesh: assets/objects/bottle.obj
    mass: 0.40
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.38, 0.72, 0.741]}
    color: [0.15, 0.55, 0.25, 1]
  - name: small_box_3
    mesh: assets/objects/small_box.obj
    mass: 0.10
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.38, -0.72, 0.741]}
    color: [0.95, 0.75, 0.10, 1]
  - name: mug_4
    mesh: assets/objects/mug.obj
    mass: 0.30
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.62, 0.72, 0.741]}
    color: [0.80, 0.20, 0.15, 1]
  - name: bottle_4
    mesh: assets/objects/bottle.obj
    mass: 0.40
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.26, -0.72, 0.741]}
    color: [0.15, 0.55, 0.25, 1]
  - name: small_box_4
    mesh: assets/objects/small_box.obj
    mass: 0.10
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.62, -0.60, 0.741]}
    color: [0.95, 0.75, 0.10, 1]
sequence:
  - {task: make_accessible, object: mug, agent: alice}
  - {task: make_accessible, object: bottle, agent: alice}
  - {task: make_accessible, object: small_box, agent: alice}
expectations:
  success: true
  objects:
    - {object: mug, on_support: any, reachable_by: alice, min_clearance: 0.05, max_settle_motion: 0.01, max_top_tilt: "10deg"}
    - {object: bottle, on_support: any, reachable_by: alice, min_clearance: 0.05, max_settle_motion: 0.01, max_top_tilt: "10deg"}
    - {object: small_box, on_support: any, reachable_by: alice, min_clearance: 0.05, max_settle_motion: 0.01, max_top_tilt: "10deg"}
