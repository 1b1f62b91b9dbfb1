# Test locomotive for the energy accounting in closed form
# (tests/unit/test_energy.c, tests/golden/energy_*): a constant 120 kN at
# every speed (no power or adhesion limit) against W = 1500 N + 6 N s2/m2 v^2;
# diesel, traction efficiency 0.35, auxiliaries 30 kW, no regenerative
# braking (all braking is friction).
id: energy_diesel
name: Energy test locomotive (diesel)
kind: locomotive
mass: 80 t
axles: 4
driven_axles: 4
length: 20 m
max_speed: 160 km/h
rotating_mass_factor: 1.1
resistance: {form: davis, a: 1500 N, b: 0 N s/m, c: 6 N/(m/s)^2}
starting_resistance: 0 permille
traction:
  starting_effort: 120 kN
  tractive_effort: [[0 km/h, 120 kN], [160 km/h, 120 kN]]
  efficiency: 0.35
  energy: diesel
adhesion: none
auxiliary_power: 30 kW
braking: {deceleration: 0.4 m/s2}
