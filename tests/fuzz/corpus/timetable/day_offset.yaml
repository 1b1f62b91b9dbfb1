# the day offset goes back: a departure at 00:05:00+1 (24:05), then an
# arrival at 00:30:00 without it (half past midnight of the first day)
name: Day offset backwards
train: db_425
route: ../../../routes/demo.yaml
stops:
  - {name: Alpha, depart: "23:40:00"}
  - {name: Bravo, arrive: "23:55:00+0", depart: "00:05:00+1"}
  - {name: Charlie, arrive: "00:30:00"}
  - {name: Delta, arrive: "00:45:00+1"}
