# R = 50 m curve, the smallest radius a mission accepts (tram/metro depot tracks): tangent 30 m,
# transition 15 m, curve 80 m, transition 15 m, tangent 30 m; 60E1 1:40, no cant, no gauge widening.
include: ../../../missions/tracks/base-60e1.yaml
name: extreme-r50
sections:
  - {type: tangent, length_m: 30}
  - {type: transition, length_m: 15}
  - {type: curve, length_m: 80, radius_m: 50, direction: right, cant_mm: 0}
  - {type: transition, length_m: 15}
  - {type: tangent, length_m: 30}
