# Draws nobody developed on (issue 8): passable seeds 81-130 of both real-world maps, 100 runs.
# The default campaign's draws (seeds 1-80) are the ones the fixes were made on; these are not
# (README, issue 8's fifteenth round: 89 % here against 97.5 % in sample at 9b12723).
# Reproducible: every solve stops at 60 iterations instead of the 50 ms wall clock.
name: out_of_sample
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: failed
families:
  - {file: ../families/berlin_passable.yaml, seeds: [81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130]}
  - {file: ../families/hersfeld_passable.yaml, seeds: [81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130]}
configurations:
  default: {}
