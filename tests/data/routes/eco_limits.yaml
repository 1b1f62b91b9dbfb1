# Level, straight test line of 8 km with a drop of the speed limit from
# 100 km/h to 60 km/h at 2.5 km and its rise back to 100 km/h at 4 km, for
# energy-efficient driving through a lower limit inside a section
# (tests/unit/test_eco_ref.c).
name: Eco limits test line
gradients:
  - {from: 0 km, gradient: 0 permille}
speed_limits:
  - {from: 0 km, limit: 100 km/h}
  - {from: 2.5 km, limit: 60 km/h}
  - {from: 4 km, limit: 100 km/h}
stops:
  - {at: 0 km, name: A}
  - {at: 8 km, name: B}
