# Extreme input (issue 8): the metro on the R = 50 m curve at 25 km/h, no cant (cant deficiency
# 0.96 m/s^2). The leading outer wheel is in tread + flange (two-point) contact in the curve body.
name: extreme-r50
vehicle: ../../../missions/vehicles/metro.yaml
track: track-r50.yaml
speed_kmh: 25
output: {interval_m: 0.5}
contact: {creep_model: polach}
seed: 1
