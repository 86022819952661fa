# Issue 8, class 7: four against six collision circles in closed loop, on the narrow families
# (gaps between the car's width plus margins and the two circles' passable gap) and the passable
# draw whose 40-degree kink in a 3.0 m lane four circles cannot pass (berlin_passable-59).
# Iteration budget: reproducible outcomes.
name: circles6
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: failed
families:
  - {file: ../families/berlin_narrow.yaml, seeds: 20}
  - {file: ../families/hersfeld_narrow.yaml, seeds: 20}
  - {file: ../families/berlin_passable.yaml, seeds: [59]}
configurations:
  circles4: {num_circles: 4}
  circles6: {num_circles: 6}
