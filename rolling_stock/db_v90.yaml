# DB class V 90 (290/294): four-axle diesel-hydraulic heavy shunting and
# trip-freight locomotive.
#
# Converted by hand from railtoolkit/TrainRuns.jl-Tutorials @ e4eba50,
# data/freight_train.yaml (vehicle id DB_V90), copy in
# tests/data/railtoolkit/freight_train.yaml. Licence: ISC, copyright the
# railtoolkit authors (Max Kannenberg, Martin Scheidt); see SOURCES.md.
#
# Conversion (railtoolkit unit model, see src/import.c's header):
#   R = g/1000 [ base_resistance m_td + rolling_resistance m_tc
#                + air_resistance m ((v + 15 km/h)/100 km/h)^2 ],
#   m_td = mass_traction = 80 t = mass, so m_tc = 0
#   -> form: wende, a_driven = base_resistance, a_carrying = 0 (no carrying
#      axles; the source gives no rolling_resistance), c_per_100kmh2 =
#      air_resistance, headwind = 15 km/h, adhesive_mass = mass_traction.
id: db_v90
name: DB class V 90 (290/294)
kind: locomotive
source: "railtoolkit/TrainRuns.jl-Tutorials data/freight_train.yaml (ISC), which cites de.wikipedia 'DB-Baureihe V 90', Wende 2003 and Hansen/Pachl 2014"
mass: 80 t                    # source: railtoolkit freight_train.yaml `mass` (de.wikipedia 'DB-Baureihe V 90': Dienstmasse 80,0 t)
axles: 4                      # source: de.wikipedia 'DB-Baureihe V 90', axle arrangement B'B'
driven_axles: 4               # source: de.wikipedia 'DB-Baureihe V 90', axle arrangement B'B'
adhesive_mass: 80 t           # source: railtoolkit freight_train.yaml `mass_traction`
length: 14.32 m               # source: railtoolkit freight_train.yaml `length` (de.wikipedia: 14 320 mm over buffers, 290 021-408)
max_speed: 80 km/h            # source: railtoolkit freight_train.yaml `speed_limit` (de.wikipedia: Schnellgang 80 km/h)
rotating_mass_factor: 1.09    # source: railtoolkit `rotation_mass`, citing Hansen/Pachl 2014 p. 71 for the traction unit; no load, so the same on the tare
resistance:
  form: wende
  a_driven: 2.2 permille      # source: railtoolkit `base_resistance`, citing Wende 2003 p. 151 "4-achsige Diesellokomotive" (2.2 to 3.5 permille)
  a_carrying: 0 permille      # source: no carrying axles (B'B'); the railtoolkit file gives no rolling_resistance
  # source: railtoolkit `air_resistance` 0.01 permille, kept exactly as published so that
  # runs can be compared with TrainRuns.jl; note that the older TrainRuns.jl file
  # data/vehicles/vehicle_freight.yaml gave F_Rt2 = 7500 N for the same locomotive
  # (Wende 2003 p. 151, centre cab, 5000 to 10000 N), which would be about 9.6 permille of 80 t.
  c_per_100kmh2: 0.01 permille
  headwind: 15 km/h           # source: railtoolkit model, headwind allowance dv = 15 km/h (railtoolkit model as src/import.c's header states it)
