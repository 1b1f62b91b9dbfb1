# DB DBpza 682.2 / DApza 687.2: Bombardier double-deck intermediate coach of
# the DB Intercity 2 (Twindexx Vario), 160 km/h.
#
# Converted by hand from railtoolkit/TrainRuns.jl, test/data/trains/
# longdistance.yaml (vehicle id DABpza68, commit 191d19d), licence ISC,
# copyright 2022 Max Kannenberg, Martin Scheidt; see SOURCES.md.
#
# Conversion (railtoolkit passenger-wagon model, src/import.c's header):
#   R = g/1000 m_full [ base_resistance + rolling_resistance (v/100)
#                       + air_resistance ((v + 15)/100)^2 ],  m_full = mass + load_limit
#   -> form: sauthoff, a = base_resistance, b_per_100kmh = rolling_resistance,
#      c_per_100kmh2 = air_resistance, headwind = 15 km/h; load = load_limit.
id: db_dbpza_682
name: DB DBpza 682.2 double-deck IC2 coach
kind: coach
source: "railtoolkit/TrainRuns.jl test/data/trains/longdistance.yaml (ISC), which cites de.wikipedia 'Bombardier Twindexx Vario' and Wende 2003 p. 153"
mass: 50 t                    # source: railtoolkit longdistance.yaml `mass`, citing de.wikipedia 'Bombardier Twindexx Vario'
load: 20 t                    # source: railtoolkit longdistance.yaml `load_limit`, citing de.wikipedia 'Bombardier Twindexx Vario'; TrainRuns runs cars fully loaded
axles: 4                      # assumed: two two-axle bogies, as on conventional bogie coaches; the railtoolkit file gives no axle count
length: 26.8 m                # source: railtoolkit longdistance.yaml `length`, citing de.wikipedia 'Bombardier Twindexx Vario'
max_speed: 160 km/h           # source: railtoolkit longdistance.yaml `speed_limit`, citing de.wikipedia 'Bombardier Twindexx Vario'
rotating_mass_factor: 1.084   # source: railtoolkit `rotation_mass` 1.06, citing Hansen/Pachl 2014 p. 71, which TrainRuns applies to the loaded 50 + 20 = 70 t: 0.06 x 70 = 4.2 t; on the 50 t tare: 1 + 4.2/50 = 1.084
resistance:
  form: sauthoff
  a: 2.0 permille             # source: railtoolkit `base_resistance`, citing Wende 2003 p. 153 "Doppelstockgliederzüge"
  b_per_100kmh: 0.715 permille # source: railtoolkit `rolling_resistance`, citing Wende 2003 p. 153 "Doppelstockgliederzüge"
  c_per_100kmh2: 3.64 permille # source: railtoolkit `air_resistance`, citing Wende 2003 p. 153 "Doppelstockgliederzüge"
  headwind: 15 km/h           # source: railtoolkit passenger model, dv = 15 km/h (railtoolkit model as src/import.c's header states it)
