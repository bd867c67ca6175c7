# Gap benchmark case (bench/gap.sh; not used while developing the diagnosis): the passenger coach at
# 85 km/h through a left-hand R = 400 m curve with 130 mm cant (the mountain line's R400 class) on
# rigid track, 210 m (tangent 20, transitions 35, curve 100, tangent 20), output every 1 m.
name: bench-coach-r400
vehicle: ../../missions/vehicles/coach.yaml
track:
  include: ../../missions/tracks/base-60e1.yaml
  name: bench-r400-left
  sections:
    - {type: tangent, length_m: 20}
    - {type: transition, length_m: 35}
    - {type: curve, length_m: 100, radius_m: 400, direction: left, cant_mm: 130}
    - {type: transition, length_m: 35}
    - {type: tangent, length_m: 20}
speed_kmh: 85
output:
  interval_m: 1.0
contact:
  creep_model: polach
seed: 12
