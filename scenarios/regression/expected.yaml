# Expected metrics of footfall's regression cases: `footfall regress` runs each
# scenario (a folder beside this file) with its tracker and fails with a table when
# MOTA or IDF1 falls, or ID switches rise, by more than the tolerance. The runs are
# deterministic, so any change comes from the code. When a change is meant to move
# them, `footfall regress --update` rewrites this file: review its diff.
tolerance: {mota: 0.01, id_switches: 0, idf1: 0.01}
cases:
  - {scenario: crossing, tracker: cui_laser, mota: 0.5992, id_switches: 1, idf1: 0.736}
  - {scenario: square, tracker: sdat, mota: 0.9297, id_switches: 0, idf1: 0.9636}
  - {scenario: occlusion, tracker: cui_laser, mota: 0.9238, id_switches: 0, idf1: 0.9608}
  - {scenario: occlusion, tracker: cui_fusion, mota: 0.9273, id_switches: 0, idf1: 0.9626}
