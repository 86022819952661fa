# The quick before/after sample of issue 8: the first 20 draws of each passable family on both
# real-world maps (the same draws as seeds 1-20 of the default campaign's families).
name: issue8_sample
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: failed
families:
  - {file: ../families/berlin_passable.yaml, seeds: 20}
  - {file: ../families/hersfeld_passable.yaml, seeds: 20}
configurations:
  default: {}
