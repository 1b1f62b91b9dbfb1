# The regional service of timetables/regional_demo.yaml on its way back,
# Delta - Alpha over the demo line run the other way (direction: reverse);
# invented times, each section a little over the db_425's minimum on the
# way back (454.4 s, 483.0 s, 459.6 s by `trainsim run --reverse`).
name: Regional service Delta - Alpha (DB 425)
train: db_425
route: ../../../routes/demo.yaml
direction: reverse
stops:
  - {name: Delta, depart: "09:00:00"}
  - {name: Charlie, arrive: "09:08:00", dwell: 45 s}
  - {name: Bravo, arrive: "09:17:00", depart: "09:18:00"}
  - {name: Alpha, arrive: "09:26:30"}
