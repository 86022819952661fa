# Berlin-Adlershof, Doerpfeldstrasse (DLR's SUMO scenario, OpenStreetMap; see
# maps/ATTRIBUTION.md): the delivery vans of DLR's curb-stop file stand at the kerb of the car
# lane; the ego passes them on a two-lane street and continues into the residential street.
name: real_berlin_curbstops
map: ../maps/real_berlin_adlershof.net.xml
duration: 120.0
seed: 22
ego:
  route: ['20553068#3', '-178028204#9', '-178028204#9.72', '-140964924']
  start: {lane: 1, pos: 5.0, speed: 6.0}
  goal: {edge: '-140964924', pos: 150.0}
  target_speed: 8.3
corridor: {lanes: whole_road}
parked:
  - {edge: '-178028204#9', lane: 1, pos: 32.8, lat: -0.5, length: 6.0, width: 2.1}
  - {edge: '-140964924', lane: 1, pos: 80.0, lat: -0.6}
expect: success
