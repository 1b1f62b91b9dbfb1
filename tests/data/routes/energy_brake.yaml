# Level, straight test line for a braking curve in closed form
# (tests/unit/test_energy.c): entered at 144 km/h (40 m/s), the limit, a stop
# 2 km on; a train braking at 0.5 m/s2 holds 400 m and brakes over 1600 m.
name: Energy braking test line
gradients:
  - {from: 0 km, gradient: 0 permille}
speed_limits:
  - {from: 0 km, limit: 144 km/h}
stops:
  - {at: 0 km, name: A}
  - {at: 2 km, name: B}
