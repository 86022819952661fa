# A lane change by switching the reference line to the left lane after 2 s (the paper's case);
# the Huber term keeps the lateral motion gentle.
name: lane_change
map: ../maps/straight_2lane.net.xml
duration: 30.0
seed: 2
ego:
  route: [E0, E1]
  start: {lane: 0, pos: 10.0, speed: 12.0}
  goal: {edge: E1, pos: 150.0}
  target_speed: 14.0
  lane_change: {time: 2.0, lane: 1}
corridor: {lanes: same_direction}
expect: success
