# A short run for the campaign tests: a blocked one-lane street that must end stuck.
name: short_blocked
map: ../../../maps/narrow_street.net.xml
duration: 20.0
seed: 1
ego:
  route: [S0, S1]
  start: {lane: 0, pos: 5.0, speed: 6.0}
  goal: {edge: S1, pos: 60.0}
  target_speed: 7.0
corridor: {lanes: own_lane}
parked:
  - {edge: S0, lane: 0, pos: 40.0, lat: -1.3, length: 6.5, width: 2.4}
  - {edge: S0, lane: 0, pos: 41.0, lat: 2.6}
loop: {stuck_time: 3.0}
expect: stuck
