# The spatial campaign's excitation sets (format: docs/campaign.md, as planar_sets.yaml). Each
# set is what the SR's arm does in one run, free-floating and on the testbed alike: voltage
# sines on its six joints (sine rates as omega, rad/s), or set points of its own joint servo.
# Set 1 is the one compared with the thesis's Figure 4.11 (docs/campaign.md says why).
sets:
  - {name: arm-all-w2, group: arm sines, omega: 2, inputs: {V:sr_joint1: {sine: {amplitude: 6, omega: 2}}, V:sr_joint2: {sine: {amplitude: 6, omega: 2, phase: 1.5708}}, V:sr_joint3: {sine: {amplitude: 6, omega: 2, phase: 3.1416}}, V:sr_joint4: {sine: {amplitude: 6, omega: 2}}, V:sr_joint5: {sine: {amplitude: 6, omega: 2, phase: 1.5708}}, V:sr_joint6: {sine: {amplitude: 6, omega: 2, phase: 3.1416}}}}
  - {name: arm-all-w4, group: arm sines, omega: 4, inputs: {V:sr_joint1: {sine: {amplitude: 16, omega: 4}}, V:sr_joint2: {sine: {amplitude: 16, omega: 4, phase: 1.5708}}, V:sr_joint3: {sine: {amplitude: 16, omega: 4, phase: 3.1416}}, V:sr_joint4: {sine: {amplitude: 16, omega: 4}}, V:sr_joint5: {sine: {amplitude: 16, omega: 4, phase: 1.5708}}, V:sr_joint6: {sine: {amplitude: 16, omega: 4, phase: 3.1416}}}}
  - {name: shoulder-w1, group: arm sines, omega: 1, inputs: {V:sr_joint1: {sine: {amplitude: 8, omega: 1}}, V:sr_joint2: {sine: {amplitude: 6, omega: 1, phase: 1.5708}}}}
  - {name: servo-reach, group: joint servo, targets: {sr_joint1: 0.5, sr_joint2: 0.8, sr_joint3: 0.6}}
