# Bad Hersfeld (OpenStreetMap, see maps/ATTRIBUTION.md): a residential street, two-way with a
# 3.2 m lane each way, that turns 100 degrees to the right within 15 m (lane radius about 8 m);
# cars parked at the kerb before, in the tightest part of and after the bend; no traffic.
# A careful driver passes the car in the bend on the outer, opposite lane (3.8 m between the car
# and the road's edge for a 1.9 m car). Was a known failure, see the comments at the end.
name: real_hersfeld_parked_in_sharp_bend
map: ../maps/real_bad_hersfeld.net.xml
duration: 60.0
seed: 42
ego:
  route: ['-25945925#3', '25945929#0', '830000331#1']
  start: {lane: 0, pos: 110.0, speed: 6.0}
  goal: {edge: '830000331#1', pos: 30.0}
  target_speed: 8.0
corridor: {lanes: whole_road}
parked:
  - {edge: '25945929#0', lane: 0, pos: 60.0, lat: -0.6}
  - {edge: '25945929#0', lane: 0, pos: 110.0, lat: -0.6}
  - {edge: '25945929#0', lane: 0, pos: 160.0, lat: -0.6}
expect: success
#
# WAS A KNOWN FAILURE (measured with --iteration-budget 60 before the fix below): ended `stuck` at t = 35.6 s ("no progress
# for 10 s, 150.146 m before the goal"). The ego slows down beside the car parked in the bend
# (parked_1, centre at s = 267.7 m) and comes to rest at s = 274.50 m (cycle 279, t = 27.9 s)
# with no travel limit (max_travel -1), no lead vehicle and target speed 8 m/s: every cycle from
# then on is `optimal` (16-20 iterations) with a plan at rest. The corridor beside the car is
# wider than the builder's blocking width (else there would be a travel limit). Likely cause (not
# yet checked cycle by cycle): in an 8 m radius the front circle runs on a chord about 0.5 m
# (wheelbase squared over twice the radius) outside the rear one's path, so the two circles need
# more than the straight-road gap, and the optimizer ends in a stationary local optimum instead of
# either passing or the loop reporting the gap as blocked. Without the car in the bend (the two
# others only: real_hersfeld_bend_parked.yaml) the same route succeeds; with oncoming traffic it
# fails differently (real_hersfeld_bend_oncoming.yaml).
# FIXED (issue 8, fifth round; regression scenario since): with the approach to each parked car's
# cut-out tapered over 5 m and the corridor clipped to the road surface, the car passes the car
# in the bend; success at 45.9 s (--iteration-budget 60; stuck 150 m before the goal at a9ab4e9).
