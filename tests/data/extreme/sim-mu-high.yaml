# Extreme input (issue 8): friction mu = 0.6 on tread and flange (dry, sanded) on R 100 m.
include: ../../../missions/cases/metro-r100.yaml
name: extreme-mu-0.6
friction: {mu: 0.6, mu_flange: 0.6}
