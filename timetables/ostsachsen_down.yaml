# Built by `trainsim timetable build` from the technical minimum
# running time of db_425 over
#   Ostsachsen DG-DN with ten stops (placed for examples),
#   run the other way.
# Each section: its minimum + 5 % (UIC 451-1), the arrival rounded
# up to 30 s, the departure after the route's dwell rounded up; a stop passed at
# its share of the section's time, rounded up.  Feasible by
# construction: `trainsim timetable` checks it.
name: "km 101.8 - km 0.0"
train: "db_425"
route: "../routes/ostsachsen_stations.yaml"
direction: reverse
supplement: "5 %"
stops:
  - {name: "km 101.8", depart: "08:30:00"}
  - {name: "km 92.5", pass: "08:35:00"}
  - {name: "km 80.1", arrive: "08:41:00", depart: "08:41:30"}  # minimum 620.9 s, scheduled 660 s
  - {name: "km 67.2", pass: "08:48:00"}
  - {name: "km 60.0", pass: "08:51:30"}
  - {name: "km 50.3", arrive: "08:56:00", depart: "08:56:30"}  # minimum 822.4 s, scheduled 870 s
  - {name: "km 37.4", pass: "09:02:30"}
  - {name: "km 21.5", arrive: "09:09:30", depart: "09:10:00"}  # minimum 739.6 s, scheduled 780 s
  - {name: "km 11.4", pass: "09:15:00"}
  - {name: "km 0.0", arrive: "09:23:00"}  # minimum 738.0 s, scheduled 780 s
