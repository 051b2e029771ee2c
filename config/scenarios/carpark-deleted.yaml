# The car park with the LiDAR blinded by deletion, the paper's protocol: the packets of one 25 s
# stretch in the middle of the lap are left out of the capture (the IMU and radar go on). The lap
# moves from 5 s to 257.1 s after the start, so 110..135 s lies well inside it: the vehicle is
# then on the north lane.
base: carpark
name: carpark-deleted
description: carpark with the LiDAR deleted for 25 s mid-lap
sensors:
  lidar:
    deleted:
      - {start_s: 110, end_s: 135}
