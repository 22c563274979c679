# The planar testbed as the thesis's experiment had it (Chapter IV, hardware runs): the SR
# without its wheel's drive or its thrusters (the wheel stays in the URDF as an unpowered,
# free-spinning body), and the platform slightly misaligned in the lab, so that gravity leaks
# into the plane (Chapter III's drift). Numbers and sources: docs/models.md §6.
include: planar_testbed.yaml
plant:
  drives: {sr_wheel: ~}
  thrusters: ~
  platform_tilt: [0.0015, -0.001, 0]   # rad: roll, pitch (EST: 1.5 and 1 mm per metre of level error)
