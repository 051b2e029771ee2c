# The car park driven three times round, for the odometry's long-run checks (resident memory
# flat over ten minutes, drift over 750 m, the map's eviction). The waypoint list is the loop's
# three times over; the lap's start and end meet on the south lane, so the repeats join
# straight.
base: carpark
name: carpark-long
description: three laps of carpark, 750 m at 1 m/s (12.7 min)
trajectory:
  waypoints: [[0, -23], [41, -23], [41, 23], [-41, 23], [-41, -23],
              [0, -23], [41, -23], [41, 23], [-41, 23], [-41, -23],
              [0, -23], [41, -23], [41, 23], [-41, 23], [-41, -23]]
