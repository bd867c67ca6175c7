#!/usr/bin/env bash
# Writes OUT_YAML: MISSION with the campaign's absolute tolerance set to ATOL_MM (and, if given, the
# name NAME), for the tolerance benchmark and the ensembles. RAILWEAR_NORMAL_LAW=strips sets the
# normal contact law as well (docs/theory.md §8.2). Includes merge mappings key by key, so the
# mission's other dynamics keys stay; the shipped ones are written again all the same
# (missions/missions/mountain-line.yaml: creep_model polach, output_interval_m 0.5).
#
#   bash tools/mission-atol.sh MISSION ATOL_MM OUT_YAML [NAME]
set -euo pipefail
{
    printf 'include: %s\n' "$1"
    [ -n "${4:-}" ] && printf 'name: %s\n' "$4"
    printf 'dynamics:\n  creep_model: polach\n  output_interval_m: 0.5\n  atol_mm: %s\n' "$2"
    if [ -n "${RAILWEAR_NORMAL_LAW:-}" ]; then printf '  normal_law: %s\n' "$RAILWEAR_NORMAL_LAW"; fi
} >"$3"
