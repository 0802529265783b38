# The expectation keys measured from a human's eye and on the pose and hold
# after the run (tests/behaviors/test_expectations_view.cpp reads them back).
name: expectations_view
robot:
  urdf: ../urdf/arm.urdf
  arm: {base_link: base, tip_link: tool}
humans:
  - name: alice
    pose: {xyz: [1.2, 0, 0], rpy: [0, 0, "180deg"]}
objects:
  - name: box
    mesh: ../meshes/cube.obj
    scale: [0.05, 0.05, 0.05]
    mass: 0.3
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.5, 0, 0.765]}
  - name: ball
    mesh: ../meshes/cube.obj
    scale: [0.05, 0.05, 0.05]
    mass: 0.3
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.5, 0.3, 0.765]}
  - name: brick
    mesh: ../meshes/cube.obj
    scale: [0.05, 0.05, 0.05]
    mass: 0.3
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.5, -0.3, 0.765]}
sequence:
  - {task: show, object: box, agent: alice}
expectations:
  objects:
    - {object: box, faces_eye: alice, max_top_angle: "45deg", held: true, max_grasp_offset: 0.03}
    - {object: ball, hidden_from: alice, hidden_effort: torso, max_top_tilt: "10deg"}
    - {object: brick, min_top_tilt: "80deg", held: false}
