# Two sections of the level, straight 20 km test line (routes/flat.yaml) one
# after the other: each from rest to rest on the level under one limit, so
# each takes the same minimum time (696.6 s for a DB 425); B dwells 30 s.
name: Flat test line, two sections
gradients:
  - {from: 0 km, gradient: 0 permille}
speed_limits:
  - {from: 0 km, limit: 108 km/h}      # 30 m/s
stops:
  - {at: 0 km, name: A}
  - {at: 20 km, name: B, dwell: 30 s}
  - {at: 40 km, name: C}
