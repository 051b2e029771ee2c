# The car park with two dense, drifting smoke plumes on the lane, the paper's smoke condition:
# the LiDAR is blinded (missing sectors and a haze of near returns) while the vehicle drives
# through each plume, the radar sees through. Aimed at about 190 degraded LiDAR scans in all
# (10 scans/s): roughly 9-10 s inside dense smoke per plume. Measured with seed 1: 192 scans
# degraded, 97 in plume A (64.0-73.6 s) and 95 in plume B (136.0-145.4 s).
#
# Timing: the lap starts moving at 5 s and, after a 3 s ramp, cruises at 1 m/s, so the vehicle is
# at arclength s (m from the start point (0, -23)) at about t = s + 6.5 s. Plume A sits on the
# east lane at (41, 0), s = 62.3 m, t = 68.8 s; plume B on the north lane at (-10, 23),
# s = 134.6 m, t = 141.1 s. Each plume's centre is placed so that its wind drift brings it onto
# the lane at that time: center = lane point - wind_mps * (t_pass - start_s).
#
# Tuning knobs: the time spent in dense smoke is the plume's extent along the lane (y for A,
# x for B) times 2 divided by the speed; how dense is peak_extinction_per_m (visibility is about
# 3.9 / k: 0.6 1/m is 6.5 m); start_s / ramp_up_s / hold_s / fade_s shift and stretch the dense
# period. Change center together with start_s (see the formula above).
base: carpark
name: smoke
description: carpark with two dense drifting smoke plumes on the lane
smoke:
  volumes:
    # Plume A, east lane: dense from 56.8 s to 81.8 s, drifting 0.1 m/s east and 0.05 m/s north.
    - shape: ellipsoid
      center: [39.0, -1.0, 1.5]
      extent: [3.5, 4.4, 2.5]
      wind_mps: [0.1, 0.05, 0]
      density: {start_s: 48.8, ramp_up_s: 8, hold_s: 25, fade_s: 8, peak_extinction_per_m: 0.6}
    # Plume B, north lane: dense from 129.1 s to 154.1 s, drifting 0.1 m/s south.
    - shape: ellipsoid
      center: [-10.0, 25.0, 1.5]
      extent: [4.4, 3.5, 2.5]
      wind_mps: [0, -0.1, 0]
      density: {start_s: 121.1, ramp_up_s: 8, hold_s: 25, fade_s: 8, peak_extinction_per_m: 0.6}
