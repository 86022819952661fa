# Regression (issue 8, from hersfeld_passable seed 12 of the default campaign): the family drew
# the car at 5.859 m/s on the first 0.1 m of -541887705, where a left turn of 14.6 m radius into
# 34750425#3 begins at once. From that start no plan follows the turn (the first cycle's problem
# is locally infeasible; solved from 5.0 m/s it is optimal), and the run ended planner_failure
# at 1.0 s. No careful driver arrives so fast: the families now cap a drawn start speed to one
# from which the car slows at 1.5 m/s^2 to 1.5 m/s^2 of lateral acceleration in every turn ahead
# (random_family.cpp, approach_speed). This is the capped draw (4.708 m/s); it reaches its goal.
name: real_hersfeld_fast_start_turn
map: ../maps/real_bad_hersfeld.net.xml
duration: 87.0
seed: 12
ego:
  route: ['-541887705', '34750425#3']
  start: {lane: 0, pos: 0.1, speed: 4.708}
  goal: {edge: '34750425#3', pos: 218.543}
  target_speed: 9.094
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '34750425#3', lane: 0, pos: 88.656, lat: -0.717, length: 4.771, width: 1.731, angle: 0.044}
  - {edge: '34750425#3', lane: 0, pos: 111.733, lat: -0.547, length: 5.033, width: 1.784, angle: 1.014}
  - {edge: '34750425#3', lane: 0, pos: 168.203, lat: -0.472, length: 4.592, width: 1.757, angle: 2.8}
traffic:
  flows:
    - {route: ['-541887705', '34750425#3'], lane: 0, period: 8.011, speed: 9.084, begin: 2.0}
    - {route: ['-34750425#5', '541887705'], lane: 0, period: 15.153, speed: 9.83}
loop: {obstacle_margin: 0.3}
expect: success
