# A quick campaign for the tests: several scenarios, a sweep and two configurations.
name: smoke
scenarios:
  - files: ../straight_parked_car.yaml
    sweep:
      ego.target_speed: [10, 12]
  - files: [../narrow_passage.yaml, ../blocked_lane.yaml]
configurations:
  default: {}
  no_warm_start: {warm_start: false}
