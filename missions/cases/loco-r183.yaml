# Bo-Bo locomotive on the tight R = 183 m curve (135 mm cant) at 60 km/h with 75 kN traction on
# RIGID track: the baseline model of the sim-to-real gap study (docs/gap.md). The same run with the
# flexible track switched on is missions/cases/loco-r183-flex.yaml. Keys: see metro-r100.yaml.
name: loco-r183
vehicle: ../vehicles/loco-bobo.yaml
track: ../tracks/tight-r183.yaml
speed_kmh: 60
traction:
  mode: constant
  tractive_force_kN: 75     # [S] whole locomotive, shared by the 4 driven wheelsets
output:
  interval_m: 0.5
contact:
  creep_model: polach
solver:
  jacobian: sparse          # sparse LU (KLU): the gap diagnosis runs this case ~85 times; on this
                            # locomotive case a run is ~1.7x cheaper than with band (docs/performance.md)
seed: 1
