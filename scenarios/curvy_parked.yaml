# S-curves down to 25 m radius with cars parked on the curves.
name: curvy_parked
map: ../maps/curvy.net.xml
duration: 60.0
seed: 6
ego:
  route: [approach, curves, exit]
  start: {lane: 0, pos: 10.0, speed: 8.0}
  goal: {edge: exit, pos: 40.0}
  target_speed: 10.0
corridor: {lanes: whole_road}
parked:
  - {edge: curves, lane: 0, pos: 90.0, lat: -1.1}
  - {edge: curves, lane: 0, pos: 200.0, lat: -1.1}
  - {edge: curves, lane: 0, pos: 245.0, lat: -1.1}
expect: success
