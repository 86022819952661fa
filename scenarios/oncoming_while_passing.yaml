# A car parked in the ego's lane of a two-way street just as an oncoming car passes it: the ego
# may use the opposite lane only once that car is past, so it slows down behind the parked car
# and then passes it.
name: oncoming_while_passing
map: ../maps/urban_grid.net.xml
duration: 40.0
seed: 34
ego:
  route: [J00toJ10, J10toJ20]
  start: {lane: 0, pos: 5.0, speed: 6.0}
  goal: {edge: J10toJ20, pos: 40.0}
  target_speed: 9.0
corridor: {lanes: whole_road}
parked:
  - {edge: J00toJ10, lane: 0, pos: 45.0, lat: -0.7, length: 5.0}
traffic:
  flows:
    - {route: [J10toJ00], period: 3.0, speed: 9.0, pos: 5.0, begin: 0.0, end: 0.5}
expect: success
