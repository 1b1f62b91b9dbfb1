# The railtoolkit block-section example (block_sections.yaml beside this
# file: TrainRuns.jl-Tutorials @ e4eba50, data/block_sections.yaml, ISC
# licence, Copyright (c) 2022 Martin Scheidt) written as a trainsim route
# with signals, for the blocking times of TrainRuns.jl's tutorial (basic.jl,
# "Blocking time"): the same 10 km level path at 160 km/h, run from rest
# at 0 m to a stop at 10 km, as TrainRuns runs a path.
#
# The tutorial times block A (main signal 0 to main signal 1) from the head
# at "0:view point" (1850 m) to the rear at "1:clearing point" (4550 m),
# and block B (main signal 1 to 2) from the head at "1:view point"
# (3350 m) to the rear at "2:clearing point" (6050 m); it adds no setup,
# reaction or release time ("for this example we will waive").  Its points
# are main signal k at 3000, 4500, 6000 m, distant signal k 1000 m before
# it, view point 150 m before the distant signal, clearing point 50 m
# beyond the main signal.  trainsim's block from signal k to k + 1 runs
# from the head at (at_k - distant_k - sighting) to the head at
# (at_k+1 + overlap + train length), the rear at at_k+1 + overlap, plus
# setup, reaction and release, so the mapping is one to one:
#   tutorial main signal k          -> signal k, at the same place
#   distant signal k (1000 m before) -> distant: 1000 m
#   view point (150 m before it)    -> sighting: 150 m
#   clearing point (50 m beyond)    -> overlap: 50 m (the rear, as there)
#   no clearing or release time     -> setup, reaction, release 0
# trainsim's block 0-1 is the tutorial's block A (1850 m to 4550 m + L),
# block 1-2 its block B (3350 m to 6050 m + L).
name: "10 km, 160 km/h (railtoolkit block sections, with signals)"
source: "railtoolkit TrainRuns.jl-Tutorials e4eba50 data/block_sections.yaml (ISC), signals laid out from its points of interest"
length: 10000 m
gradients:
  - {from: 0 m, gradient: 0 permille}
speed_limits:
  - {from: 0 m, limit: 160 km/h}
stops:
  - {at: 0 m, name: start}
  - {at: 10000 m, name: end}
signals:
  - {at: 3000 m, name: "0", distant: 1000 m}
  - {at: 4500 m, name: "1", distant: 1000 m}
  - {at: 6000 m, name: "2", distant: 1000 m}
blocking: {sighting: 150 m, overlap: 50 m, setup: 0 s, reaction: 0 s, release: 0 s}
