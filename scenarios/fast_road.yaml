# 20 m/s on the arterial's outer lane, past a car stopped at the kerb.
name: fast_road
map: ../maps/arterial.net.xml
duration: 60.0
seed: 11
ego:
  route: [-A1, -A0]
  start: {lane: 2, pos: 20.0, speed: 18.0}
  goal: {edge: -A0, pos: 350.0}
  target_speed: 20.0
corridor: {lanes: same_direction}
parked:
  - {edge: -A1, lane: 2, pos: 250.0, lat: 0.6}
expect: success
