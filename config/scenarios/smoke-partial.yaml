# The car park with one smoke plume beside the lane, on one side only: while the vehicle drives
# south along the west lane (about t = 170..215 s) the plume fills the gap between the lane and
# the west building on its right, blinding that part of the LiDAR's field of view while the left
# side (the parked cars) stays clear; for per-sector degeneracy decisions. The plume's inner edge
# is 2.5 m from the lane's centre line, so the vehicle never enters it.
#
# Tuning knobs: extent[0] (and the centre's x) sets how much of the right side is covered and how
# close the smoke comes; extent[1] how long the vehicle drives past it (2 * extent[1] / 1 m/s);
# peak_extinction_per_m how opaque it is.
base: carpark
name: smoke-partial
description: carpark with a plume beside the west lane, blinding the right side only
smoke:
  volumes:
    - shape: box
      center: [-46.5, 0, 1.5]
      extent: [3.0, 9.0, 3.0]
      density: {start_s: 165, ramp_up_s: 8, hold_s: 50, fade_s: 8, peak_extinction_per_m: 0.8}
