# The paper's narrow passage in closed loop: cars parked on both sides of a one-way street leave
# 3.4 m between them for a 1.9 m car.
name: narrow_passage
map: ../maps/narrow_street.net.xml
duration: 40.0
seed: 3
ego:
  route: [S0, S1]
  start: {lane: 0, pos: 5.0, speed: 4.0}
  goal: {edge: S1, pos: 60.0}
  target_speed: 6.0
corridor: {lanes: own_lane}
parked:
  - {edge: S0, lane: 0, pos: 45.0, lat: -2.6}
  - {edge: S0, lane: 0, pos: 51.0, lat: 2.6}
  - {edge: S0, lane: 0, pos: 57.0, lat: -2.6}
  - {edge: S0, lane: 0, pos: 63.0, lat: 2.6}
  - {edge: S0, lane: 0, pos: 90.0, lat: -2.6}
  - {edge: S0, lane: 0, pos: 96.0, lat: -2.6}
  - {edge: S0, lane: 0, pos: 100.0, lat: 2.6}
loop: {obstacle_margin: 0.2}
expect: success
