# Extreme input (issue 8): the smallest wear-step thresholds a mission accepts (1e-4 mm of peak depth):
# some 100 steps per km even on tangent track. max_steps bounds the run; the campaign says on stderr
# and in summary.json (stopped_by: max_steps) that it stopped there, before the distance.
include: mission-tangent.yaml
name: extreme-step-1e-4mm
wear: {law: usfd, wheel_step_mm: 1.0e-4, rail_step_mm: 1.0e-4}
max_steps: 3
