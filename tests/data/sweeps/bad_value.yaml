# A sweep whose third value is out of the tracker's range (tests).
scenario: ../../../scenarios/ci_close_crossing/scenario.yaml
set: [tracker.type=cui_laser]
parameters:
  - key: tracker.foot_gate_m
    values: [0.2, 0.3, -1]
