# 10 km level, a limit that differs by direction from 3 to 6 km: 60 km/h
# running up (the route's own direction), 40 km/h running down (reversed).
name: Direction limits
length: 10 km
gradients:
  - {from: 0 km, gradient: 0 permille}
speed_limits:
  - {from: 0 km, limit: 100 km/h}
  - {from: 3 km, limit: 60 km/h, direction: up}
  - {from: 3 km, limit: 40 km/h, direction: down}
  - {from: 6 km, limit: 100 km/h}
stops:
  - {at: 0 km, name: West}
  - {at: 10 km, name: East}
