# EMD JT42CWR "Class 66": six-axle diesel-electric freight locomotive
# (British Rail Class 66, EMD Series 66 on the European mainland).
#
# Source: en.wikipedia "British Rail Class 66" (infobox). No published
# running-resistance figures for this type were found: the resistance
# below is assumed from Wende 2003 p. 151 ranges as quoted in railtoolkit
# data, and is marked so.
id: class_66
name: EMD JT42CWR (British Rail Class 66)
kind: locomotive
source: "en.wikipedia 'British Rail Class 66'; resistance assumed from Wende 2003 p. 151 ranges as quoted in railtoolkit/TrainRuns.jl data"
mass: 129.6 t                 # source: en.wikipedia 'British Rail Class 66', loco weight 129.6 t (later revisions: 127 t original spec., 129.6 t UIC II / EU Stage IIIA)
axles: 6                      # source: en.wikipedia 'British Rail Class 66', UIC Co'Co'
driven_axles: 6               # source: en.wikipedia 'British Rail Class 66', UIC Co'Co', 6 traction motors
length: 21.4 m                # source: en.wikipedia 'British Rail Class 66', length 21.4 m (later revisions 21.39 m)
max_speed: 121 km/h           # source: en.wikipedia 'British Rail Class 66', 75 mph (121 km/h); subclass 66/6 only 105 km/h
rotating_mass_factor: 1.09    # source: Hansen/Pachl 2014 p. 71 for traction units, as quoted in railtoolkit freight_train.yaml (for DB V 90); a locomotive carries no load, so the same on the tare
resistance:
  form: wende
  a_driven: 2.5 permille      # assumed: within Wende 2003 p. 151 range for four-axle diesel locomotives (2.2 to 3.5 permille, as quoted in railtoolkit data); no figure for six-axle units found
  a_carrying: 0 permille      # source: no carrying axles (Co'Co')
  c_per_100kmh2: 3.9 permille # assumed: 5000 N at 100 km/h relative air speed (lower end of Wende 2003 p. 151 "4-achsig, eckige Kopfform" 5000 to 6000 N, as quoted in railtoolkit data) on 129.6 t: 5000 / (129.6 t x 9.81 m/s2)
  headwind: 15 km/h           # source: headwind allowance of the Wende-form traction-unit formula as used by railtoolkit (railtoolkit model as src/import.c's header states it)
traction:
  power: 1850 kW              # source: en.wikipedia 'British Rail Class 66', power at rails 1850 kW (consistent with 260 kN continuous at 25.6 km/h = 1849 kW; older revisions state 2240 kW)
  starting_effort: 409 kN     # source: en.wikipedia 'British Rail Class 66', starting tractive effort 409 kN
  efficiency: 0.30            # assumed: fuel-to-wheel; 1850 kW at rail / 2460 kW engine (en.wikipedia) = 0.75 for the transmission, engine efficiency about 0.40 assumed
  energy: diesel              # source: en.wikipedia 'British Rail Class 66', diesel-electric
adhesion: curtius-kniffler    # assumed: project default for dry rail; no source gives an adhesion law for this locomotive
braking:
  deceleration: 0.225 m/s2    # assumed: timetable service deceleration for freight trains, the value TrainRuns.jl uses when none is given (railtoolkit model as src/import.c's header states it)
