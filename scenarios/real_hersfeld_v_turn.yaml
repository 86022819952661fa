# Regression (issue 8, from hersfeld_passable seed 55 of the default campaign at 4b182ec): from
# -244486735#1 the route turns back by 150 degrees into the one-lane 104709810#0, at a V-shaped
# fork whose internal lanes are 15 m long but turn by 110 degrees within 5 m. Averaged over the
# passage the turn had a radius of 5.8 m (above the car's 4.9 m), so the family drew it as
# passable and the loop drove at it: the car cannot turn so tightly (its swept path does not fit
# the 3.2 m lane it turns into; a driver would need to back up), and every cold solve from the
# start timed out, ten planner failures at t = 0.1 s. The turn's radius is now its tightest
# part's (RoutePath::turns, tightest_turn_radius: 3.75 m), and the car stops before the turn with
# that reason, as a careful driver would.
name: real_hersfeld_v_turn
map: ../maps/real_bad_hersfeld.net.xml
duration: 40.0
seed: 55
ego:
  route: ['-244486735#1', '104709810#0', '104709810#2', '624255414#0', '128897281#0', '26013146#0']
  start: {lane: 0, pos: 4.994, speed: 1.29}
  goal: {edge: '26013146#0', pos: 3.05}
  target_speed: 8.781
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
traffic:
  flows:
    - {route: ['-244486735#1', '104709810#0', '104709810#2', '624255414#0', '128897281#0', '26013146#0'], lane: 0, period: 9.758, speed: 8.07, begin: 2.0}
    - {route: ['-26013146#4', '-128897281#1', '-624255414#1'], lane: 0, period: 8.908, speed: 9.169}
loop: {obstacle_margin: 0.3}
expect: stuck
