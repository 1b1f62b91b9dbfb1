# Siemens Desiro Classic, DB class 642: two-car diesel multiple unit.
#
# Converted by hand from railtoolkit/TrainRuns.jl-Tutorials @ e4eba50,
# data/local_train.yaml (vehicle id DB_BR_642), copy in
# tests/data/railtoolkit/local_train.yaml. Licence: ISC, copyright the
# railtoolkit authors (Max Kannenberg, Martin Scheidt); the ISC permission
# notice applies to the figures taken from that file (see SOURCES.md).
#
# Conversion (railtoolkit unit model, see src/import.c's header):
#   R = g/1000 [ base_resistance m_td + rolling_resistance m_tc
#                + air_resistance m ((v + 15 km/h)/100 km/h)^2 ]
#   with m_td = mass_traction, m_tc = mass - mass_traction
#   -> form: wende, a_driven = base_resistance, a_carrying = rolling_resistance,
#      c_per_100kmh2 = air_resistance, headwind = 15 km/h,
#      adhesive_mass = mass_traction.
#   a_braking -0.4253 m/s2 -> braking deceleration 0.4253 m/s2.
id: db_642
name: Siemens Desiro Classic (DB class 642)
kind: multiple_unit
source: "railtoolkit/TrainRuns.jl-Tutorials data/local_train.yaml (ISC), which cites de.wikipedia 'Siemens Desiro Classic' and Wende, Fahrdynamik des Schienenverkehrs, 2003"
mass: 68 t                    # source: railtoolkit local_train.yaml `mass` (de.wikipedia 'Siemens Desiro Classic': Dienstmasse 68 t)
load: 20 t                    # source: railtoolkit local_train.yaml `load_limit` (de.wikipedia: Höchstgewicht 88 t); TrainRuns runs the unit fully loaded
axles: 6                      # source: de.wikipedia 'Siemens Desiro Classic', axle arrangement B'2'B'
driven_axles: 4               # source: de.wikipedia 'Siemens Desiro Classic', axle arrangement B'2'B'
adhesive_mass: 45.333 t       # source: railtoolkit local_train.yaml `mass_traction` (68 t x 4/6 driven axles)
length: 41.7 m                # source: railtoolkit local_train.yaml `length` (de.wikipedia: Länge über Kupplung 41 700 mm)
max_speed: 120 km/h           # source: railtoolkit local_train.yaml `speed_limit` (de.wikipedia: 120 km/h)
rotating_mass_factor: 1.1035  # source: railtoolkit `rotation_mass` 1.08, citing Wende 2003 p. 13 "Zug, überschlägliche Berechnung", which TrainRuns applies to the loaded 68 + 20 = 88 t: 0.08 x 88 = 7.04 t; on the 68 t tare: 1 + 7.04/68 = 1.1035
resistance:
  form: wende
  a_driven: 3.0 permille      # source: railtoolkit `base_resistance`, citing Wende 2003 p. 151 f_WL0 (2.5 to 3.5 permille)
  a_carrying: 1.4 permille    # source: railtoolkit `rolling_resistance`, citing Wende 2003 p. 151 f_WW0 (1.2 to 1.6 permille)
  c_per_100kmh2: 3.9 permille # source: railtoolkit `air_resistance`, citing Wende 2003 p. 151 (2200 N + 400 N for a second section = 2600 N on 68 t)
  headwind: 15 km/h           # source: railtoolkit model, headwind allowance dv = 15 km/h (railtoolkit model as src/import.c's header states it)
