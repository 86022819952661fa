# The hairpin driven the other way round: the inner lane of the U-turn, about 10 m radius.
name: hairpin_inner
map: ../maps/hairpin.net.xml
duration: 45.0
seed: 36
ego:
  route: [-down, -bend, -up]
  start: {lane: 0, pos: 20.0, speed: 6.0}
  goal: {edge: -up, pos: 50.0}
  target_speed: 8.0
corridor: {lanes: same_direction}
expect: success
