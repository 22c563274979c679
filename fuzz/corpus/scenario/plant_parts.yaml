# plant.parts (docs/scenario.md). The fuzzer names this text fuzz.yaml, so its paths resolve from
# the working directory, the repository root where scripts/run-fuzzers.sh runs; includes from models/.
include: planar_testbed.yaml
plant:
  urdf: ~
  name: planar_testbed
  parts:
    - urdf: models/planar_platform.urdf
    - urdf: models/space_robot_planar.urdf
      prefix: ""
      attach:
        parent: rp_psi_link
        origin: {xyz: [0, 0, 0.0122], rpy: [0, 0, 0]}
        sensor: {name: ft, axes: [x, y, rz], stiffness: [8.2e6, 8.2e6, 2700], damping: [525, 525, 1.73],
                 deflection: [0.001, 0.001, 0.05], load: [800, 800, 12], velocity: [1, 1, 10],
                 body: {mass: 0.025, center_of_mass: [0, 0, -0.0061], inertia: [2.8101e-6, 2.8101e-6, 5e-6, 0, 0, 0]}}
    - urdf: models/space_robot_planar.urdf
      prefix: b_
      attach: {parent: sr_link4, joint: b_weld, origin: {xyz: [0.1, 0, 0], rpy: [0, 0, 1.5]}}
simulation: {duration: 0.01}
