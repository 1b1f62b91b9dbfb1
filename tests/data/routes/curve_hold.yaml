# Level test line of 20 km limited to 108 km/h (30 m/s), with a curve in each
# of Röckl's three ranges, all met while a train holds 30 m/s: 6 to 8 km of
# 500 m (650/(500 - 55) = 1.460674 permille), 10 to 11 km of 300 m
# (750/300 = 2.5 permille) and 13.0 to 13.5 km of 120 m (5 permille), for the
# closed-form curve work of tests/unit/test_sim.c (curve_hold) and the
# golden cases curve_*.
name: Curve test line
gradients:
  - {from: 0 km, gradient: 0 permille}
curves:
  - {from: 6 km, to: 8 km, radius: 500 m}
  - {from: 10 km, to: 11 km, radius: 300 m}
  - {from: 13 km, to: 13.5 km, radius: 120 m}
speed_limits:
  - {from: 0 km, limit: 108 km/h}      # 30 m/s
stops:
  - {at: 0 km, name: A}
  - {at: 20 km, name: B}
