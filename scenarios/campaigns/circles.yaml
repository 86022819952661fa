# Issue 8, class 7: two against four collision circles in closed loop, on the same cases: every
# shipped scenario, and the narrow families, whose gaps lie between the car's width plus margins
# and the two circles' passable gap (a careful driver passes them; two circles cannot).
# Iteration budget: reproducible outcomes.
name: circles
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: failed
scenarios:
  - files: ../*.yaml
families:
  - {file: ../families/berlin_narrow.yaml, seeds: 20}
  - {file: ../families/hersfeld_narrow.yaml, seeds: 20}
configurations:
  circles2: {num_circles: 2}
  circles4: {num_circles: 4}
