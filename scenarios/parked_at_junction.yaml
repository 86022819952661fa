# Parked cars at an unsignalised junction: one just before the stop line of the approach and one
# just behind the corner of the right turn, so the ego swings out of its lane inside the junction.
name: parked_at_junction
map: ../maps/urban_grid.net.xml
duration: 45.0
seed: 33
ego:
  route: [J20toJ10, J10toJ11]
  start: {lane: 0, pos: 10.0, speed: 6.0}
  goal: {edge: J10toJ11, pos: 60.0}
  target_speed: 8.0
corridor: {lanes: whole_road}
parked:
  - {edge: J20toJ10, lane: 0, pos: 72.0, lat: -0.9}
  - {edge: J10toJ11, lane: 0, pos: 7.0, lat: -0.9}
expect: success
