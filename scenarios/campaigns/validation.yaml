# Draws kept for validation only (issue 8): passable seeds 131-180 of both real-world maps, 100 runs.
# Nobody looks into these runs to fix them: they measure whether fixes made on the default
# campaign (seeds 1-80) and on out_of_sample.yaml (seeds 81-130) hold on draws nobody developed on.
# Reproducible: every solve stops at 60 iterations instead of the 50 ms wall clock.
name: validation
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: failed
families:
  - {file: ../families/berlin_passable.yaml, seeds: [131, 132, 133, 134, 135, 136, 137, 138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149, 150, 151, 152, 153, 154, 155, 156, 157, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177, 178, 179, 180]}
  - {file: ../families/hersfeld_passable.yaml, seeds: [131, 132, 133, 134, 135, 136, 137, 138, 139, 140, 141, 142, 143, 144, 145, 146, 147, 148, 149, 150, 151, 152, 153, 154, 155, 156, 157, 158, 159, 160, 161, 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177, 178, 179, 180]}
configurations:
  default: {}
