# Extreme input (issue 8): friction mu = 0.05 on tread and flange (wet leaves / oil) on R 100 m.
include: ../../../missions/cases/metro-r100.yaml
name: extreme-mu-0.05
friction: {mu: 0.05, mu_flange: 0.05}
