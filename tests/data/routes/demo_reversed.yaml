# The demo line (routes/demo.yaml) mirrored BY HAND, for tests/unit/test_reverse.c
# and the golden case run_reverse: the same track run from Delta to Alpha.
# Every position is 42 km - x (a piece [a, b) became [42 - b, 42 - a), so
# the pieces come in reverse order), every gradient changed sign, curves,
# the tunnel and the limits kept their values, the stops run backwards with
# their dwells.  E.g. the bank 18.0-26.0 km at 11.5 permille is here
# 42 - 26.0 = 16.0 to 42 - 18.0 = 24.0 km at -11.5 permille.
name: Demo line (invented profile, not a real line)
source: "hand-mirrored copy of routes/demo.yaml (invented; no real line)"
length: 42 km
gradients:
  - {from: 0.0 km,  gradient: 0 permille}       # Delta station approach (40.5-42)
  - {from: 1.5 km,  gradient: -1.5 permille}    # 38.0-40.5 at +1.5
  - {from: 4.0 km,  gradient: 4.0 permille}     # 35.0-38.0 at -4.0
  - {from: 7.0 km,  gradient: 12.0 permille}    # the descent 31-35 at -12, climbed
  - {from: 11.0 km, gradient: 6.0 permille}     # 28.6-31.0 at -6.0
  - {from: 13.4 km, gradient: 0 permille}       # Charlie, level (27.2-28.6)
  - {from: 14.8 km, gradient: -3.0 permille}    # 26.0-27.2 at +3.0
  - {from: 16.0 km, gradient: -11.5 permille}   # the bank 18-26 at +11.5, descended
  - {from: 24.0 km, gradient: -5.0 permille}    # 15.2-18.0 at +5.0
  - {from: 26.8 km, gradient: 0 permille}       # Bravo, level (14.0-15.2)
  - {from: 28.0 km, gradient: -4.0 permille}    # 11.0-14.0 at +4.0
  - {from: 31.0 km, gradient: 0 permille}       # 8.0-11.0 level
  - {from: 34.0 km, gradient: 3.5 permille}     # 4.5-8.0 at -3.5
  - {from: 37.5 km, gradient: -2.0 permille}    # 1.0-4.5 at +2.0
  - {from: 41.0 km, gradient: 0 permille}       # Alpha (0-1.0)
curves:
  - {from: 0.3 km,  to: 0.7 km,  radius: 300 m}    # 41.3-41.7
  - {from: 2.4 km,  to: 3.0 km,  radius: 600 m}    # 39.0-39.6
  - {from: 7.8 km,  to: 9.0 km,  radius: 1200 m}   # 33.0-34.2
  - {from: 15.4 km, to: 16.0 km, radius: 600 m}    # 26.0-26.6
  - {from: 18.7 km, to: 19.5 km, radius: 450 m}    # 22.5-23.3
  - {from: 21.0 km, to: 21.8 km, radius: 450 m}    # 20.2-21.0
  - {from: 28.0 km, to: 28.6 km, radius: 600 m}    # 13.4-14.0
  - {from: 31.8 km, to: 33.0 km, radius: 1200 m}   # 9.0-10.2
  - {from: 38.6 km, to: 39.5 km, radius: 1200 m}   # 2.5-3.4
  - {from: 41.3 km, to: 41.7 km, radius: 300 m}    # 0.3-0.7
speed_limits:
  - {from: 0.0 km,  limit: 60 km/h}     # 41.0-42.0
  - {from: 1.0 km,  limit: 100 km/h}    # 38.2-41.0
  - {from: 3.8 km,  limit: 160 km/h}    # 32.0-38.2
  - {from: 10.0 km, limit: 130 km/h}    # 27.0-32.0
  - {from: 15.0 km, limit: 100 km/h}    # 19.0-27.0
  - {from: 23.0 km, limit: 130 km/h}    # 16.0-19.0
  - {from: 26.0 km, limit: 100 km/h}    # 12.8-16.0
  - {from: 29.2 km, limit: 160 km/h}    # 7.5-12.8
  - {from: 34.5 km, limit: 130 km/h}    # 1.0-7.5
  - {from: 41.0 km, limit: 60 km/h}     # 0-1.0
stops:
  - {at: 0 km,    name: Delta}
  - {at: 14.1 km, name: Charlie, dwell: 45 s}   # 42 - 27.9
  - {at: 27.4 km, name: Bravo, dwell: 60 s}     # 42 - 14.6
  - {at: 42 km,   name: Alpha}
