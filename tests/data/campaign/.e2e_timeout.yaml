# The campaign of the campaign tests: 2 scenarios, a sweep of 2 values, 2 configurations (6 runs).
name: tiny
scenarios:
  - files: short_pass.yaml
    sweep:
      ego.target_speed: [8, 10]
  - files: short_blocked.yaml
configurations:
  default: {}
  no_warm_start: {warm_start: false}
run_timeout_s: 40
