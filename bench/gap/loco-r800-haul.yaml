# Gap benchmark case for creep saturation (bench/gap.sh; not used while developing the diagnosis): the
# Bo-Bo locomotive at 110 km/h with 150 kN tractive force (4.6 MW, 18 % of the adhesion weight: 51 %
# of mu = 0.36) through an R = 800 m curve with 100 mm cant on rigid track, 270 m (tangent 20,
# transitions 60, curve 110, tangent 20), output every 1 m.
name: bench-loco-r800-haul
vehicle: ../../missions/vehicles/loco-bobo.yaml
track:
  include: ../../missions/tracks/base-60e1.yaml
  name: bench-r800-haul
  sections:
    - {type: tangent, length_m: 20}
    - {type: transition, length_m: 60}
    - {type: curve, length_m: 110, radius_m: 800, cant_mm: 100}
    - {type: transition, length_m: 60}
    - {type: tangent, length_m: 20}
speed_kmh: 110
traction:
  mode: constant
  tractive_force_kN: 150
output:
  interval_m: 1.0
contact:
  creep_model: polach
seed: 23
