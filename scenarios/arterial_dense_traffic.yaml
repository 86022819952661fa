# A three-lane arterial with dense traffic in every lane, through a signalised junction.
name: arterial_dense_traffic
map: ../maps/arterial.net.xml
duration: 90.0
seed: 10
ego:
  route: [A0, A1]
  start: {lane: 1, pos: 30.0, speed: 10.0}
  goal: {edge: A1, pos: 300.0}
  target_speed: 14.0
corridor: {lanes: own_lane}
traffic:
  flows:
    - {route: [A0, A1], period: 4.0, lane: 0, speed: 12.0}
    - {route: [A0, A1], period: 4.0, lane: 1, speed: 13.0, begin: 1.0}
    - {route: [A0, A1], period: 4.0, lane: 2, speed: 14.0, begin: 2.0}
    - {route: [-A1, -A0], period: 3.0, lane: 1, speed: 14.0}
    - {route: [SN0, SN1], period: 8.0, speed: 10.0}
expect: success
