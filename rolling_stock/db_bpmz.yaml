# DB Bpmz (Bpmz 291 and later series): air-conditioned UIC-Z
# second-class open coach for IC/EC services, 26.4 m, 200 km/h.
#
# Vehicle figures: de.wikipedia "Bpmz-Wagen der Deutschen Bundesbahn".
# Resistance: Sauthoff's formula for coach trains (without locomotive),
#   w = 1.9 + k v + 0.0048 (n + 2.7) f (v + dv)^2 / m   [permille; v km/h, m t],
# with k = 0.0024 for four-axle coaches and f = 1.45 m2 (equivalent
# cross-section), both named in de.wikipedia "Sauthoff-Formel", and a
# headwind allowance dv = 15 km/h. Caveat: the article's formula itself is
# an image that could not be read here; the constants 1.9 and
# 0.0048 (n + 2.7) and dv = 15 km/h are the standard Sauthoff coefficients
# as found in a public implementation of the formula (which uses
# k = 0.0025); check them against Wende 2003 if a copy is at hand.
# The aerodynamic term depends on the number of coaches n; it is evaluated
# here for a rake of n = 10 empty coaches of 42 t:
#   c_per_100kmh2 = 0.0048 x (10 + 2.7) x 1.45 x 100^2 / (10 x 42) = 2.10 permille.
# For another rake of n such coaches: c = 1.657 (n + 2.7) / n permille
# (n = 5: 2.55, n = 15: 1.96 permille).
id: db_bpmz
name: DB Bpmz UIC-Z open coach, 2nd class
kind: coach
source: "de.wikipedia 'Bpmz-Wagen der Deutschen Bundesbahn'; Sauthoff formula per de.wikipedia 'Sauthoff-Formel'"
mass: 42 t                    # source: de.wikipedia 'Bpmz-Wagen der Deutschen Bundesbahn', Leermasse 42 t
axles: 4                      # source: fr.wikipedia 'Voiture Bpmz de la Deutsche Bahn', two Minden-Deutz MD 52 bogies
length: 26.4 m                # source: de.wikipedia 'Bpmz-Wagen der Deutschen Bundesbahn', Länge über Puffer 26 400 mm
max_speed: 200 km/h           # source: de.wikipedia 'Bpmz-Wagen der Deutschen Bundesbahn', Höchstgeschwindigkeit 200 km/h
rotating_mass_factor: 1.06    # source: Hansen/Pachl 2014 p. 71 as quoted for passenger coaches in railtoolkit/TrainRuns.jl test/data/trains/longdistance.yaml (also the TrainRuns.jl default for cars); run empty (no load), so the same on the tare
resistance:
  form: sauthoff
  a: 1.9 permille             # source: Sauthoff formula for coach trains, constant term 1.9 (see caveat at top)
  b_per_100kmh: 0.24 permille # source: de.wikipedia 'Sauthoff-Formel', running-resistance coefficient 0.0024 per km/h for four-axle coaches
  c_per_100kmh2: 2.10 permille # source: Sauthoff formula, 0.0048 (n + 2.7) f (v + dv)^2 / m with f = 1.45 m2 (de.wikipedia 'Sauthoff-Formel'), evaluated for n = 10 coaches of 42 t (see top and caveat)
  headwind: 15 km/h           # source: headwind allowance dv = 15 km/h of the passenger-coach formula as used by railtoolkit (railtoolkit model as src/import.c's header states it)
