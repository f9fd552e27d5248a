# A smoke run of the whole DAG for CI: few cycles, everything else as the default; its outputs go
# to results-smoke/, never over the committed full run in results/.
results_dir: results-smoke
experiment:
  n_cycles: 3
sec6:
  n_movements: 2
figures:
  fig06_first_window: 2
  fig08_first_window: 4
  sec6_movement: 1
panel:
  members: 2          # member 0 and one drawn member: the panel's whole path, at a smoke run's cost
