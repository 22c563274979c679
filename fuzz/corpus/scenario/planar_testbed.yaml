# The planar testbed (III.28) as a plant: planar_testbed.urdf on a fixed root, RE 65 drives
# on the Cartesian axes (GP 52 C 4.3:1 and a 10 mm ball screw) and the rotary axis (12:1),
# the Mini40 as a 3-axis sensor, and the SR's drives and thrusters (from planar_space_robot.yaml).
# Numbers and sources: docs/models.md §6.
include: planar_space_robot.yaml
plant:
  urdf: planar_testbed.urdf
  root: fixed
  motors:
    re65_48v:                   # maxon RE 65, 48 V winding [H4.1]
      torque_constant: 0.123    # N m/A
      resistance: 0.365         # ohm
      coulomb_friction: 0.035547   # N m: 0.123 N m/A × the 0.289 A no-load current
      voltage_limit: 48         # V
      current_limit: 30         # A: ESCON 70/10-class peak (EST)
  drives:
    rp_x:   {motor: re65_48v, gearhead: {ratio: 4.3, efficiency: 0.90}, lead_screw: {lead: 0.010, efficiency: 0.9}}
    rp_y:   {motor: re65_48v, gearhead: {ratio: 4.3, efficiency: 0.90}, lead_screw: {lead: 0.010, efficiency: 0.9}}
    rp_psi: {motor: re65_48v, gearhead: {ratio: 12, efficiency: 0.83}}
  sensor:
    joints: [ft_x, ft_y, ft_rz]
