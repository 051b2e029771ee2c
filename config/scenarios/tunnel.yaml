# A two-lane road tunnel of 622 m, straight for 271 m, then a gentle left curve (radius 400 m,
# 25 deg) and straight again, driven at road speed: the case where a LiDAR-inertial odometry has
# no constraint along the tunnel's axis. Smooth concrete walls and ceiling, a raised walkway on
# each side, and sparse fixtures only: jet fans in pairs every 120 m, thin ceiling lights every
# 15 m, emergency cabinets every 150 m. Cars come the other way at 14-16 m/s. The vehicle starts
# 50 m outside the portal, enters at about 10 s and stops 560 m later, 62 m before the far end.
#
# Centre line: (0, 0) -> (360, 0) -> (600, 112), corner radius 400 m (the arc from x = 271 m).
# Lanes 3.5 m each side of it (y = -1.75 m is ours, eastbound), walls 5.15 m out, ceiling at 6 m.
# The right lane's polyline is the centre line moved 1.75 m right: its corner vertex lies on the
# bisector, at (360.39, -1.75), and its arc has radius 401.75 m.
#
# Speed (arclength s from the start): a 6 s start to 12 m/s (36 m), 15 m/s from s = 150 m,
# braking to 10 m/s from s = 260 m for the curve (which starts at s = 321 m), 13 m/s from
# s = 430 m, a 6 s stop from s = 521 m (peak 3.25 m/s^2): 58 s in all.
name: tunnel
description: a 622 m road tunnel with one gentle curve, driven at 10-15 m/s, oncoming traffic
seed: 1

world:
  ground:
    material: asphalt
  walls:
    # Side walls, 6 m high.
    - {points: &axis [[0, 0], [360, 0], [600, 112]], corner_radius_m: 400, offset_m: 5.15,
       height: 6, thickness: 0.3, material: concrete,
       fixtures: [{every_m: 150, first_m: 95, size: [1.2, 0.4, 2.0], across_m: -0.35,
                   bottom_m: 0.2, material: metal}]}
    - {points: *axis, corner_radius_m: 400, offset_m: -5.15, height: 6, thickness: 0.3,
       material: concrete,
       fixtures: [{every_m: 150, first_m: 20, size: [1.2, 0.4, 2.0], across_m: 0.35,
                   bottom_m: 0.2, material: metal}]}
    # Walkways, 0.2 m high and 1 m wide, along each wall.
    - {points: *axis, corner_radius_m: 400, offset_m: 4.5, height: 0.2, thickness: 1.0,
       material: kerb_stone}
    - {points: *axis, corner_radius_m: 400, offset_m: -4.5, height: 0.2, thickness: 1.0,
       material: kerb_stone}
    # The ceiling: a 0.5 m slab 6 m up, spanning wall to wall, carrying the fans and lights.
    - {points: *axis, corner_radius_m: 400, height: 0.5, thickness: 10.6, bottom_m: 6.0,
       material: concrete,
       fixtures: [{every_m: 120, first_m: 60, size: [4.0, 1.2, 1.2], across_m: 2.0,
                   bottom_m: 4.6, material: metal},
                  {every_m: 120, first_m: 60, size: [4.0, 1.2, 1.2], across_m: -2.0,
                   bottom_m: 4.6, material: metal},
                  {every_m: 15, first_m: 5, size: [1.5, 0.3, 0.1], across_m: 3.5,
                   bottom_m: 5.9, material: metal},
                  {every_m: 15, first_m: 5, size: [1.5, 0.3, 0.1], across_m: -3.5,
                   bottom_m: 5.9, material: metal}]}
  boxes:
    # The portal's face round the opening, and a service building outside.
    - {xy: [0, 12.65], size: [1, 15, 9], material: concrete}
    - {xy: [0, -12.65], size: [1, 15, 9], material: concrete}
    - {center: [0, 0, 7.75], size: [1, 10.3, 3.5], material: concrete}
    - {xy: [-35, 16], size: [10, 8, 5], material: building_facade}
  cylinder_rows:
    - {xy: [-45, -7], step: [15, 0], count: 3, radius: 0.12, height: 8}
  trees:
    - {xy: [-30, -14], crown_radii: [3, 3, 2.5], trunk_radius: 0.3, trunk_height: 4}
    - {xy: [-15, -18], crown_radii: [2.5, 2.5, 2], trunk_height: 3.5}
    - {xy: [-55, 12], crown_radii: [3, 3, 2.5], trunk_radius: 0.3, trunk_height: 4}

trajectory:
  waypoints: [[-50, -1.75], [360.39, -1.75], [498.5, 62.65]]
  corner_radius_m: 401.75
  speed:
    cruise_mps: 12
    ramp_s: 6
    start_standstill_s: 3
    end_standstill_s: 3
    changes:
      - {at_m: 150, speed_mps: 15, ramp_s: 4}
      - {at_m: 260, speed_mps: 10, ramp_s: 5}
      - {at_m: 430, speed_mps: 13, ramp_s: 4}

moving_objects:
  # Westbound traffic in the other lane (y = +1.75 m on the straight; the curve as a polyline).
  - kind: car
    waypoints: &oncoming [[599.26, 113.59], [439.67, 39.11], [407.56, 25.8], [374.4, 15.34],
                          [340.46, 7.81], [305.99, 3.27], [271.26, 1.75], [-60, 1.75]]
    speed_mps: 15
  - {kind: car, waypoints: *oncoming, speed_mps: 14, start_offset_m: 250}
  - {kind: car, waypoints: *oncoming, speed_mps: 16, start_offset_m: 520,
     size: [9.0, 2.5, 3.2]}
