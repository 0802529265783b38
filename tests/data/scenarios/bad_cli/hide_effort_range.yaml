# Bad input: a hide step's effort is a see-effort name, not a number beyond the levels (7).
name: bad_example
robot:
  urdf: ../../urdf/arm.urdf
  joints: {j1: 0.5}
  arm: {base_link: base, tip_link: tool}
humans:
  - name: alice
    pose: {xyz: [1.2, 0, 0], rpy: [0, 0, "180deg"]}
    posture: sitting
supports:
  - name: table
    box: [1.2, 0.8, 0.74]
    pose: {xyz: [0.6, 0, 0.37]}
objects:
  - name: box
    mesh: ../../meshes/cube.obj
    scale: [0.05, 0.05, 0.05]
    mass: 0.3
    front: [1, 0, 0]
    top: [0, 0, 1]
    pose: {xyz: [0.5, 0, 0.765]}
sequence:
  - task: hide
    object: box
    agent: alice
    params:
      effort: 7  # ERROR
