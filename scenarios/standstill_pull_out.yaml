# Start from standstill 3.8 m (bumper to bumper) behind a car parked in the ego's lane of a two-way street: the ego
# pulls out into the opposite lane from rest and drives on.
name: standstill_pull_out
map: ../maps/urban_grid.net.xml
duration: 30.0
seed: 39
ego:
  route: [J10toJ11, J11toJ12]
  start: {lane: 0, pos: 15.0, speed: 0.0}
  goal: {edge: J10toJ11, pos: 65.0}
  target_speed: 8.0
corridor: {lanes: whole_road}
parked:
  - {edge: J10toJ11, lane: 0, pos: 25.0, lat: -0.8}
expect: success
