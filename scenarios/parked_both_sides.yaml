# A two-way street of the grid with cars parked at both kerbs, staggered: the ego weaves between
# them, using the opposite lane where its own is taken (no oncoming traffic).
name: parked_both_sides
map: ../maps/urban_grid.net.xml
duration: 40.0
seed: 32
ego:
  route: [J00toJ10, J10toJ20]
  start: {lane: 0, pos: 5.0, speed: 6.0}
  goal: {edge: J10toJ20, pos: 50.0}
  target_speed: 8.0
corridor: {lanes: whole_road}
parked:
  - {edge: J00toJ10, lane: 0, pos: 25.0, lat: -0.9}
  - {edge: J10toJ00, lane: 0, pos: 40.0, lat: -0.9}
  - {edge: J00toJ10, lane: 0, pos: 62.0, lat: -0.9}
  - {edge: J10toJ00, lane: 0, pos: 10.0, lat: -0.9}
  - {edge: J10toJ20, lane: 0, pos: 25.0, lat: -0.9}
  - {edge: J20toJ10, lane: 0, pos: 45.0, lat: -0.9}
expect: success
