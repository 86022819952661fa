# Random scenarios on the real-world map of bad hersfeld whose parked cars leave gaps from the
# car's width plus twice the margin up to the two circles' passable gap: what a careful driver
# still passes. With two circles the planner cannot; this row measures the vehicle model.
name: hersfeld_narrow
map: ../../maps/real_bad_hersfeld.net.xml
route_length: [150, 300]
parked: {density: [1.0, 3.0], length: [4.2, 5.2], width: [1.7, 1.95], lateral_offset: [0.0, 0.3], angle: [-4, 4]}
gap: narrow
corridor: whole_road
traffic:
  behind: off
  oncoming: off
start_speed: [0, 6]
target_speed: [6, 10]
duration: {factor: 2.5, plus: 20}
obstacle_margin: 0.3
