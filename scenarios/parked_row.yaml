# A row of five cars parked at the kerb of the right lane of a one-way two-lane road: the ego
# moves into the left lane for the whole row and back.
name: parked_row
map: ../maps/straight_2lane.net.xml
duration: 40.0
seed: 31
ego:
  route: [E0, E1]
  start: {lane: 0, pos: 5.0, speed: 8.0}
  goal: {edge: E1, pos: 60.0}
  target_speed: 10.0
corridor: {lanes: same_direction}
parked:
  - {edge: E0, lane: 0, pos: 70.0, lat: -0.8}
  - {edge: E0, lane: 0, pos: 76.5, lat: -0.9, length: 4.4}
  - {edge: E0, lane: 0, pos: 83.0, lat: -0.7, angle: 2.0}
  - {edge: E0, lane: 0, pos: 89.5, lat: -0.9, length: 5.2, width: 1.95}
  - {edge: E0, lane: 0, pos: 96.0, lat: -0.8}
expect: success
