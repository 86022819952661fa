# The default campaign (the README's main command): every shipped scenario, two sweeps of the
# paper's Fig. 5 case, and random scenario families on both real-world maps (100 draws per map:
# 80 with gaps the two circles pass, 20 with narrower gaps that a careful driver still passes).
# Reproducible: every solve stops at 60 iterations instead of the 50 ms wall clock.
name: default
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
  default: {}
