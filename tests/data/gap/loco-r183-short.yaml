# Short version of missions/cases/loco-r183.yaml for the gap CLI test (tests/cli/gap.sh): the same
# locomotive, speed and traction on a 230 m stretch of the R = 183 m curve (tangent 20 m, transitions
# 40 m, curve 110 m, tangent 20 m) on rigid track, output every 1 m.
name: loco-r183-short
vehicle: ../../../missions/vehicles/loco-bobo.yaml
track:
  include: ../../../missions/tracks/tight-r183.yaml
  name: tight-r183-short
  sections:
    - {type: tangent, length_m: 20}
    - {type: transition, length_m: 40}
    - {type: curve, length_m: 110, radius_m: 183, cant_mm: 135}
    - {type: transition, length_m: 40}
    - {type: tangent, length_m: 20}
speed_kmh: 60
traction:
  mode: constant
  tractive_force_kN: 75
output:
  interval_m: 1.0
contact:
  creep_model: polach
seed: 1
