# The planar testbed (III.28) composed from its parts: the Cartesian platform
# (planar_platform.urdf), the ATI Mini40 as three compliant joints generated from its
# parameters, and the planar SR (space_robot_planar.urdf). Drives, thrusters and sensor come
# from planar_testbed.yaml; the plant equals that file's single planar_testbed.urdf
# (tests/io/scenario_test.cpp). Numbers and sources: docs/models.md §3.
include: planar_testbed.yaml
plant:
  urdf: ~                                   # the parts replace the included single URDF
  name: planar_testbed                      # the assembled robot (export-urdf's <robot name>)
  parts:
    - urdf: planar_platform.urdf            # rp_base .. rp_psi_link; its root is the plant's root
    - urdf: space_robot_planar.urdf         # sr_base and below
      attach:
        parent: rp_psi_link                 # the rotary table
        origin: {xyz: [0, 0, 0.0122]}       # m: the sensor's tool face, 12.2 mm above the table (frame e)
        sensor:                             # Mini40 as 3 in-plane compliant axes (III.25-III.27; EST stiffness)
          name: ft                          # joints ft_x ft_y ft_rz, bodies ft_link_x ft_link_y
          axes: [x, y, rz]
          stiffness: [8.2e6, 8.2e6, 2700]   # N/m, N/m, N m/rad [H1.2]
          damping: [525, 525, 1.73]         # N s/m, N s/m, N m s/rad: ζ = 0.05
          deflection: [0.001, 0.001, 0.05]  # m, m, rad: the joints' limits, ± (EST)
          load: [800, 800, 12]              # N, N, N m: single-axis overload [H1.2]
          velocity: [1, 1, 10]              # m/s, m/s, rad/s (EST)
          # each of the two bodies between the joints: half the 0.050 kg, a Ø40 x 12.2 mm disc below the face
          body: {mass: 0.025, center_of_mass: [0, 0, -0.0061], inertia: [2.8101e-6, 2.8101e-6, 5e-6]}
