# regional_reverse.yaml with a typo in its direction (golden case timetable_direction_typo)
name: Regional service Delta - Alpha (DB 425)
train: db_425
route: ../../../routes/demo.yaml
direction: revers
stops:
  - {name: Delta, depart: "09:00:00"}
  - {name: Charlie, arrive: "09:08:00", dwell: 45 s}
  - {name: Bravo, arrive: "09:17:00", depart: "09:18:00"}
  - {name: Alpha, arrive: "09:26:30"}
