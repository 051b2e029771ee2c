# `tunnel` with the radar's cycles out of phase with the LiDAR's turns: the radar's clock runs 20 ms
# ahead, so its 20 Hz cycles are measured 20 and 70 ms before each scan's end rather than at it
# and 50 ms before. With lrodomd's default radar lead (sensors.radar.scan_lead_ms, 30 ms) the
# cycle measured 20 ms before a scan's end comes after the scan, and its velocity reaches the
# filter as a measurement of the past: the run exercises that path on every scan.
base: tunnel
name: tunnel-radar-phase
description: tunnel with the radar's cycles 20 ms out of phase with the LiDAR's turns
sensors:
  radar:
    clock: {offset_ms: 20}
