# Demo line: an INVENTED route for examples and tests, not a real line.
# 42 km, four stations; a long climb of 8 km at 11.5 permille with a tunnel,
# a 4 km descent at 12 permille, curves from 300 m to 1200 m radius, speed
# limits from 60 to 160 km/h. Every figure here is made up (plausible for a
# mixed-traffic main line), so none carries a source.
name: Demo line (invented profile, not a real line)
source: "invented for trainsim examples; no real line"
length: 42 km
gradients:                        # each holds until the next `from`; + uphill
  - {from: 0 km,    gradient: 0 permille}      # Alpha station
  - {from: 1.0 km,  gradient: 2.0 permille}
  - {from: 4.5 km,  gradient: -3.5 permille}
  - {from: 8.0 km,  gradient: 0 permille}
  - {from: 11.0 km, gradient: 4.0 permille}
  - {from: 14.0 km, gradient: 0 permille}      # Bravo station, level 14.0 to 15.2 km
  - {from: 15.2 km, gradient: 5.0 permille}
  - {from: 18.0 km, gradient: 11.5 permille}   # the bank: 8 km at 11.5 permille
  - {from: 26.0 km, gradient: 3.0 permille}
  - {from: 27.2 km, gradient: 0 permille}      # Charlie station, level 27.2 to 28.6 km
  - {from: 28.6 km, gradient: -6.0 permille}
  - {from: 31.0 km, gradient: -12.0 permille}  # descent: 4 km at -12 permille
  - {from: 35.0 km, gradient: -4.0 permille}
  - {from: 38.0 km, gradient: 1.5 permille}
  - {from: 40.5 km, gradient: 0 permille}      # Delta station approach
curves:                           # non-overlapping, sorted
  - {from: 0.3 km,  to: 0.7 km,  radius: 300 m}
  - {from: 2.5 km,  to: 3.4 km,  radius: 1200 m}
  - {from: 9.0 km,  to: 10.2 km, radius: 1200 m}
  - {from: 13.4 km, to: 14.0 km, radius: 600 m}
  - {from: 20.2 km, to: 21.0 km, radius: 450 m}
  - {from: 22.5 km, to: 23.3 km, radius: 450 m}
  - {from: 26.0 km, to: 26.6 km, radius: 600 m}
  - {from: 33.0 km, to: 34.2 km, radius: 1200 m}
  - {from: 39.0 km, to: 39.6 km, radius: 600 m}
  - {from: 41.3 km, to: 41.7 km, radius: 300 m}
speed_limits:                     # each holds until the next `from`
  - {from: 0 km,    limit: 60 km/h}
  - {from: 1.0 km,  limit: 130 km/h}
  - {from: 7.5 km,  limit: 160 km/h}
  - {from: 12.8 km, limit: 100 km/h}
  - {from: 16.0 km, limit: 130 km/h}
  - {from: 19.0 km, limit: 100 km/h}   # bank with 450 m curves and the tunnel
  - {from: 27.0 km, limit: 130 km/h}
  - {from: 32.0 km, limit: 160 km/h}
  - {from: 38.2 km, limit: 100 km/h}
  - {from: 41.0 km, limit: 60 km/h}
stops:
  - {at: 0 km,    name: Alpha}
  - {at: 14.6 km, name: Bravo, dwell: 60 s}
  - {at: 27.9 km, name: Charlie, dwell: 45 s}
  - {at: 42 km,   name: Delta}
tunnels:                          # factor on the drag of the train's own speed; no headwind inside
  - {from: 23.0 km, to: 24.6 km, factor: 2.0}
