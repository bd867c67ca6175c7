# Gap benchmark case (bench/gap.sh; not used while developing the diagnosis): the metro tractive
# segment of PHYSICS.md §10 at 30 km/h through an R = 150 m curve with 40 mm cant on rigid track,
# 180 m (tangent 20, transitions 25, curve 90, tangent 20), output every 1 m. Keys: missions/cases/metro-r100.yaml.
name: bench-metro-r150
vehicle: ../../missions/vehicles/metro.yaml
track:
  include: ../../missions/tracks/base-60e1.yaml
  name: bench-r150
  sections:
    - {type: tangent, length_m: 20}
    - {type: transition, length_m: 25}
    - {type: curve, length_m: 90, radius_m: 150, cant_mm: 40}
    - {type: transition, length_m: 25}
    - {type: tangent, length_m: 20}
speed_kmh: 30
output:
  interval_m: 1.0
contact:
  creep_model: polach
seed: 11
