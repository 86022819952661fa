# A car parked at the outer kerb in the middle of the hairpin: the ego passes it on the inner,
# opposite lane of the U-turn (about 10 m radius) and returns to its lane.
name: hairpin_parked
map: ../maps/hairpin.net.xml
duration: 45.0
seed: 41
ego:
  route: [up, bend, down]
  start: {lane: 0, pos: 30.0, speed: 5.0}
  goal: {edge: down, pos: 40.0}
  target_speed: 7.0
corridor: {lanes: whole_road}
parked:
  - {edge: bend, lane: 0, pos: 21.0, lat: -0.8}
expect: success
