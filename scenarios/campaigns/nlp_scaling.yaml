# The default campaign with the planner option nlp_scaling: none (Ipopt without its gradient-based
# NLP scaling; README "Per-solve overhead"), to pair run by run with the default campaign
# (results/campaigns/default_ad08baa.md) and decide the default.
# Reproducible: every solve stops at 60 iterations instead of the 50 ms wall clock.
name: nlp_scaling
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: failed
scenarios:
  - files: ../*.yaml
  # scenarios/known_failures/ (failures kept as scenarios until they pass, README) is empty:
  # list it here again when it is not (a glob that matches nothing is an error).
  - files: ../straight_parked_car.yaml
    sweep:
      parked[0].lat: {from: -1.0, to: 0.0, step: 0.25}
      ego.start.speed: [0, 3, 6]
  - files: ../narrow_passage.yaml
    sweep:
      ego.target_speed: [4, 5, 7, 8]
      duration: [70]    # 40 s is too short to reach the goal at 4-5 m/s
families:
  - {file: ../families/berlin_passable.yaml, seeds: 80}
  - {file: ../families/hersfeld_passable.yaml, seeds: 80}
  - {file: ../families/berlin_narrow.yaml, seeds: 20}
  - {file: ../families/hersfeld_narrow.yaml, seeds: 20}
configurations:
  no_nlp_scaling: {nlp_scaling: none}
