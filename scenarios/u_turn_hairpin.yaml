# A U-turn like the paper's Fig. 7: a hairpin of 10-14 m lane radii on a two-way road.
name: u_turn_hairpin
map: ../maps/hairpin.net.xml
duration: 45.0
seed: 5
ego:
  route: [up, bend, down]
  start: {lane: 0, pos: 10.0, speed: 5.0}
  goal: {edge: down, pos: 60.0}
  target_speed: 8.0
corridor: {lanes: same_direction}
expect: success
