# Bad Hersfeld town centre (OpenStreetMap, see maps/ATTRIBUTION.md): along the secondary road,
# past two cars parked on it, a right turn and on through the residential streets.
name: real_bad_hersfeld
map: ../maps/real_bad_hersfeld.net.xml
duration: 120.0
seed: 21
ego:
  route: ['34750425#3', '34750408#0', '902040674#1', '-128341584']
  start: {lane: 0, pos: 20.0, speed: 8.0}
  goal: {edge: '-128341584', pos: 40.0}
  target_speed: 11.0
corridor: {lanes: whole_road}
parked:
  - {edge: '34750425#3', lane: 0, pos: 90.0, lat: -0.5}
  - {edge: '34750425#3', lane: 0, pos: 170.0, lat: -0.5}
expect: success
