# A small wheel-wear campaign for the wear-outcome gap diagnosis (tests/cli/gap_wear.sh, docs/gap.md):
# the coach of the mountain line on right-hand R 300 m curves only (one dynamics case per wear step,
# so that the ~50 campaigns of a diagnosis stay affordable in a test), large wear steps (2 mm peak depth) so that a
# campaign of a few steps wears the leading outer flanges by a millimetre, rails frozen (new 60E1 1:20).
name: gap-wear
vehicle: ../../../missions/vehicles/coach.yaml
wheel_profile: s1002
rail_profile: 60e1
rail_inclination: 1/20
friction: {mu: 0.36, mu_flange: 0.36}
line:
  classes:
    - {name: R300, share: 1.0, radius_m: 300, cant_mm: 150, speed_kmh: 80, transition_m: 20, curve_m: 30,
       tangent_m: 5, directions: 1}
distance_km: 600
wear:
  law: usfd
  wheel_step_mm: 2.0
  smoothing_mm: 1.0
  freeze_rails: true
limits: {Sh_max_mm: 36, Sd_min_mm: 22, qR_min_mm: 6.5}
dynamics:
  creep_model: polach
  output_interval_m: 0.5
