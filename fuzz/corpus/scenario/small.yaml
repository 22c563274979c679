include: planar_space_robot.yaml
simulation: {duration: 2, integrator: rk4}
initial_state: {q: {root: [0.1, 0.2, 0.3], sr_joint1: 0.5}}
