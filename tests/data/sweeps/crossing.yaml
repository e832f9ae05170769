# A small sweep for the tests and the tutorial in docs/sweeps.md: the Cui et al.
# laser tracker on two people crossing (20 s each), 3 parameters x 3 values x 3
# seeds = 27 runs.
scenario: ../../../scenarios/ci_close_crossing/scenario.yaml
set:
  - tracker.type=cui_laser
parameters:
  - key: tracker.foot_gate_m
    values: [0.2, 0.3, 0.4]
  - key: tracker.max_coast_s
    range: {from: 0.25, to: 0.75, count: 3}
  - key: sensors.0.range_noise_sigma_m
    range: {from: 0.01, to: 0.05, step: 0.02}
seeds: [1, 2, 3]
metrics: [mota, id_switches, idf1, fragmentations]
