# Level, straight test line for the energy accounting in closed form
# (tests/unit/test_energy.c, tests/golden/energy_*): two 5 km sections under
# one limit of 108 km/h (30 m/s), a dwell of 60 s between them.
name: Energy test line
gradients:
  - {from: 0 km, gradient: 0 permille}
speed_limits:
  - {from: 0 km, limit: 108 km/h}
stops:
  - {at: 0 km, name: A}
  - {at: 5 km, name: B, dwell: 60 s}
  - {at: 10 km, name: C}
