# Gap benchmark case for creep saturation (bench/gap.sh; not used while developing the diagnosis): the
# Bo-Bo locomotive hauling a freight train up the grade at 70 km/h with 190 kN tractive force (3.7 MW,
# 23 % of the adhesion weight: 64 % of mu = 0.36) through an R = 300 m curve with 100 mm cant on rigid
# track, 200 m (tangent 20, transitions 30, curve 100, tangent 20), output every 1 m.
name: bench-loco-r300-haul
vehicle: ../../missions/vehicles/loco-bobo.yaml
track:
  include: ../../missions/tracks/base-60e1.yaml
  name: bench-r300-haul
  sections:
    - {type: tangent, length_m: 20}
    - {type: transition, length_m: 30}
    - {type: curve, length_m: 100, radius_m: 300, cant_mm: 100}
    - {type: transition, length_m: 30}
    - {type: tangent, length_m: 20}
speed_kmh: 70
traction:
  mode: constant
  tractive_force_kN: 190
output:
  interval_m: 1.0
contact:
  creep_model: polach
seed: 21
