# Gap benchmark case for creep saturation (bench/gap.sh; not used while developing the diagnosis): the
# Bo-Bo locomotive holding a freight train down the grade at 90 km/h with 170 kN electric braking force
# (21 % of the adhesion weight: 57 % of mu = 0.36) through a left-hand R = 500 m curve with 120 mm cant
# on rigid track, 230 m (tangent 20, transitions 45, curve 100, tangent 20), output every 1 m.
name: bench-loco-r500-brake
vehicle: ../../missions/vehicles/loco-bobo.yaml
track:
  include: ../../missions/tracks/base-60e1.yaml
  name: bench-r500-brake
  sections:
    - {type: tangent, length_m: 20}
    - {type: transition, length_m: 45}
    - {type: curve, length_m: 100, radius_m: 500, direction: left, cant_mm: 120}
    - {type: transition, length_m: 45}
    - {type: tangent, length_m: 20}
speed_kmh: 90
traction:
  mode: constant
  tractive_force_kN: -170
output:
  interval_m: 1.0
contact:
  creep_model: polach
seed: 22
