# The paper's Fig. 5 case in closed loop: a parked car cuts into the lane; start at 3 m/s.
name: straight_parked_car
map: ../maps/straight_2lane.net.xml
duration: 40.0
seed: 7
ego:
  route: [E0, E1]
  start: {lane: 0, pos: 5.0, speed: 3.0}
  goal: {edge: E1, pos: 120.0}
  target_speed: 10.0
corridor: {lanes: same_direction}
parked:
  - {edge: E0, lane: 0, pos: 60.0, lat: -0.6, length: 4.6, width: 1.8, angle: 0.0}
expect: success
