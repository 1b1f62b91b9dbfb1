# NSB El 18 electric locomotive (SLM/ABB Re 460 family), as in the seed
# chapter's worked example (section 7.3 and Assignment 1(c)).
id: el18
name: NSB El 18
kind: locomotive
source: "seed chapter 7.3 (mass, starting effort, effort at 140 km/h, resistance); Wikipedia 'NSB El 18' (axles, length, max speed)"
mass: 82.2 t                  # source: seed 7.3, M_loc = 82.2 t
axles: 4                      # source: Wikipedia 'NSB El 18' (Bo'Bo')
driven_axles: 4               # source: Wikipedia 'NSB El 18' (Bo'Bo': all axles driven)
length: 18.5 m                # source: Wikipedia 'NSB El 18' (18.5 m over buffers)
max_speed: 200 km/h           # source: Wikipedia 'NSB El 18' (design speed 200 km/h)
rotating_mass_factor: 1.09    # assumed: usual value for an electric locomotive (Hansen/Pachl 2014 p. 71 give 1.09 for traction units); no load, so the same on the tare
resistance:                   # source: seed 7.3, w = 2.2 + 3 (v/100)^2 permille, v in km/h
  form: specific
  a: 2.2 permille
  c_per_100kmh2: 3 permille
traction:
  starting_effort: 275 kN     # source: seed 7.3, starting tractive effort 275 kN
  power: 5.8333333 MW         # source: seed 7.3, 150 kN available at 140 km/h: 150 kN x 140/3.6 m/s (the published continuous rating is 5.4 MW; the seed's figure is kept so its worked example reproduces)
  efficiency: 0.85            # assumed: wheel to pantograph efficiency of a modern three-phase drive
  energy: electric
adhesion: curtius-kniffler    # source: seed 7.3.2, Curtius-Kniffler for dry rail
auxiliary_power: 50 kW        # assumed: locomotive auxiliaries (cooling, compressors)
braking:
  deceleration: 0.5 m/s2      # assumed: a usual service deceleration for timetabling passenger trains
regenerative_braking:
  force: 150 kN               # assumed: electric braking force of the same order as the effort at speed
  power: 5 MW                 # assumed
  efficiency: 0.8             # assumed: wheel to line