traction:
  # no `power`: the tractive-effort table (at the wheel) already holds the power limit;
  # de.wikipedia gives 800 kW installed and 639 kW at the gearbox output (Traktionsleistung)
  starting_effort: 186940 N   # source: railtoolkit freight_train.yaml, first row of `tractive_effort` (de.wikipedia: 188 kN in Schnellgang)
  tractive_effort:            # source: railtoolkit freight_train.yaml `tractive_effort` ([km/h, N], full table, unchanged)
    - [0 km/h, 186940 N]
    - [1 km/h, 186940 N]
    - [2 km/h, 182310 N]
    - [3 km/h, 177680 N]
    - [4 km/h, 173050 N]
    - [5 km/h, 168420 N]
    - [6 km/h, 163790 N]
    - [7 km/h, 159160 N]
    - [8 km/h, 154530 N]
    - [9 km/h, 149240 N]
    - [10 km/h, 144120 N]
    - [11 km/h, 139150 N]
    - [12 km/h, 134340 N]
    - [13 km/h, 129690 N]
    - [14 km/h, 125200 N]
    - [15 km/h, 120860 N]
    - [16 km/h, 116680 N]
    - [17 km/h, 112660 N]
    - [18 km/h, 108790 N]
    - [19 km/h, 105080 N]
    - [20 km/h, 101530 N]
    - [21 km/h, 98120 N]
    - [22 km/h, 94840 N]
    - [23 km/h, 91700 N]
    - [24 km/h, 88700 N]
    - [25 km/h, 85840 N]
    - [26 km/h, 83110 N]
    - [27 km/h, 80520 N]
    - [28 km/h, 78070 N]
    - [29 km/h, 75750 N]
    - [30 km/h, 73580 N]
    - [31 km/h, 71600 N]
    - [32 km/h, 69660 N]
    - [33 km/h, 67770 N]
    - [34 km/h, 65930 N]
    - [35 km/h, 64130 N]
    - [36 km/h, 62380 N]
    - [37 km/h, 60670 N]
    - [38 km/h, 59010 N]
    - [39 km/h, 57400 N]
    - [40 km/h, 55830 N]
    - [41 km/h, 54300 N]
    - [42 km/h, 52820 N]
    - [43 km/h, 51390 N]
    - [44 km/h, 50000 N]
    - [45 km/h, 48660 N]
    - [46 km/h, 48080 N]
    - [47 km/h, 47220 N]
    - [48 km/h, 46380 N]
    - [49 km/h, 45550 N]
    - [50 km/h, 44730 N]
    - [51 km/h, 43930 N]
    - [52 km/h, 43140 N]
    - [53 km/h, 42370 N]
    - [54 km/h, 41610 N]
    - [55 km/h, 40870 N]
    - [56 km/h, 40140 N]
    - [57 km/h, 39430 N]
    - [58 km/h, 38730 N]
    - [59 km/h, 38040 N]
    - [60 km/h, 37370 N]
    - [61 km/h, 36720 N]
    - [62 km/h, 36070 N]
    - [63 km/h, 35450 N]
    - [64 km/h, 34830 N]
    - [65 km/h, 34230 N]
    - [66 km/h, 33650 N]
    - [67 km/h, 33080 N]
    - [68 km/h, 32520 N]
    - [69 km/h, 31980 N]
    - [70 km/h, 31450 N]
    - [71 km/h, 30940 N]
    - [72 km/h, 30440 N]
    - [73 km/h, 29960 N]
    - [74 km/h, 29490 N]
    - [75 km/h, 29030 N]
    - [76 km/h, 28590 N]
    - [77 km/h, 28170 N]
    - [78 km/h, 27760 N]
    - [79 km/h, 27360 N]
    - [80 km/h, 26980 N]
  efficiency: 0.30            # assumed: fuel-to-wheel efficiency of a diesel-hydraulic locomotive (de.wikipedia's 639 kW at the gearbox from 800 kW installed is 0.80 for the transmission; engine efficiency about 0.38 assumed)
  energy: diesel              # source: de.wikipedia 'DB-Baureihe V 90' (hydrodynamische Leistungsübertragung)
adhesion: curtius-kniffler    # assumed: project default for dry rail; no source gives an adhesion law for this locomotive
braking:
  # assumed: the railtoolkit file gives no a_braking, so TrainRuns.jl uses its freight-train
  # default 0.225 m/s2 (railtoolkit model as src/import.c's header states it); kept for comparable runs. The older
  # TrainRuns.jl file data/vehicles/vehicle_freight.yaml gave 0.4124 m/s2 (FBS) for V 90 + 10 Facs 124.
  deceleration: 0.225 m/s2
