# Built by `trainsim timetable build` from the technical minimum
# running time of db_425 over
#   Ostsachsen DG-DN with ten stops (placed for examples).
# Each section: its minimum + 5 % (UIC 451-1), the arrival rounded
# up to 30 s, the departure after the route's dwell rounded up; a stop passed at
# its share of the section's time, rounded up.  Feasible by
# construction: `trainsim timetable` checks it.
name: "km 0.0 - km 101.8"
train: "db_425"
route: "../routes/ostsachsen_stations.yaml"
direction: forward
supplement: "5 %"
stops:
  - {name: "km 0.0", depart: "07:00:00"}
  - {name: "km 11.4", pass: "07:09:00"}
  - {name: "km 21.5", arrive: "07:13:30", depart: "07:14:00"}  # minimum 746.1 s, scheduled 810 s
  - {name: "km 37.4", pass: "07:21:30"}
  - {name: "km 50.3", arrive: "07:27:00", depart: "07:27:30"}  # minimum 738.6 s, scheduled 780 s
  - {name: "km 60.0", pass: "07:32:30"}
  - {name: "km 67.2", pass: "07:35:30"}
  - {name: "km 80.1", arrive: "07:42:00", depart: "07:42:30"}  # minimum 823.3 s, scheduled 870 s
  - {name: "km 92.5", pass: "07:49:00"}
  - {name: "km 101.8", arrive: "07:53:30"}  # minimum 620.3 s, scheduled 660 s
