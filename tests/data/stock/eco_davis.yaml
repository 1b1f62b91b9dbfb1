# Test unit for energy-efficient driving in closed form (tests/unit/
# test_eco_ref.c, closed_form): a constant 100 kN at every speed (no power or
# adhesion limit) against W = 2000 N + 5 N/(m/s)^2 v^2, no rotating masses
# (m_eff = 100 t), all of the effort's work counted (efficiency 1), no
# auxiliaries and no regeneration, braking at 0.5 m/s2.  On level track the
# least energy for a given time is full effort to V, holding V, coasting to
# U and braking, with lambda = 2 C V^3 and 1/U = 1/V + W(V)/lambda.
id: eco_davis
name: Eco-driving test unit (closed form)
kind: multiple_unit
mass: 100 t
axles: 4
driven_axles: 4
length: 20 m
max_speed: 300 km/h
rotating_mass_factor: 1.0
resistance: {form: davis, a: 2000 N, c: 5 N/(m/s)^2}
traction:
  starting_effort: 100 kN
  tractive_effort:
    - [0 km/h, 100 kN]
    - [300 km/h, 100 kN]
  efficiency: 1
  energy: electric
adhesion: none
braking: {deceleration: 0.5 m/s2}
