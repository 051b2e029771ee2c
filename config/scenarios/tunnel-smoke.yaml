# `tunnel` with a dense smoke slug, the classic tunnel-fire case: a 180 m long body of smoke that
# fills the tunnel's cross-section and drifts east with the longitudinal ventilation at 1.5 m/s,
# the way the vehicle drives. The vehicle catches it up at the end of the first straight and
# drives through it into the curve: dense smoke from about 21.7 s to 38.8 s (17 s, x = 143 to
# 348 m), most of it at 15 m/s and then braking to 10 m/s.
#
# The slug is an axis-aligned box: 180 m along x, and 28 m across so that it still spans the
# tunnel where the curve has moved the centre line 7 m north (x = 348 m); outside the walls it
# changes nothing, as no ray gets there. Visibility in it is about 3.9 m (3.9 / k, k = 1 1/m).
base: tunnel
name: tunnel-smoke
description: tunnel with a dense smoke slug drifting with the ventilation, 17 s of it
smoke:
  volumes:
    - shape: box
      center: [200, 0, 3.0]
      extent: [90, 14, 3.2]
      wind_mps: [1.5, 0, 0]
      density: {start_s: 0, ramp_up_s: 0, hold_s: 1000, fade_s: 0, peak_extinction_per_m: 1.0}
