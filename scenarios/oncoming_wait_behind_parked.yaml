# A car parked in the ego's lane of a two-way street just as two oncoming cars arrive there: the
# ego may use the opposite lane only once they are past, so it waits behind the parked car.
# (The second car departs at t = 2 s: with the flows' 60 m entry rule of issue 8's seventh round,
# a departure at 3 s, as before, waited until 16.9 s, and the run became the same as
# oncoming_while_passing's, bit for bit. Now it slows to 2.9 m/s behind the parked car for the
# second car, against 5.7 m/s there.)
name: oncoming_wait_behind_parked
map: ../maps/urban_grid.net.xml
duration: 40.0
seed: 34
ego:
  route: [J00toJ10, J10toJ20]
  start: {lane: 0, pos: 5.0, speed: 6.0}
  goal: {edge: J10toJ20, pos: 40.0}
  target_speed: 9.0
corridor: {lanes: whole_road}
parked:
  - {edge: J00toJ10, lane: 0, pos: 45.0, lat: -0.7, length: 5.0}
traffic:
  flows:
    - {route: [J10toJ00], period: 2.0, speed: 9.0, pos: 5.0, begin: 0.0, end: 2.0}
expect: success
#
# WAS A KNOWN FAILURE (measured with --iteration-budget 60 before the fix below): ended `stuck` at t = 19.5 s ("no progress for 10 s, 111.198 m before the goal").
# The swept boxes of the two oncoming cars close the opposite lane beside the parked car, so the
# corridor builder's travel limit stops the ego 0.3 m before the parked car's inflated box: its
# front bumper comes to rest 0.7 m behind the car (rear axle at s = 37.80 m, cycle 79). From
# there a car without reverse cannot pull out around a car that covers 1.1 m of its lane: from
# cycle 79 (t = 7.9 s) on the road is clear (max_travel -1) but every cycle's warm plan stalls and
# its cold retry too (70-73 iterations a cycle, both "optimal" plans at rest). A careful driver
# stops a car length back and passes once the oncoming cars are by. Starting at rest 0.8 m behind
# such a car fails too (planner_failure: 10 failed cycles from the first). Fix: stop before a blocked gap
# far enough back to pull out (about the distance the turning radius needs), not 0.3 m.
# FIXED (issue 8, fifth round; regression scenario since): the oncoming cars are moving obstacles
# in time (fourth round), so the builder no longer sets a travel limit 0.3 m before the parked
# car, and the approach to a parked car's cut-out is tapered over 5 m, so a car waiting behind it
# stands back far enough to pull out. Success at 21.5 s (--iteration-budget 60).
