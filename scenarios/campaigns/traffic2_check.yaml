# Issue 8, planner failures against predicted traffic (branch traffic2): the seven passable draws
# of the default campaign at f506684 that ended planner_failure against predicted traffic
# (berlin_passable-14, -15, -47, -53, -63, hersfeld_passable-18, -56), the
# three known failures at f506684 (real_berlin_turn_in_while_passing is a shipped scenario again
# at traffic2), and successful draws and shipped scenarios with oncoming or flow traffic
# (the check that a fix loses none). Seeds as in the default campaign's families.
name: traffic2_check
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: none
scenarios:
  # scenarios/known_failures/ (failures kept as scenarios until they pass, README) is empty:
  # list it here again when it is not (a glob that matches nothing is an error).
  - files: [../real_berlin_turn_in_while_passing.yaml, ../oncoming_while_passing.yaml,
            ../oncoming_wait_behind_parked.yaml,
            ../arterial_dense_traffic.yaml, ../traffic_ahead_behind.yaml, ../real_hersfeld_*.yaml,
            ../real_berlin_flow_entry_ahead.yaml]
families:
  - {file: ../families/berlin_passable.yaml, seeds: [15, 47, 53, 63, 14, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]}
  - {file: ../families/hersfeld_passable.yaml, seeds: [56, 18, 1, 3, 4, 6, 7, 9, 11, 13, 14, 15, 16]}
configurations:
  default: {}
