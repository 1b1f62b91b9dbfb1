# Test vehicle for the closed form of acceleration at constant power without
# resistance (t1 = m v1/F, s1 = m v1^2/(2F), t2 = m (V^2 - v1^2)/(2P), s2 = m (V^3 - v1^3)/(3P);
# tests/unit/test_sim.c, closed_form_power): 500 kN up to P/F = 4 m/s, then 2 MW.
id: const_power
name: Constant-power test locomotive
kind: locomotive
mass: 100 t
axles: 4
driven_axles: 4
length: 20 m
max_speed: 300 km/h
rotating_mass_factor: 1.0
resistance: {form: davis, a: 0 N}
traction: {starting_effort: 500 kN, power: 2 MW, energy: electric}
adhesion: none
braking: {deceleration: 0.8 m/s2}
