# Pre-grasp rotation of a kettle (Chang & Pollard, §III-B/C): a full 2.0 kg
# kettle stands on the table 0.68 m in front of the Panda's base.
# `tandem pregrasp kettle_sweep.yaml --object kettle --sweep 24` counts, over
# 24 initial orientations every 15°, direct grasping (a liftable handle
# posture where it stands whose straight approach is collision-free) and
# pre-grasp rotation as pregrasp_rotate plans it: the handle grasped where it
# stands and pivoted, or, where no handle grasp can start the pivot, the
# kettle first turned on the table by a turning grasp (the handle's top bar
# next to the body, taken from above; §III-B-1's "contact that is less
# constrained than grasping contact"), released, and the handle taken where
# it then is. Measured (payload cost): direct 19/24 (fails at 90°, 105°,
# 120°, 135°, 180°), rotation 24/24, a turning grasp at 120°–180° (turned
# −100° … −160°, one turn each). With --cost joint:2: direct 15/24, rotation
# 23/24 (at 210° every handle posture tried breaks on its retreat or lift-off
# and no turning grasp is reachable). The margin never limits (≥ 3.5 kg
# spare at every direct posture, ≥ 9.2 kg at every planned rotation); the
# reach does. At x 0.95 m (the handle up to 0.98 m from the base) no turning
# grasp is reachable from above where the handle faces away (direct 8/24,
# rotation 11/24 there). The lid knob gives no gripper grasp (its Ø 24 mm
# stem is too short for the fingertips to clear the lid, its cap tapers).
name: kettle_sweep
seed: 11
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
    mass: 2.0
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.78, 0.0, 0.741]}
    color: [0.75, 0.75, 0.78, 1]
sequence:
  - {task: pregrasp_rotate, object: kettle}
