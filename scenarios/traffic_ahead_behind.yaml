# A slower car ahead and faster traffic behind in the same lane: follow without a collision.
name: traffic_ahead_behind
map: ../maps/straight_2lane.net.xml
duration: 50.0
seed: 12
ego:
  route: [E0, E1]
  start: {lane: 0, pos: 40.0, speed: 8.0}
  goal: {edge: E1, pos: 150.0}
  target_speed: 13.0
corridor: {lanes: own_lane}
traffic:
  flows:
    - {route: [E0, E1], period: 100.0, lane: 0, speed: 7.0, pos: 70.0, begin: 0.0, end: 0.5}
    - {route: [E0, E1], period: 7.0, lane: 0, speed: 13.0, begin: 6.0}
expect: success
