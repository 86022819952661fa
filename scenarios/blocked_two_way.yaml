# A two-way street blocked by a lorry in the ego's lane and a car parked opposite: 1.6 m between
# them, less than the car's width. Nobody gets through: the right outcome is to stop before them
# (expect: stuck), without touching anything.
name: blocked_two_way
map: ../maps/urban_grid.net.xml
duration: 30.0
seed: 40
ego:
  route: [J10toJ11, J11toJ12]
  start: {lane: 0, pos: 5.0, speed: 6.0}
  goal: {edge: J11toJ12, pos: 40.0}
  target_speed: 8.0
corridor: {lanes: whole_road}
parked:
  - {edge: J10toJ11, lane: 0, pos: 50.0, lat: 0.0, length: 8.0, width: 2.55}
  - {edge: J11toJ10, lane: 0, pos: 26.0, lat: -0.3}
loop: {stuck_time: 6.0}
expect: stuck
