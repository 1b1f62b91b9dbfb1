# Test vehicle for the closed form of acceleration under constant effort
# against Davis resistance (the time and distance to V in closed form from the
# roots of C v^2 + B v + A - F = 0: tests/unit/test_sim.c, closed_form_effort):
# a constant 200 kN at every speed
# (no power or adhesion limit) against W = 2000 N + 40 N s/m v + 8 N s2/m2 v^2.
id: const_effort
name: Constant-effort test locomotive
kind: locomotive
mass: 100 t
axles: 4
driven_axles: 4
length: 20 m
max_speed: 300 km/h
rotating_mass_factor: 1.05
resistance: {form: davis, a: 2000 N, b: 40 N s/m, c: 8 N/(m/s)^2}
traction: {starting_effort: 200 kN, tractive_effort: [[0 km/h, 200 kN], [300 km/h, 200 kN]], energy: electric}
adhesion: none
braking: {deceleration: 0.5 m/s2}
