# A queue of five cars waits at a red light on the arterial's side road; the ego joins the end of
# the queue, waits for green (at 45 s) and crosses the junction behind the queue.
name: light_queue
map: ../maps/arterial.net.xml
duration: 75.0
seed: 35
ego:
  route: [SN0, SN1]
  start: {lane: 0, pos: 5.0, speed: 8.0}
  goal: {edge: SN1, pos: 40.0}
  target_speed: 10.0
corridor: {lanes: own_lane}
traffic:
  flows:
    - {route: [SN0, SN1], period: 2.5, speed: 9.0, pos: 60.0, begin: 0.0, end: 10.0}
expect: success
