# the first limit holds only up, so the down list starts at 3 km: refused
# (golden case route_direction_gap)
name: Direction limits, no first limit down
length: 10 km
gradients:
  - {from: 0 km, gradient: 0 permille}
speed_limits:
  - {from: 0 km, limit: 100 km/h, direction: up}
  - {from: 3 km, limit: 40 km/h}
stops:
  - {at: 0 km, name: West}
  - {at: 10 km, name: East}
