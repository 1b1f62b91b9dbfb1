# Test unit for the energy accounting in closed form (tests/unit/test_energy.c,
# tests/golden/energy_*): constant effort 150 kN up to P/F = 2 MW / 150 kN =
# 13.33 m/s, then constant power 2 MW at the wheel, against a constant
# resistance of 2000 N (Davis a only), no adhesion limit; traction efficiency
# 0.85, auxiliaries 100 kW, regenerative braking limited to 40 kN and 1 MW
# (the power binds above 1 MW / 40 kN = 25 m/s), 80 % of it returned.
id: energy_emu
name: Energy test unit (electric)
kind: multiple_unit
mass: 100 t
axles: 4
driven_axles: 4
length: 20 m
max_speed: 160 km/h
rotating_mass_factor: 1.05
resistance: {form: davis, a: 2000 N, b: 0 N s/m, c: 0 N/(m/s)^2}
starting_resistance: 0 permille
traction:
  power: 2 MW
  starting_effort: 150 kN
  tractive_effort: [[0 km/h, 150 kN], [160 km/h, 150 kN]]
  efficiency: 0.85
  energy: electric
adhesion: none
auxiliary_power: 100 kW
braking: {deceleration: 0.5 m/s2}
regenerative_braking: {force: 40 kN, power: 1 MW, efficiency: 0.8}
