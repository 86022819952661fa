# Berlin-Adlershof, Doerpfeldstrasse (OpenStreetMap, see maps/ATTRIBUTION.md): two car lanes in
# the ego's direction; the ego changes from the left into the right lane after 3 s, with traffic
# in both lanes.
name: real_berlin_lane_change
map: ../maps/real_berlin_adlershof.net.xml
duration: 40.0
seed: 44
ego:
  route: ['147053824#3', '147053824#4', '147053824#5']
  start: {lane: 2, pos: 5.0, speed: 8.0}
  goal: {edge: '147053824#5', pos: 60.0}
  target_speed: 11.0
  lane_change: {time: 3.0, lane: 1}
corridor: {lanes: same_direction}
traffic:
  flows:
    - {route: ['147053824#3', '147053824#4', '147053824#5'], period: 12.0, lane: 1, speed: 10.0, pos: 30.0, end: 12.0}
    - {route: ['147053824#3', '147053824#4', '147053824#5'], period: 10.0, lane: 2, speed: 11.0, begin: 4.0}
expect: success
