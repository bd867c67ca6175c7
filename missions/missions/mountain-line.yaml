# Wheel-wear campaign on a mountain line (PHYSICS.md §11): about 96 km, 61 % of its curves with
# R < 450 m, S1002 wheels on UIC60 (60E1) rails inclined 1:20, 80-95 km/h, outward and return
# journeys (every curve class is run as a right-hand and a left-hand curve), to 5 000 km.
#
# The exact curve list of that line is not public. This radius distribution honours the two stated
# facts and is otherwise an assumption [U]: curves take 55 % of the line length; of the curved length
# 61 % (0.3355 of the line) has R < 450 m, split into R 300 m (0.12) and R 400 m (0.2155); the other
# 39 % (0.2145 of the line) is R 550 m (0.13) and R 900 m (0.0845). Cant and speed per class are
# typical for such a line [U]; the cant deficiency is 60-110 mm.
#
# Mission keys (units in the key names; read by pipeline/input_mission.c; docs/user-guide.md):
#   name              text
#   vehicle           vehicle file (relative path) or a mapping {include: FILE, <overrides>}
#   wheel_profile     initial profile of every wheel (built-in name or file); default: the vehicle's
#   rail_profile      initial (upright) rail head of every curve class (built-in name or file)
#   rail_inclination  1/20, 1/40, inf or a ratio; gauge_mm (1435); friction {mu, mu_flange}
#   line              length_km (informational) and classes: a list of curve classes with
#                     name, share (of the line length; shares sum to 1), radius_m or radius_range_m
#                     [lo, hi] (omit both for tangent track), cant_mm, speed_kmh or speed_range_kmh
#                     [lo, hi], gauge_widening_mm or gauge_widening_rule (china | russia |
#                     germany1963 | fixed), friction {mu, mu_flange}, transition_m (40), curve_m (150),
#                     tangent_m (30), traction_share + traction_torque_Nm (per wheelset, + driving,
#                     - braking), directions (2: right- and left-hand curves; 1: right-hand only)
#   route             instead of line: {track: FILE, return_journey: true}; route_speed_kmh
#   distance_km       mission distance (5000); stop_at_limit: stop at the first reprofiling limit
#   max_steps         safety limit on the number of wear steps (10000)
#   wear              law (archard | usfd), wheel_step_mm / rail_step_mm (peak depth per step, 0.1),
#                     smoothing_mm (Gaussian sigma, 1.0), freeze_wheels, freeze_rails
#   traffic           mgt_per_1000km: MGT the line's rails carry while the vehicle runs 1000 km
#   limits            Sh_max_mm (36), Sd_min_mm (22), qR_min_mm (6.5) [UIC 510-2, 840 < D < 1000]
#   dynamics          creep_model (polach | fastsim | linear), rtol (1e-6), atol_mm (1e-3), output_interval_m,
#                     jacobian, newton_conv_coef (0.1), normal_law (zones | strips)
name: mountain-line
vehicle: ../vehicles/coach.yaml
wheel_profile: s1002
rail_profile: 60e1
rail_inclination: 1/20
gauge_mm: 1435
friction: {mu: 0.36, mu_flange: 0.36}
line:
  length_km: 96
  classes:
    # simulated section per class: tangent 10 m, transition, curve 60 m (the 23 m coach fully in the
    # curve body for about 37 m), transition, tangent 10 m; the tangent class runs 80 m
    - {name: tangent, share: 0.45,   speed_kmh: 95, tangent_m: 10, curve_m: 60}
    - {name: R300,    share: 0.12,   radius_m: 300, cant_mm: 150, speed_kmh: 80, transition_m: 40, curve_m: 60, tangent_m: 10}
    - {name: R400,    share: 0.2155, radius_m: 400, cant_mm: 130, speed_kmh: 85, transition_m: 35, curve_m: 60, tangent_m: 10}
    - {name: R550,    share: 0.13,   radius_m: 550, cant_mm: 110, speed_kmh: 90, transition_m: 30, curve_m: 60, tangent_m: 10}
    - {name: R900,    share: 0.0845, radius_m: 900, cant_mm: 80,  speed_kmh: 95, transition_m: 25, curve_m: 60, tangent_m: 10}
distance_km: 5000
wear:
  # USFD T-gamma/A (Sheffield, R8T wheel on UIC60 900A). Archard with the PHYSICS.md §7 wear map puts
  # every flange contact (peak pressure 3-4 GPa > 0.8 H) in its seizure region, k = 350e-4, and wears
  # the flange ~100x faster than USFD: docs/theory-wear.md. Set law: archard to compare.
  law: usfd
  wheel_step_mm: 0.3        # peak depth per step (the threshold-halving check is in tests/test_wear_loop.c)
  rail_step_mm: 0.3
  smoothing_mm: 1.0
  freeze_rails: true        # wheel campaign: the rails keep their new profile
limits: {Sh_max_mm: 36, Sd_min_mm: 22, qR_min_mm: 6.5}
dynamics:
  creep_model: polach
  output_interval_m: 0.5
