# limit_direction.yaml with a typo in a direction (golden case route_direction_typo)
name: Direction limits
length: 10 km
gradients:
  - {from: 0 km, gradient: 0 permille}
speed_limits:
  - {from: 0 km, limit: 100 km/h}
  - {from: 3 km, limit: 60 km/h, direction: up}
  - {from: 3 km, limit: 40 km/h, direction: dwn}
  - {from: 6 km, limit: 100 km/h}
stops:
  - {at: 0 km, name: West}
  - {at: 10 km, name: East}
