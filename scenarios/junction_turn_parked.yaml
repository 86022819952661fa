# A left turn at a signalised junction of the grid, with cars parked just before and after it.
name: junction_turn_parked
map: ../maps/urban_grid.net.xml
duration: 120.0
seed: 8
ego:
  route: [WtoJ01, J01toJ11, J11toJ12]
  start: {lane: 0, pos: 20.0, speed: 6.0}
  goal: {edge: J11toJ12, pos: 60.0}
  target_speed: 9.0
corridor: {lanes: whole_road}
parked:
  - {edge: J01toJ11, lane: 0, pos: 60.0, lat: -1.0}
  - {edge: J11toJ12, lane: 0, pos: 30.0, lat: -1.0}
expect: success
