name: back
train: db_425
route: ../../../routes/demo.yaml
stops:
  - {name: Delta, depart: "08:00:00"}
  - {name: Bravo, arrive: "08:20:00"}