tunnels:
  - {from: 17.4 km, to: 19.0 km, factor: 2.0}   # 23.0-24.6
# Signals, mirrored BY HAND from routes/demo.yaml: each signal at 42 km - at,
# the down signals there (Delta -> Alpha) the up signals here, the up ones
# the down ones, listed ascending again (so in reverse order), with their
# names and distant signals (1000 m before each in its direction of
# travel, none for Delta exit and Alpha exit) and the same blocking: line;
# routes/demo.yaml's `at` (km) after each.
signals:
  # up: Delta -> Alpha (routes/demo.yaml's down signals)
  - {at: 0.1 km, name: Delta exit}                         # 41.9
  - {at: 2.8 km, name: Block 39.2, distant: 1000 m}        # 39.2
  - {at: 5.5 km, name: Block 36.5, distant: 1000 m}        # 36.5
  - {at: 8.2 km, name: Block 33.8, distant: 1000 m}        # 33.8
  - {at: 10.9 km, name: Block 31.1, distant: 1000 m}       # 31.1
  - {at: 13.6 km, name: Charlie entry, distant: 1000 m}    # 28.4
  - {at: 14.2 km, name: Charlie exit, distant: 1000 m}     # 27.8
  - {at: 16.7 km, name: Block 25.3, distant: 1000 m}       # 25.3
  - {at: 19.2 km, name: Block 22.8, distant: 1000 m}       # 22.8
  - {at: 21.7 km, name: Block 20.3, distant: 1000 m}       # 20.3
  - {at: 24.2 km, name: Block 17.8, distant: 1000 m}       # 17.8
  - {at: 26.9 km, name: Bravo entry, distant: 1000 m}      # 15.1
  - {at: 27.5 km, name: Bravo exit, distant: 1000 m}       # 14.5
  - {at: 29.9 km, name: Block 12.1, distant: 1000 m}       # 12.1
  - {at: 32.4 km, name: Block 9.6, distant: 1000 m}        # 9.6
  - {at: 34.9 km, name: Block 7.1, distant: 1000 m}        # 7.1
  - {at: 37.3 km, name: Block 4.7, distant: 1000 m}        # 4.7
  - {at: 39.4 km, name: Block 2.6, distant: 1000 m}        # 2.6
  - {at: 41.5 km, name: Alpha entry, distant: 1000 m}      # 0.5
  # down: Alpha -> Delta (routes/demo.yaml's up signals)
  - {at: 0.5 km, name: Delta entry, direction: down, distant: 1000 m}       # 41.5
  - {at: 3.2 km, name: Block 38.8, direction: down, distant: 1000 m}        # 38.8
  - {at: 5.9 km, name: Block 36.1, direction: down, distant: 1000 m}        # 36.1
  - {at: 8.6 km, name: Block 33.4, direction: down, distant: 1000 m}        # 33.4
  - {at: 11.3 km, name: Block 30.7, direction: down, distant: 1000 m}       # 30.7
  - {at: 14.0 km, name: Charlie exit, direction: down, distant: 1000 m}     # 28.0
  - {at: 14.6 km, name: Charlie entry, direction: down, distant: 1000 m}    # 27.4
  - {at: 17.5 km, name: Block 24.5, direction: down, distant: 1000 m}       # 24.5
  - {at: 20.0 km, name: Block 22.0, direction: down, distant: 1000 m}       # 22.0
  - {at: 22.5 km, name: Block 19.5, direction: down, distant: 1000 m}       # 19.5
  - {at: 25.0 km, name: Block 17.0, direction: down, distant: 1000 m}       # 17.0
  - {at: 27.3 km, name: Bravo exit, direction: down, distant: 1000 m}       # 14.7
  - {at: 27.9 km, name: Bravo entry, direction: down, distant: 1000 m}      # 14.1
  - {at: 30.0 km, name: Block 12.0, direction: down, distant: 1000 m}       # 12.0
  - {at: 32.1 km, name: Block 9.9, direction: down, distant: 1000 m}        # 9.9
  - {at: 34.5 km, name: Block 7.5, direction: down, distant: 1000 m}        # 7.5
  - {at: 37.0 km, name: Block 5.0, direction: down, distant: 1000 m}        # 5.0
  - {at: 39.5 km, name: Block 2.5, direction: down, distant: 1000 m}        # 2.5
  - {at: 41.9 km, name: Alpha exit, direction: down}                        # 0.1
blocking: {sighting: 150 m, overlap: 50 m, setup: 6 s, reaction: 9 s, release: 3 s}