traction:
  # no `power`: the tractive-effort table (at the wheel) already holds the power limit;
  # the engines are rated 2 x 275 kW (source: de.wikipedia 'Siemens Desiro Classic', Dauerleistung)
  starting_effort: 94400 N    # source: railtoolkit local_train.yaml, first row of `tractive_effort`
  tractive_effort:            # source: railtoolkit local_train.yaml `tractive_effort` ([km/h, N], full table, unchanged)
    - [0 km/h, 94400 N]
    - [1 km/h, 94400 N]
    - [2 km/h, 92800 N]
    - [3 km/h, 91200 N]
    - [4 km/h, 89600 N]
    - [5 km/h, 88000 N]
    - [6 km/h, 86400 N]
    - [7 km/h, 84800 N]
    - [8 km/h, 83200 N]
    - [9 km/h, 81600 N]
    - [10 km/h, 80000 N]
    - [11 km/h, 78160 N]
    - [12 km/h, 76290 N]
    - [13 km/h, 74420 N]
    - [14 km/h, 72550 N]
    - [15 km/h, 70680 N]
    - [16 km/h, 68810 N]
    - [17 km/h, 66940 N]
    - [18 km/h, 65070 N]
    - [19 km/h, 63200 N]
    - [20 km/h, 61330 N]
    - [21 km/h, 59460 N]
    - [22 km/h, 57590 N]
    - [23 km/h, 55720 N]
    - [24 km/h, 53850 N]
    - [25 km/h, 51980 N]
    - [26 km/h, 50110 N]
    - [27 km/h, 48240 N]
    - [28 km/h, 46370 N]
    - [29 km/h, 44500 N]
    - [30 km/h, 42630 N]
    - [31 km/h, 40760 N]
    - [32 km/h, 38890 N]
    - [33 km/h, 38110 N]
    - [34 km/h, 37330 N]
    - [35 km/h, 36550 N]
    - [36 km/h, 35770 N]
    - [37 km/h, 35600 N]
    - [38 km/h, 35600 N]
    - [39 km/h, 35600 N]
    - [40 km/h, 35600 N]
    - [41 km/h, 35600 N]
    - [42 km/h, 35600 N]
    - [43 km/h, 35550 N]
    - [44 km/h, 35280 N]
    - [45 km/h, 35010 N]
    - [46 km/h, 34740 N]
    - [47 km/h, 34280 N]
    - [48 km/h, 33560 N]
    - [49 km/h, 32880 N]
    - [50 km/h, 32220 N]
    - [51 km/h, 31590 N]
    - [52 km/h, 26300 N]
    - [53 km/h, 26300 N]
    - [54 km/h, 26300 N]
    - [55 km/h, 26300 N]
    - [56 km/h, 26300 N]
    - [57 km/h, 25990 N]
    - [58 km/h, 25840 N]
    - [59 km/h, 25690 N]
    - [60 km/h, 25540 N]
    - [61 km/h, 25390 N]
    - [62 km/h, 25240 N]
    - [63 km/h, 25090 N]
    - [64 km/h, 25140 N]
    - [65 km/h, 24760 N]
    - [66 km/h, 24380 N]
    - [67 km/h, 24020 N]
    - [68 km/h, 23660 N]
    - [69 km/h, 23320 N]
    - [70 km/h, 22990 N]
    - [71 km/h, 19400 N]
    - [72 km/h, 19400 N]
    - [73 km/h, 19400 N]
    - [74 km/h, 19400 N]
    - [75 km/h, 19400 N]
    - [76 km/h, 19400 N]
    - [77 km/h, 19400 N]
    - [78 km/h, 19400 N]
    - [79 km/h, 19400 N]
    - [80 km/h, 19400 N]
    - [81 km/h, 19440 N]
    - [82 km/h, 19310 N]
    - [83 km/h, 19180 N]
    - [84 km/h, 19050 N]
    - [85 km/h, 18920 N]
    - [86 km/h, 18670 N]
    - [87 km/h, 18460 N]
    - [88 km/h, 18250 N]
    - [89 km/h, 15360 N]
    - [90 km/h, 15310 N]
    - [91 km/h, 15260 N]
    - [92 km/h, 15210 N]
    - [93 km/h, 15160 N]
    - [94 km/h, 15110 N]
    - [95 km/h, 15060 N]
    - [96 km/h, 15010 N]
    - [97 km/h, 14960 N]
    - [98 km/h, 14910 N]
    - [99 km/h, 14860 N]
    - [100 km/h, 14810 N]
    - [101 km/h, 14760 N]
    - [102 km/h, 14710 N]
    - [103 km/h, 14660 N]
    - [104 km/h, 14610 N]
    - [105 km/h, 14560 N]
    - [106 km/h, 14510 N]
    - [107 km/h, 14460 N]
    - [108 km/h, 14410 N]
    - [109 km/h, 14360 N]
    - [110 km/h, 14310 N]
    - [111 km/h, 14460 N]
    - [112 km/h, 14340 N]
    - [113 km/h, 14210 N]
    - [114 km/h, 14080 N]
    - [115 km/h, 13960 N]
    - [116 km/h, 13840 N]
    - [117 km/h, 13720 N]
    - [118 km/h, 13610 N]
    - [119 km/h, 13490 N]
    - [120 km/h, 13380 N]
  efficiency: 0.30            # assumed: fuel-to-wheel efficiency of a diesel-mechanical unit with hydraulic starting converter; no published figure for this type found
  energy: diesel              # source: de.wikipedia 'Siemens Desiro Classic' (dieselmechanisch)
adhesion: curtius-kniffler    # assumed: project default for dry rail; no source gives an adhesion law for this unit
braking:
  deceleration: 0.4253 m/s2   # source: railtoolkit local_train.yaml `a_braking` -0.4253 m/s2 (from an FBS running-time diagram, per TrainRuns.jl data/vehicles/vehicle_passenger_suburban.yaml)
