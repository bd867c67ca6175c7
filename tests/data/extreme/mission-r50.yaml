# Extreme input (issue 8): a campaign on R = 50 m curves only (the smallest radius a mission
# accepts), metro at 20 km/h, no cant, right-hand only; short sections so that a test can afford it.
name: extreme-r50
vehicle: ../../../missions/vehicles/metro.yaml
wheel_profile: s1002
rail_profile: 60e1
rail_inclination: 1/40
line:
  classes:
    - {name: R50, share: 1.0, radius_m: 50, cant_mm: 0, speed_kmh: 20, transition_m: 2, curve_m: 10,
       tangent_m: 5, directions: 1}
distance_km: 2
wear: {law: usfd, wheel_step_mm: 0.5, rail_step_mm: 0.5}
dynamics: {creep_model: polach, output_interval_m: 1.0}
