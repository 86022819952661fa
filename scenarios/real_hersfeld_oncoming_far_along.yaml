# Regression (issue 8, from hersfeld_passable seed 42 of the default campaign): the oncoming
# flow1.1 drives along -104709794#2, an edge of 177 m that bends. Its prediction projected it
# onto only the first 100 m of its own path (which starts at its edge's start), extended that
# line past its end, and put it 3.9 m behind and 1 m beside where it was; the ego planned around
# the prediction, passed the real car within centimetres and collided at t = 37.6 s. The
# projection now covers its whole path (prediction.cpp); the run reaches its goal.
name: real_hersfeld_oncoming_far_along
map: ../maps/real_bad_hersfeld.net.xml
duration: 50.0
seed: 42
ego:
  route: ['244486738#0', '244486738#1', '-28534932#6', '104709794#0']
  start: {lane: 0, pos: 7.769, speed: 2.496}
  goal: {edge: '104709794#0', pos: 39.313}
  target_speed: 7.738
  vehicle: {length: 4.9, width: 1.9, wheelbase: 3.0, rear_overhang: 0.9}
corridor: {lanes: whole_road}
parked:
  - {edge: '244486738#0', lane: 0, pos: 35.807, lat: -0.676, length: 4.948, width: 1.737, angle: -0.598}
  - {edge: '244486738#0', lane: 0, pos: 43.151, lat: -0.568, length: 4.73, width: 1.812, angle: 2.184}
  - {edge: '244486738#0', lane: 0, pos: 100.154, lat: -0.216, length: 4.951, width: 1.901, angle: -3.652}
  - {edge: '244486738#0', lane: 0, pos: 112.352, lat: -0.394, length: 4.474, width: 1.798, angle: -3.901}
  - {edge: '244486738#0', lane: 0, pos: 123.068, lat: -0.547, length: 4.498, width: 1.705, angle: 1.599}
  - {edge: '244486738#0', lane: 0, pos: 141.146, lat: -0.557, length: 4.412, width: 1.852, angle: -0.055}
traffic:
  flows:
    - {route: ['244486738#0', '244486738#1', '-28534932#6', '104709794#0'], lane: 0, period: 6.824, speed: 6.297, begin: 2.0}
    - {route: ['-104709794#2', '28534932#5', '-244486738#1', '-244486738#0'], lane: 0, period: 17.846, speed: 7.91}
loop: {obstacle_margin: 0.3}
expect: success
