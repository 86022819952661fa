# A right turn at an unsignalised (right-before-left) junction, then straight through a
# signalised one, with traffic from the north.
name: grid_right_turn
map: ../maps/urban_grid.net.xml
duration: 60.0
seed: 9
ego:
  route: [J20toJ10, J10toJ11, J11toJ12]
  start: {lane: 0, pos: 10.0, speed: 6.0}
  goal: {edge: J11toJ12, pos: 50.0}
  target_speed: 9.0
corridor: {lanes: own_lane}
traffic:
  flows:
    - {route: [J11toJ10, J10toJ00], period: 12.0, speed: 8.0}
    - {route: [J01toJ11, J11toJ21], period: 9.0, speed: 9.0}
expect: success
