# Issue 8 (branch traffic2): passable draws of the default campaign at f506684 that succeeded
# there (seeds 17-35 of both families, the failed ones left out; hersfeld_passable-35, stuck at
# f506684, is in by mistake), the check that the predicted boxes' turn cap loses none beyond
# traffic2_check.yaml's sample. Seeds as in the default campaign.
name: traffic2_wide
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: none
families:
  - {file: ../families/berlin_passable.yaml, seeds: [17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35]}
  - {file: ../families/hersfeld_passable.yaml, seeds: [17, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 31, 32, 33, 34, 35]}
configurations:
  default: {}
