# The 15 passable draws of the default campaign at 4b182ec that ended `stuck` with no stop reason
# or before the route's end (issue 8, branch stalls): the before/after sample of the eased
# reference. Seeds as in the default campaign's families, so the draws are the same.
name: issue8_stalls
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: failed
families:
  - {file: ../families/berlin_passable.yaml, seeds: [11, 34, 51, 66]}
  - {file: ../families/hersfeld_passable.yaml, seeds: [1, 2, 5, 8, 10, 12, 30, 35, 45, 63, 80]}
configurations:
  default: {}
