# A car park of about 90 x 50 m, the setting of the paper's "cp" sequence: the vehicle drives one
# closed loop of about 250 m round four rows of parked cars at a walking pace, with buildings on
# three sides (their large walls give the radar multipath ghosts), lamp poles, kerbs and a few
# trees. Pedestrians walk near and across the lane; a car drives up and down the road to the
# south. Units: metres, seconds, degrees; the world frame is x east, y north, z up.
name: carpark
description: closed 250 m loop round a car park at 1 m/s, pedestrians and a passing car
seed: 1

world:
  ground:
    material: asphalt
  boxes:
    # Buildings: north (two blocks with a passage between them), west and east. South is open.
    - {xy: [-22, 40], size: [36, 16, 12], material: building_facade}
    - {xy: [22, 40], size: [34, 16, 9], material: building_facade}
    - {xy: [-58, 2], size: [14, 44, 15], material: building_facade}
    - {xy: [57, -8], size: [12, 30, 7], material: concrete}
    # Kerbs round the car park, 4 m outside the lane, and the central island's kerb.
    - {xy: [0, 27], size: [92, 0.3, 0.15], material: kerb_stone}
    - {xy: [0, -27], size: [92, 0.3, 0.15], material: kerb_stone}
    - {xy: [46, 0], size: [0.3, 54, 0.15], material: kerb_stone}
    - {xy: [-46, 0], size: [0.3, 54, 0.15], material: kerb_stone}
    - {xy: [0, 0], size: [64, 2, 0.15], material: kerb_stone}
  box_rows:
    # Parked cars, nose-in (yaw 90: the car's length along y), 2.6 m bays. Each double row is two
    # rows back to back; gaps are empty bays.
    - {xy: [-31.2, 15], step: [2.6, 0], count: 11, size: [4.5, 1.8, 1.5], yaw_deg: 90}
    - {xy: [2.6, 15], step: [2.6, 0], count: 11, size: [4.5, 1.8, 1.5], yaw_deg: 90}
    - {xy: [-31.2, 10.2], step: [2.6, 0], count: 25, size: [4.5, 1.8, 1.5], yaw_deg: 90}
    - {xy: [-31.2, -10.2], step: [2.6, 0], count: 9, size: [4.5, 1.8, 1.5], yaw_deg: 90}
    - {xy: [-5.2, -10.2], step: [2.6, 0], count: 15, size: [4.5, 1.8, 1.5], yaw_deg: 90}
    - {xy: [-31.2, -15], step: [2.6, 0], count: 25, size: [4.5, 1.8, 1.5], yaw_deg: 90}
    # Cars parked along the south road, parallel to it.
    - {xy: [-40, -30.5], step: [6, 0], count: 4, size: [4.5, 1.8, 1.5]}
    - {xy: [16, -30.5], step: [6, 0], count: 3, size: [4.6, 1.9, 1.6]}
  cylinder_rows:
    # Lamp poles: on the central island and along the north and south edges.
    - {xy: [-30, 0], step: [15, 0], count: 5, radius: 0.12, height: 8}
    - {xy: [-36, 25.5], step: [18, 0], count: 5, radius: 0.12, height: 8}
    - {xy: [-36, -25.5], step: [18, 0], count: 5, radius: 0.12, height: 8}
  trees:
    # On the central island, between the poles.
    - {xy: [-22.5, 0], crown_radii: [2, 2, 1.8], trunk_height: 3.5}
    - {xy: [-7.5, 0], crown_radii: [2, 2, 1.8], trunk_height: 3.5}
    - {xy: [7.5, 0], crown_radii: [2, 2, 1.8], trunk_height: 3.5}
    - {xy: [22.5, 0], crown_radii: [2, 2, 1.8], trunk_height: 3.5}
    # South-east corner, outside the kerb.
    - {xy: [50, -24], crown_radii: [3, 3, 2.5], trunk_radius: 0.3, trunk_height: 4}

trajectory:
  # One lap counter-clockwise from the middle of the south lane, corners rounded with a 4 m
  # radius: 2 * (82 + 46) - 4 * (8 - 2 pi) = 249.1 m.
  waypoints: [[0, -23], [41, -23], [41, 23], [-41, 23], [-41, -23]]
  closed: true
  corner_radius_m: 4
  speed: {cruise_mps: 1.0, ramp_s: 3, start_standstill_s: 5, end_standstill_s: 5}

moving_objects:
  # Along the west lane, 4 m inside it.
  - {kind: pedestrian, waypoints: [[-37, -18], [-37, 18]], speed_mps: 1.1}
  # Across the north lane, through the passage between the north buildings.
  - {kind: pedestrian, waypoints: [[5, 18.5], [2, 30]], speed_mps: 1.0, start_offset_m: 4}
  # Along the aisle north of the island.
  - {kind: pedestrian, waypoints: [[-28, 5.5], [28, 5.5]], speed_mps: 1.4, start_offset_m: 20}
  # Across the east lane.
  - {kind: pedestrian, waypoints: [[35, -6], [45, -2]], speed_mps: 1.2}
  # A car driving up and down the south road, 11 m beyond the lane.
  - {kind: car, waypoints: [[-70, -34], [70, -34]], speed_mps: 6}
