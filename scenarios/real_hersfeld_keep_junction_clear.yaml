# Regression (issue 8, "don't block the junction"; hersfeld_passable seed 5): the ego turns
# right at a signalled junction into a street where a parked car stands 3 m past the junction,
# and an oncoming car waits at its red light beside the parked car, leaving no room to pass it.
# The ego stopped behind the parked car with its rear in the junction, across the path of the
# traffic that crosses it, and the run ended `stuck` at 37 s (the oncoming car's light turns
# green at 45 s). The corridor builder now moves a travel limit that would stop the car in a
# junction before the junction (limit_before_junction, sim/loop/src/corridor_limits.cpp): it
# waits at its stop line until the oncoming car has gone, and reaches the goal at 67 s.
# Drawn by `testbed draw` from family hersfeld_passable, seed 5 (attempt 2): route 163.555 m over 5 edges, 3 parked cars (narrowest gap 4.368 m), sharpest turn 5.73 m (car 4.893 m).
name: real_hersfeld_keep_junction_clear
map: ../maps/real_bad_hersfeld.net.xml
duration: 85.0
seed: 5
ego:
  route: ['-240561442#1', '-240561442#0', '65526296#0', '30610470#2', '35151585']
  start: {lane: 0, pos: 2.168, speed: 4.862}
  goal: {edge: '30610470#2', pos: 29.957}
  target_speed: 6.318
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '65526296#0', lane: 0, pos: 15.475, lat: -0.599, length: 5.125, width: 1.771, angle: -1.6}
  - {edge: '30610470#2', lane: 0, pos: 5.24, lat: -0.652, length: 4.281, width: 1.714, angle: -1.577}
  - {edge: '30610470#2', lane: 0, pos: 22.04, lat: -0.571, length: 5.045, width: 1.806, angle: 2.297}
traffic:
  flows:
    - {route: ['-240561442#1', '-240561442#0', '65526296#0', '30610470#2', '35151585'], lane: 0, period: 12.827, speed: 9.323, begin: 2.0}
    - {route: ['-35151585', '-30610470#2', '240561437#3', '240561442#0', '240561442#1'], lane: 0, period: 11.317, speed: 7.246}
loop: {obstacle_margin: 0.3}
expect: success
