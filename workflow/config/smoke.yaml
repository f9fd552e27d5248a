# A smoke run of the whole DAG for CI: few cycles, everything else as the default.
experiment:
  n_cycles: 3
sec6:
  n_movements: 2
figures:
  fig06_first_window: 2
  fig08_first_window: 4
  sec6_movement: 1
