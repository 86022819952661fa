# Issue 8, moving obstacles: seeds 1-40 of both passable families (the same draws as the default
# campaign's seeds 1-40), the check that the fixes of the moving-obstacle failures break no other
# draw of the two families.
name: movobs_check
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: none
families:
  - {file: ../families/berlin_passable.yaml, seeds: 40}
  - {file: ../families/hersfeld_passable.yaml, seeds: 40}
configurations:
  default: {}
