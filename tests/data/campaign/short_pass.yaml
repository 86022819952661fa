# A short run for the campaign tests: pass one parked car on a straight road (about 10 s).
name: short_pass
map: ../../../maps/straight_2lane.net.xml
duration: 20.0
seed: 5
ego:
  route: [E0]
  start: {lane: 0, pos: 5.0, speed: 6.0}
  goal: {edge: E0, pos: 80.0}
  target_speed: 9.0
corridor: {lanes: same_direction}
parked:
  - {edge: E0, lane: 0, pos: 40.0, lat: -0.6}
expect: success