# Main signals, for the blocking times of a capacity study.  An ASSUMED
# layout, like the rest of this invented line:
# - every main signal has its distant signal 1000 m before it: the braking
#   distance (Bremswegabstand) of German main lines above 100 and up to
#   160 km/h under the EBO and DB's signalling rules (Ril 819), with the
#   distant allowed 950 to 1500 m before its signal (de.wikipedia.org,
#   "Bremswegabstand");
# - a station reaches 0.3 km before its stop (points and a 250 m platform);
#   its entry signal stands 0.2 km before that, 0.5 km before the stop, and
#   its exit signal 0.1 km beyond the stop, where a train's head stops;
# - block signals between the stations about every 2 to 3 km (2.1 to 2.9 km);
# - the down direction (Delta to Alpha) is laid out the same way about its
#   own stops: entry 0.5 km above a stop, exit 0.1 km below it, block
#   signals 2.1 to 2.9 km apart.
# A run starts at Alpha (up) or Delta (down): their exit signals have no
# distant signal inside the route, so the driver sights the signal itself;
# a run ends at Delta (up) or Alpha (down): no exit signal beyond the route.
signals:
  # up: Alpha -> Delta
  - {at: 0.1 km,  name: Alpha exit}                        # distant would be at -0.9 km
  - {at: 2.5 km,  name: Block 2.5, distant: 1000 m}
  - {at: 5.0 km,  name: Block 5.0, distant: 1000 m}
  - {at: 7.5 km,  name: Block 7.5, distant: 1000 m}
  - {at: 9.9 km,  name: Block 9.9, distant: 1000 m}
  - {at: 12.0 km, name: Block 12.0, distant: 1000 m}
  - {at: 14.1 km, name: Bravo entry, distant: 1000 m}      # Bravo stop at 14.6 km
  - {at: 14.7 km, name: Bravo exit, distant: 1000 m}
  - {at: 17.0 km, name: Block 17.0, distant: 1000 m}
  - {at: 19.5 km, name: Block 19.5, distant: 1000 m}
  - {at: 22.0 km, name: Block 22.0, distant: 1000 m}
  - {at: 24.5 km, name: Block 24.5, distant: 1000 m}
  - {at: 27.4 km, name: Charlie entry, distant: 1000 m}    # Charlie stop at 27.9 km
  - {at: 28.0 km, name: Charlie exit, distant: 1000 m}
  - {at: 30.7 km, name: Block 30.7, distant: 1000 m}
  - {at: 33.4 km, name: Block 33.4, distant: 1000 m}
  - {at: 36.1 km, name: Block 36.1, distant: 1000 m}
  - {at: 38.8 km, name: Block 38.8, distant: 1000 m}
  - {at: 41.5 km, name: Delta entry, distant: 1000 m}      # Delta stop at 42 km
  # down: Delta -> Alpha, positions in this file's chainage; each distant
  # signal stands 1000 m above its signal (at + 1 km)
  - {at: 0.5 km,  name: Alpha entry, direction: down, distant: 1000 m}   # Alpha stop at 0 km
  - {at: 2.6 km,  name: Block 2.6, direction: down, distant: 1000 m}
  - {at: 4.7 km,  name: Block 4.7, direction: down, distant: 1000 m}
  - {at: 7.1 km,  name: Block 7.1, direction: down, distant: 1000 m}
  - {at: 9.6 km,  name: Block 9.6, direction: down, distant: 1000 m}
  - {at: 12.1 km, name: Block 12.1, direction: down, distant: 1000 m}
  - {at: 14.5 km, name: Bravo exit, direction: down, distant: 1000 m}
  - {at: 15.1 km, name: Bravo entry, direction: down, distant: 1000 m}  # Bravo stop at 14.6 km
  - {at: 17.8 km, name: Block 17.8, direction: down, distant: 1000 m}
  - {at: 20.3 km, name: Block 20.3, direction: down, distant: 1000 m}
  - {at: 22.8 km, name: Block 22.8, direction: down, distant: 1000 m}
  - {at: 25.3 km, name: Block 25.3, direction: down, distant: 1000 m}
  - {at: 27.8 km, name: Charlie exit, direction: down, distant: 1000 m}
  - {at: 28.4 km, name: Charlie entry, direction: down, distant: 1000 m} # Charlie stop at 27.9 km
  - {at: 31.1 km, name: Block 31.1, direction: down, distant: 1000 m}
  - {at: 33.8 km, name: Block 33.8, direction: down, distant: 1000 m}
  - {at: 36.5 km, name: Block 36.5, direction: down, distant: 1000 m}
  - {at: 39.2 km, name: Block 39.2, direction: down, distant: 1000 m}
  - {at: 41.9 km, name: Delta exit, direction: down}       # distant would be at 42.9 km
# The route's blocking-time figures (every signal above uses them):
# sighting 150 m and overlap 50 m as in the railtoolkit block-section
# example (TrainRuns.jl-Tutorials, data/block_sections.yaml, ISC licence:
# view point 150 m before the distant signal, clearing point 50 m beyond
# the main signal); setup 6 s, sight and reaction 9 s, release 3 s are
# ASSUMED typical figures of the kind Pachl gives for relay or electronic
# interlockings and automatic block, not measured.
blocking: {sighting: 150 m, overlap: 50 m, setup: 6 s, reaction: 9 s, release: 3 s}
