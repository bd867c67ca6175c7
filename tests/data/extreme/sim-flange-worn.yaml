# Extreme input (issue 8): every wheel with a flange worn past the UIC 510-2 limit (qR 5.7 mm < 6.5,
# flange angle 88 deg; s1002_flange_worn.csv, made by make_worn_flange.py) on the R 100 m curve.
include: ../../../missions/cases/metro-r100.yaml
name: extreme-flange-worn
vehicle:
  include: ../../../missions/vehicles/metro.yaml
  wheelset: {profile: s1002_flange_worn.csv}
