# Extreme input (issue 8): the largest wear-step thresholds a mission accepts (5 mm of peak depth per
# step on wheels and rails) on the R 50 m mission. With --distance 1000 the first step is limited by
# the wheel threshold: 5 mm removed from the flange in one profile update; max_steps: 1 ends the run
# there (said on stderr and as stopped_by in summary.json).
include: mission-r50.yaml
name: extreme-step-5mm
wear: {law: usfd, wheel_step_mm: 5.0, rail_step_mm: 5.0}
max_steps: 1
