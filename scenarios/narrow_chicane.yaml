# A narrow one-way street with cars parked alternately far out from the right and the left kerb:
# a chicane that leaves 3.95 m beside each car for the planner's circles (2 x 1.38 m plus margins).
name: narrow_chicane
map: ../maps/narrow_street.net.xml
duration: 40.0
seed: 38
ego:
  route: [S0, S1]
  start: {lane: 0, pos: 5.0, speed: 4.0}
  goal: {edge: S1, pos: 30.0}
  target_speed: 6.0
corridor: {lanes: own_lane}
parked:
  - {edge: S0, lane: 0, pos: 50.0, lat: -1.6}
  - {edge: S0, lane: 0, pos: 64.0, lat: 1.6}
  - {edge: S0, lane: 0, pos: 78.0, lat: -1.6}
  - {edge: S0, lane: 0, pos: 92.0, lat: 1.6}
expect: success
