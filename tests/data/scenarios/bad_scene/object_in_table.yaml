# Bad input: the mug is 1.5 cm into the table (its bottom is its origin), so
# the scene check stops the run before planning.
name: object_in_table
robot:
  urdf: ../../../../scenarios/assets/robots/panda/panda.urdf
  base: {xyz: [0.10, 0.0, 0.74]}
  joints: {panda_joint2: "-45deg", panda_joint4: "-135deg", panda_joint6: "90deg", panda_joint7: "45deg",
           panda_finger_joint1: 0.04}
  arm: {base_link: panda_link0, tip_link: panda_hand_tcp}
  gripper: {finger_joints: [panda_finger_joint1], max_width: 0.08, finger_depth: 0.045}
supports:
  - name: table
    box: [1.00, 1.20, 0.74]
    pose: {xyz: [0.35, 0.0, 0.37]}
objects:
  - name: mug
    mesh: ../../../../scenarios/assets/objects/mug.obj
    mass: 0.30
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.40, -0.32, 0.725]}
sequence:
  - {task: place, object: mug, support: table}
