# Start from standstill behind a parked car that sticks out into the lane.
name: standstill_start
map: ../maps/straight_2lane.net.xml
duration: 40.0
seed: 4
ego:
  route: [E0, E1]
  start: {lane: 1, pos: 2.0, speed: 0.0}
  goal: {edge: E1, pos: 100.0}
  target_speed: 12.0
corridor: {lanes: same_direction}
parked:
  - {edge: E0, lane: 1, pos: 30.0, lat: 0.9}
expect: success
