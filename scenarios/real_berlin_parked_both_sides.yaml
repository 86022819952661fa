# Berlin-Adlershof, Radickestrasse (OpenStreetMap, see maps/ATTRIBUTION.md): a residential
# two-way street with one 3.2 m car lane each way; cars parked at both kerbs, staggered, so the
# ego swings across the centre line and back.
name: real_berlin_parked_both_sides
map: ../maps/real_berlin_adlershof.net.xml
duration: 50.0
seed: 43
ego:
  route: ['25771472#0', '25771472#1', '25771472#2']
  start: {lane: 1, pos: 10.0, speed: 6.0}
  goal: {edge: '25771472#2', pos: 40.0}
  target_speed: 8.3
corridor: {lanes: whole_road}
parked:
  - {edge: '25771472#0', lane: 1, pos: 40.0, lat: -0.6}
  - {edge: '-25771472#0', lane: 1, pos: 35.0, lat: -0.6}
  - {edge: '25771472#1', lane: 1, pos: 20.0, lat: -0.6}
  - {edge: '25771472#1', lane: 1, pos: 27.0, lat: -0.6}
  - {edge: '-25771472#1', lane: 1, pos: 45.0, lat: -0.6}
  - {edge: '25771472#1', lane: 1, pos: 80.0, lat: -0.6}
expect: success
