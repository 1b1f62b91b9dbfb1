# Bravo (14.6 km) passed 6 min after leaving Alpha: 146 km/h on average,
# more than the demo line's limits allow a DB 425 from a standing start
name: Passing too early
train: db_425
route: ../../../routes/demo.yaml
stops:
  - {name: Alpha, depart: "08:00:00"}
  - {name: Bravo, pass: "08:06:00"}
  - {name: Delta, arrive: "08:40:00"}
