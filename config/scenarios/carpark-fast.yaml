# `carpark` driven as a road vehicle drives it: two laps at 6.5-12 m/s, the deskew, the radar's
# timing and the Doppler exercised at speed. The corners are rounded with 12 m (a car's turn, not a
# walker's 4 m) and taken at 6.5 m/s (3.5 m/s^2 lateral); the vehicle speeds up to 8 m/s on the
# 22 m east and west straights and to 12 m/s on the 58 m north and south ones, braking before
# each corner (at most 2.75 m/s^2).
#
# Arclength from the start point (0, -23), one lap 235.4 m: corner arcs (18.85 m each) at
# 29-47.9, 69.9-88.7, 146.7-165.6 and 187.6-206.4 m; the second lap adds 235.4 m. Each change's
# at_m is where its ramp starts; a ramp covers (v0 + v1) T / 2.
base: carpark
name: carpark-fast
description: two laps of carpark at 6.5-12 m/s, corners of 12 m radius
trajectory:
  waypoints: [[0, -23], [41, -23], [41, 23], [-41, 23], [-41, -23],
              [0, -23], [41, -23], [41, 23], [-41, 23], [-41, -23]]
  closed: true
  corner_radius_m: 12
  speed:
    cruise_mps: 8
    ramp_s: 4
    start_standstill_s: 5
    end_standstill_s: 5
    changes:
      - {at_m: 18, speed_mps: 6.5, ramp_s: 1.5}
      # Lap 1: east, north, west, south (through the start).
      - {at_m: 47.85, speed_mps: 8, ramp_s: 1.5}
      - {at_m: 58.9, speed_mps: 6.5, ramp_s: 1.5}
      - {at_m: 88.7, speed_mps: 12, ramp_s: 3}
      - {at_m: 118.9, speed_mps: 6.5, ramp_s: 3}
      - {at_m: 165.55, speed_mps: 8, ramp_s: 1.5}
      - {at_m: 176.6, speed_mps: 6.5, ramp_s: 1.5}
      - {at_m: 206.4, speed_mps: 12, ramp_s: 3}
      - {at_m: 236.6, speed_mps: 6.5, ramp_s: 3}
      # Lap 2, then 8 m/s on the last stretch of the south lane and the stop.
      - {at_m: 283.25, speed_mps: 8, ramp_s: 1.5}
      - {at_m: 294.3, speed_mps: 6.5, ramp_s: 1.5}
      - {at_m: 324.1, speed_mps: 12, ramp_s: 3}
      - {at_m: 354.3, speed_mps: 6.5, ramp_s: 3}
      - {at_m: 400.95, speed_mps: 8, ramp_s: 1.5}
      - {at_m: 412.0, speed_mps: 6.5, ramp_s: 1.5}
      - {at_m: 441.8, speed_mps: 8, ramp_s: 1.5}
