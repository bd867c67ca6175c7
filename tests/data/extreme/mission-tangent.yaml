# The cheapest campaign line (as tests/data/missions/tiny.yaml: the metro on 50 m of tangent track),
# base of the extreme-input missions whose point is not the curve: tiny step thresholds, a flange
# worn past the limit, a very worn measured wheel.
name: extreme-tangent
vehicle: ../../../missions/vehicles/metro.yaml
wheel_profile: s1002
rail_profile: 60e1
line:
  classes:
    - {name: tangent, share: 1.0, speed_kmh: 40, tangent_m: 10, curve_m: 40}
distance_km: 1
wear: {law: usfd, wheel_step_mm: 0.5, rail_step_mm: 0.5}
dynamics: {output_interval_m: 1.0}
