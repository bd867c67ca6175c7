# Extreme input (issue 8): a campaign whose wheels are all past the qR limit from the start
# (s1002_flange_worn.csv, qR 5.7 mm < 6.5): the reprofiling interval is 0 km, on the first wheel.
include: mission-tangent.yaml
name: extreme-flange-worn
wheel_profile: s1002_flange_worn.csv
