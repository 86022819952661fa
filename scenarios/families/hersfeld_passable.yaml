# Random scenarios on the real-world map of bad hersfeld: routes of 150-300 m, cars parked at
# the right curb that leave a gap the planner's two circles pass, traffic behind and oncoming.
name: hersfeld_passable
map: ../../maps/real_bad_hersfeld.net.xml
route_length: [150, 300]
parked: {density: [1.0, 4.0], length: [4.2, 5.2], width: [1.7, 1.95], lateral_offset: [0.0, 0.3], angle: [-4, 4]}
gap: passable
corridor: whole_road
traffic:
  behind: {period: [6, 15], speed: [6, 10]}
  oncoming: {period: [8, 20], speed: [6, 10]}
start_speed: [0, 6]
target_speed: [6, 10]
duration: {factor: 2.5, plus: 20}
obstacle_margin: 0.3
