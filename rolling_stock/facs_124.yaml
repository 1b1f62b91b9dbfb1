# Facs 124: four-axle open hopper wagon for bulk goods (ore, coal) with
# gravity discharge.
#
# Converted by hand from railtoolkit/TrainRuns.jl-Tutorials @ e4eba50,
# data/freight_train.yaml (vehicle id Facs124), copy in
# tests/data/railtoolkit/freight_train.yaml. Licence: ISC, copyright the
# railtoolkit authors (Max Kannenberg, Martin Scheidt); see SOURCES.md.
#
# Conversion (railtoolkit freight-wagon model, see src/import.c's header):
#   R = g/1000 m_full [ base_resistance + air_resistance (v/100 km/h)^2 ],
#   m_full = mass + load_limit
#   -> form: strahl, a = base_resistance, c_per_100kmh2 = air_resistance,
#      headwind = 0 km/h; mass = 25 t tare, load = 59 t (run fully loaded).
id: facs_124
name: Facs 124 hopper wagon (DB)
kind: wagon
source: "railtoolkit/TrainRuns.jl-Tutorials data/freight_train.yaml (ISC), which cites dybas.de g124 (Facs 124), Wende 2003 and Hansen/Pachl 2014"
mass: 25 t                    # source: railtoolkit freight_train.yaml `mass`, citing https://dybas.de/dybas/gw/gw_f_1/g124.html
load: 59 t                    # source: railtoolkit freight_train.yaml `load_limit`, citing dybas.de g124; TrainRuns runs wagons fully loaded
axles: 4                      # source: UIC wagon code letter "a" in "Facs" (four axles)
length: 19.04 m               # source: railtoolkit freight_train.yaml `length`, citing dybas.de g124
max_speed: 100 km/h           # source: railtoolkit freight_train.yaml `speed_limit`, citing dybas.de g124
rotating_mass_factor: 1.1008  # source: railtoolkit `rotation_mass` 1.03, citing Wende 2003 p. 13 "Güterwagenzug beladen" (1.03 to 1.04), a loaded wagon's: 0.03 x (25 + 59) t = 2.52 t; on the 25 t tare: 1 + 2.52/25 = 1.1008
resistance:
  form: strahl
  a: 1.4 permille             # source: railtoolkit `base_resistance`, citing Hansen/Pachl 2014 p. 71 for roller bearings
  c_per_100kmh2: 3.9 permille # source: railtoolkit `air_resistance`, citing Hansen/Pachl 2014 p. 71 for full train loads of coal or ore (adapted to the formula)
  headwind: 0 km/h            # source: railtoolkit freight-wagon model has no headwind allowance (railtoolkit model as src/import.c's header states it)
