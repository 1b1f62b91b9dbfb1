# route_signal_ok: signals of both directions, route defaults and a signal's
# own overrides (tests/fixtures/route_ok.yaml with signals added)
name: Test line
length: 10 km
gradients:
  - {from: 0 km, gradient: 0 permille}
  - {from: 4 km, gradient: 5 permille}
curves:
  - {from: 1 km, to: 2 km, radius: 500 m}
  - {from: 3 km, to: 3.5 km, radius: 800 m}
speed_limits:
  - {from: 0 km, limit: 100 km/h}
  - {from: 6 km, limit: 80 km/h}
stops:
  - {at: 0 km, name: A}
  - {at: 5 km, name: B, dwell: 30 s}
  - {at: 10 km, name: C}
signals:
  - {at: 3.0 km, name: A, distant: 1.0 km}
  - {at: 4.0 km, name: C, direction: down, distant: 1.0 km}
  - {at: 4.5 km, name: B, direction: up, distant: 1.0 km, overlap: 100 m}
  - {at: 7.5 km, name: A, direction: down, distant: 2 km, sighting: 200 m, setup: 0.5 min, reaction: 12 s, release: 0 s}
  - {at: 9 km, name: D}
blocking: {sighting: 150 m, overlap: 50 m, setup: 6 s, reaction: 9 s, release: 3 s}
