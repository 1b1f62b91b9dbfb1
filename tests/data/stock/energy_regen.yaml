# Test unit for the electric share of braking in closed form
# (tests/unit/test_energy.c): energy_emu with a quadratic resistance,
# W = 2000 N + 20 N s2/m2 v^2, and regenerative braking limited to 40 kN and
# 0.9 MW: braking from 40 m/s at 0.5 m/s2, the braking force asked,
# m_eff b - W = 50.5 kN - 20 v^2, is the electric share at first, then the
# power limit binds, then the force limit.
id: energy_regen
name: Energy test unit (electric, quadratic resistance)
kind: multiple_unit
mass: 100 t
axles: 4
driven_axles: 4
length: 20 m
max_speed: 160 km/h
rotating_mass_factor: 1.05
resistance: {form: davis, a: 2000 N, b: 0 N s/m, c: 20 N/(m/s)^2}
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
regenerative_braking: {force: 40 kN, power: 0.9 MW, efficiency: 0.8}
