# The park with the LiDAR blinded by deletion for 25 s in the middle of the walk (the walk moves
# from 5 s to 284.3 s after the start).
base: garden
name: garden-deleted
description: garden with the LiDAR deleted for 25 s mid-walk
sensors:
  lidar:
    deleted:
      - {start_s: 130, end_s: 155}
