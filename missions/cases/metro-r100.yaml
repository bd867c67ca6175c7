# Metro on the R = 100 m curve at 20 km/h (PHYSICS.md §11); conventional wheelsets.
# Expected: the leading outer (left) wheel runs in flange contact in the curve.
#
# Case file keys (units in the key names; read by pipeline/input_case.c):
#   include          other case file(s) merged first (relative path); keys here override
#   name             text (default: the file name)
#   vehicle          vehicle file (relative path) or a mapping, e.g. {include: ../vehicles/metro.yaml,
#                    wheelset: {type: differential}} to override some vehicle keys
#   track            track file (relative path) or a mapping (same rule)
#   speed_kmh        vehicle speed, > 0 (initial speed when speed_mode is free)
#   speed_mode       constant (default) | free (speed from creep forces, traction and resistance)
#   start_m, end_m   carbody centre positions along the track at start and stop (default: the vehicle
#                    fully on the track, 1 m from each end); or distance_m instead of end_m
#   duration_s       stop after this simulated time as well (optional)
#   output           interval_s or interval_m (default 0.1 m), samples / patches (true/false)
#   solver           rtol (1e-4), atol_mm (1e-3), h_max_s, max_order (1..5, default 2), jacobian (band | dense | sparse),
#                    max_steps (per output interval), newton_conv_coef (0.001..1, default 0.1)
#   contact          creep_model (polach | fastsim | linear), fastsim_grid [nx, ny], E_MPa, nu, G_MPa,
#                    flange_angle_deg (contact angle above which a patch counts as flange contact),
#                    table_y_max_mm, table_step_mm, table_gap_max_mm, damping_s, normal_law (zones | strips)
#   friction         {mu, mu_flange}: overrides the track's defaults
#   flexible_track   flexible-track block (keys as `flexible` in a track file); present = enabled
#                    unless it says enabled: false
#   traction         as in a vehicle file (mode, driven, torque_Nm | tractive_force_kN, ...)
#   seed             integer: irregularity seed (the inclination process uses seed + 1)
#   initial          ws_y_mm [4], ws_yaw_rad [4], body_y_mm: offsets from the static position
#   gravity_mps2     9.81
# Command line: railwear sim CASE.yaml --out DIR [--json] [--start M] [--distance M]
# (--start/--distance shorten a run, e.g. in tests).
name: metro-r100
vehicle: ../vehicles/metro.yaml
track: ../tracks/metro-r100.yaml
speed_kmh: 20
output:
  interval_m: 0.5
contact:
  creep_model: polach
solver:
  rtol: 1.0e-4
  atol_mm: 1.0e-3
seed: 1
