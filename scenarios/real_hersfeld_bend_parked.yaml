# Bad Hersfeld (OpenStreetMap, see maps/ATTRIBUTION.md): a residential street, two-way with a
# 3.2 m lane each way, that turns 100 degrees to the right within 15 m (lane radius about 8 m);
# cars parked at the kerb 40 m before and 40 m after the bend; the ego passes them on the
# opposite lane. (With a third car in the tightest part of the bend, or with oncoming traffic,
# the planner fails: scenarios/known_failures/.)
name: real_hersfeld_bend_parked
map: ../maps/real_bad_hersfeld.net.xml
duration: 60.0
seed: 42
ego:
  route: ['-25945925#3', '25945929#0', '830000331#1']
  start: {lane: 0, pos: 110.0, speed: 6.0}
  goal: {edge: '830000331#1', pos: 30.0}
  target_speed: 8.0
corridor: {lanes: whole_road}
parked:
  - {edge: '25945929#0', lane: 0, pos: 60.0, lat: -0.6}
  - {edge: '25945929#0', lane: 0, pos: 160.0, lat: -0.6}
expect: success
