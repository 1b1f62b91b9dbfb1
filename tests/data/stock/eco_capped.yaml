# Test unit for energy-efficient driving under the braking-force model
# (tests/unit/test_eco_ref.c, braking_force): a 0.5 m/s2 service
# deceleration capped by 60 kN of braking force, as brake_capped.yaml, with
# 150 kN of effort up to 2 MW at the wheel (no adhesion limit), W = 2000 N +
# 4 N/(m/s)^2 v^2, traction efficiency 0.85, 20 kW of auxiliaries, and
# regenerative braking of 30 kN and 1 MW with 80 % returned.  On -25 permille
# at 80 km/h holding the speed takes 22.5 kN of braking, all of it
# regenerated; braking to a stop there, 60 kN less 22.5 kN net.
id: eco_capped
name: Eco-driving test unit (braking force)
kind: multiple_unit
mass: 100 t
axles: 4
driven_axles: 4
length: 20 m
max_speed: 160 km/h
rotating_mass_factor: 1.05
resistance: {form: davis, a: 2000 N, c: 4 N/(m/s)^2}
traction:
  power: 2 MW
  starting_effort: 150 kN
  tractive_effort:
    - [0 km/h, 150 kN]
    - [160 km/h, 150 kN]
  efficiency: 0.85
  energy: electric
adhesion: none
auxiliary_power: 20 kW
braking: {deceleration: 0.5 m/s2, force: 60 kN}
regenerative_braking: {force: 30 kN, power: 1 MW, efficiency: 0.8}
