# The default campaign's narrow draws alone (the same families and seeds: 20 per real-world map,
# gaps a careful driver still passes), for quick before/after checks of changes to how the loop
# passes narrow gaps (README, issue 8 thirteenth round). Reproducible: every solve stops at 60
# iterations instead of the 50 ms wall clock.
name: narrow_families
timing: iteration_budget
iteration_budget: 60
run_timeout_s: 600
render: failed
families:
  - {file: ../families/berlin_narrow.yaml, seeds: 20}
  - {file: ../families/hersfeld_narrow.yaml, seeds: 20}
configurations:
  default: {}
