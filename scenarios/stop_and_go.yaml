# Stop-and-go: the car ahead stops three times for 3-4 s in the ego's lane (a SUMO route file
# with stops); the ego follows it, comes to rest behind it each time and starts again.
name: stop_and_go
map: ../maps/straight_2lane.net.xml
duration: 60.0
seed: 37
ego:
  route: [E0, E1]
  start: {lane: 0, pos: 5.0, speed: 6.0}
  goal: {edge: E1, pos: 100.0}
  target_speed: 12.0
corridor: {lanes: own_lane}
traffic:
  route_file: routes/stop_and_go.rou.xml
expect: success
