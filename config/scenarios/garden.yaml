# A park: about 340 m of winding gravel path (not a loop) among trees, partly transparent bushes,
# low walls and benches, over gently rolling grass, walked at 1.2 m/s; the paper's open,
# vegetated setting. Foliage lets part of the LiDAR's rays through and returns little to the
# radar, so the radar has fewer strong static targets here than in the car park.
# Units: metres, seconds, degrees; x east, y north, z up.
name: garden
description: 340 m winding open path through a park with trees and bushes at 1.2 m/s
seed: 1

materials:
  # Bushes are denser than tree crowns but still let about half of the rays through.
  bush: {lidar_reflectivity: 28, radar_rcs_dbsm: -14, lidar_pass_probability: 0.5}

world:
  ground:
    material: grass
    slope_x: 0.005
    # Rolling ground: 0.3..0.6 m undulations over 35..60 m, a few metres of height overall.
    waves:
      - {amplitude_m: 0.6, wavelength_x_m: 60}
      - {amplitude_m: 0.4, wavelength_y_m: 45, phase_deg: 30}
      - {amplitude_m: 0.3, wavelength_x_m: 35, wavelength_y_m: 50, phase_deg: 70}
  boxes:
    # Benches beside the path and low garden walls.
    - {xy: [-25.0, -22.5], size: [1.8, 0.5, 0.45], yaw_deg: -11.3, material: wood}
    - {xy: [2.2, 30.7], size: [1.8, 0.5, 0.45], yaw_deg: 20.6, material: wood}
    - {xy: [10, 5], size: [12, 0.4, 0.9], yaw_deg: 20, material: concrete}
    - {xy: [-30, 5], size: [10, 0.4, 0.7], yaw_deg: -30, material: concrete}
    - {xy: [20.4, 72.0], size: [14, 0.4, 0.8], yaw_deg: -5.7, material: concrete}
  # Trunks 3 m high (the default), crowns centred on the trunk top, all clear of the path.
  trees:
    - {xy: [-42.9, -15.3], crown_radii: [2.0, 2.0, 1.6]}
    - {xy: [-31.7, -30.7], crown_radii: [3.0, 3.0, 2.4]}
    - {xy: [-14.2, -20.7], crown_radii: [2.5, 2.5, 2.0]}
    - {xy: [8.4, -33.3], crown_radii: [3.0, 3.0, 2.4]}
    - {xy: [13.3, -15.9], crown_radii: [2.0, 2.0, 1.6]}
    - {xy: [28.3, -21.3], crown_radii: [2.0, 2.0, 1.6]}
    - {xy: [36.7, -2.0], crown_radii: [2.5, 2.5, 2.0]}
    - {xy: [53.0, 5.0], crown_radii: [2.5, 2.5, 2.0]}
    - {xy: [47.4, 22.5], crown_radii: [2.5, 2.5, 2.0]}
    - {xy: [40.8, 38.3], crown_radii: [3.0, 3.0, 2.4]}
    - {xy: [23.6, 31.5], crown_radii: [2.5, 2.5, 2.0]}
    - {xy: [12.0, 44.2], crown_radii: [2.5, 2.5, 2.0]}
    - {xy: [2.0, 25.5], crown_radii: [3.0, 3.0, 2.4]}
    - {xy: [-17.8, 33.2], crown_radii: [3.0, 3.0, 2.4]}
    - {xy: [-28.5, 23.9], crown_radii: [3.0, 3.0, 2.4]}
    - {xy: [-33.3, 42.4], crown_radii: [2.5, 2.5, 2.0]}
    - {xy: [-43.6, 53.4], crown_radii: [2.5, 2.5, 2.0]}
    - {xy: [-26.7, 49.0], crown_radii: [3.0, 3.0, 2.4]}
    - {xy: [-24.3, 67.5], crown_radii: [2.5, 2.5, 2.0]}
    - {xy: [-4.7, 62.6], crown_radii: [3.0, 3.0, 2.4]}
    - {xy: [8.9, 73.5], crown_radii: [2.5, 2.5, 2.0]}
    - {xy: [20.3, 59.5], crown_radii: [2.5, 2.5, 2.0]}
  # Bushes sitting on the ground.
  ellipsoids:
    - {xy: [-40.8, -25.2], radii: [1.2, 1.2, 0.7], material: bush}
    - {xy: [-12.4, -31.8], radii: [1.2, 1.2, 0.7], material: bush}
    - {xy: [6.9, -21.4], radii: [1.8, 1.8, 1.1], material: bush}
    - {xy: [21.6, -23.6], radii: [1.8, 1.8, 1.1], material: bush}
    - {xy: [28.2, -12.1], radii: [1.8, 1.8, 1.1], material: bush}
    - {xy: [48.2, -2.7], radii: [1.8, 1.8, 1.1], material: bush}
    - {xy: [45.4, 12.6], radii: [1.8, 1.8, 1.1], material: bush}
    - {xy: [47.2, 32.1], radii: [1.2, 1.2, 0.7], material: bush}
    - {xy: [32.7, 29.6], radii: [1.8, 1.8, 1.1], material: bush}
    - {xy: [24.1, 42.8], radii: [1.8, 1.8, 1.1], material: bush}
    - {xy: [12.0, 32.8], radii: [1.2, 1.2, 0.7], material: bush}
    - {xy: [-5.9, 35.2], radii: [1.8, 1.8, 1.1], material: bush}
    - {xy: [-17.6, 21.3], radii: [1.8, 1.8, 1.1], material: bush}
    - {xy: [-26.1, 33.4], radii: [1.2, 1.2, 0.7], material: bush}
    - {xy: [-41.8, 38.2], radii: [1.2, 1.2, 0.7], material: bush}
    - {xy: [-34.4, 47.3], radii: [1.5, 1.5, 0.9], material: bush}
    - {xy: [-30.1, 60.7], radii: [1.5, 1.5, 0.9], material: bush}
    - {xy: [-15.6, 62.1], radii: [1.2, 1.2, 0.7], material: bush}
    - {xy: [0.4, 73.1], radii: [1.2, 1.2, 0.7], material: bush}
    - {xy: [11.9, 63.6], radii: [1.2, 1.2, 0.7], material: bush}
    - {xy: [25.3, 70.0], radii: [1.5, 1.5, 0.9], material: bush}

trajectory:
  # Corners rounded with a 6 m radius: the polyline is 339.9 m, the path 331.6 m.
  waypoints:
    - [-50, -20]
    - [0, -30]
    - [40, -10]
    - [55, 25]
    - [20, 40]
    - [-20, 25]
    - [-45, 45]
    - [-10, 70]
    - [40, 65]
  corner_radius_m: 6
  speed: {cruise_mps: 1.2, ramp_s: 3, start_standstill_s: 5, end_standstill_s: 5}

moving_objects:
  # Walkers on the path itself, one on each of two legs.
  - {kind: pedestrian, waypoints: [[-20, 25], [-45, 45]], speed_mps: 1.0}
  - {kind: pedestrian, waypoints: [[0, -30], [40, -10]], speed_mps: 1.3, start_offset_m: 15}
