# Two steps for the journal CLI test (tests/cli/check_journal.cmake): step 1
# makes the mug accessible; step 2 asks for `give` with no hold point within
# the robot's reach (robot_reach 0.1 m), so it always fails and the run stops
# there. Assets resolve through --asset-path scenarios/.
name: journal_give_fails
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
  - name: box
    mesh: assets/supports/box.obj
    pose: {xyz: [0.70, 0.32, 0.74]}
objects:
  - name: mug
    mesh: assets/objects/mug.obj
    mass: 0.30
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.40, -0.32, 0.741]}
  - name: bottle
    mesh: assets/objects/bottle.obj
    mass: 0.40
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.42, 0.30, 0.741]}
sequence:
  - {task: make_accessible, object: mug, agent: alice}
  - {task: give, object: bottle, agent: alice, params: {robot_reach: 0.1}}
