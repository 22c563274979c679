# The thesis's planar hardware experiment in simulation: `freefloat campaign planar-lab` runs
# scenarios/planar_lab.yaml once per variant (docs/campaign.md). With --set duration=600 it is
# the long-run drift study.
name: planar lab run
scenario: ../scenarios/planar_lab.yaml
duration: 20      # s
variants:
  - name: pure FF
    set: ["controller.force_feedback.com=~"]
  - name: FF + CoM regulator (III.43-47, on the voltages)
    set: []
  - name: FF + CoM cascade (force set point)
    set: ["controller.force_feedback.com={output: force, kp: 20, ki: 2, kd: 20, derivative_filter: 0.05}"]   # N/m, N/(m s), N s/m, s
