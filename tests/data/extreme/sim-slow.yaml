# Extreme input (issue 8): speed near 0 — the metro at 0.5 km/h (0.14 m/s) on the R 100 m track.
# Output every 0.1 m (0.72 s): with the case's 0.5 m (3.6 s) one output interval needs more solver
# steps than solver.max_steps allows (CV_TOO_MUCH_WORK; the message says what to change).
include: ../../../missions/cases/metro-r100.yaml
name: extreme-slow
speed_kmh: 0.5
output: {interval_m: 0.1}
