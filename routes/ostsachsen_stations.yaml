# The real line of routes/ostsachsen.yaml (railtoolkit/TrainRuns.jl-Tutorials
# @ e4eba50, data/realworld_path.yaml, ISC; data from the railML example set
# "Ostsachsen_V220", East Saxony railway network by FBS) with ten stops for
# planning examples: its gradient and limit profiles unchanged.
#
# The source gives no stations, so these stops are placed, not surveyed:
# the ends, and about every 10 km the place with the flattest 600 m nearby
# (at most 7.2 permille of path resistance within 300 m either side), named
# by their chainage.  Each has a dwell of 30 s, as a regional service would.
name: "Ostsachsen DG-DN with ten stops (placed for examples)"
source: "routes/ostsachsen.yaml (railtoolkit realworld_path.yaml, ISC) with placed stops"
length: 101800 m
gradients: {csv: ostsachsen_gradients.csv}   # path resistance (gradient + curves), permille
speed_limits: {csv: ostsachsen_limits.csv}
stops:
  - {at: 0 m, name: "km 0.0"}
  - {at: 11400 m, name: "km 11.4", dwell: 30 s}
  - {at: 21450 m, name: "km 21.5", dwell: 30 s}
  - {at: 37350 m, name: "km 37.4", dwell: 30 s}
  - {at: 50300 m, name: "km 50.3", dwell: 30 s}
  - {at: 60000 m, name: "km 60.0", dwell: 30 s}
  - {at: 67150 m, name: "km 67.2", dwell: 30 s}
  - {at: 80100 m, name: "km 80.1", dwell: 30 s}
  - {at: 92500 m, name: "km 92.5", dwell: 30 s}
  - {at: 101800 m, name: "km 101.8"}
