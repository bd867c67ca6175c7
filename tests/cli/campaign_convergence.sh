#!/usr/bin/env bash
# Issue 5 acceptance on a shipped case: the demo campaign (missions/missions/mountain-line.yaml: the
# coach, nine dynamics cases per step, USFD) run to 800 km, past the running-in of the new profiles,
# with the wear-step threshold 0.3 mm and halved twice (0.15, 0.075 mm). Checks:
#   - no step's peak depth exceeds its threshold (history.csv depth columns);
#   - Sh, Sd and qR of every wheel after 800 km differ between the thresholds by less than 2 % of
#     their values (the issue's criterion);
#   - convergence of the wear itself, over the wheels that wore more than 0.05 mm: the change from
#     new (Sd, qR) of the two finer runs differs by at most 10 % of that change summed over those
#     wheels (at most 25 % on any one), and the shipped threshold's (0.3 mm) change differs from the
#     finest run's by at most 10 % of that change summed (the step the missions use is accurate).
#     With the zones' normal law single wheels scattered by 5-15 % of their wear between runs that
#     differ only in solver noise (docs/theory-wear.md); with the strip law (the missions' default
#     since 2026-12-24) the thresholds' results scatter by about 3 % per wheel with no trend (a 4th
#     run at 0.0375 mm: docs/performance.md, "The strip law"), so the differences no longer fall
#     with each halving and the check is on the coarse-to-fine sum instead.
# Too slow under the sanitizers (about 40 dynamics steps); the normal stage runs it.
set -u
if grep -q __asan_init "$RAILWEAR" 2>/dev/null; then
    echo "SKIP: the sanitizer build is too slow for three campaigns (runs in the normal stage)"; exit 0
fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mission="$RW_SOURCE_DIR/missions/missions/mountain-line.yaml"
for t in 0.3 0.15 0.075; do
    cat > "$tmp/m$t.yaml" <<EOF
include: $mission
name: convergence-$t
wear: {law: usfd, wheel_step_mm: $t, rail_step_mm: $t, smoothing_mm: 1.0, freeze_rails: true}
EOF
    "$RAILWEAR" campaign "$tmp/m$t.yaml" --out "$tmp/o$t" --distance 800 --threads 2 > "$tmp/log$t" 2>&1 \
        || { echo "FAIL: campaign at $t mm: $(tail -5 "$tmp/log$t")"; exit 1; }
done
python3 - "$tmp" <<'PY'
import csv, sys
d = sys.argv[1]
thr = ['0.3', '0.15', '0.075']
runs = {t: list(csv.DictReader(open('%s/o%s/history.csv' % (d, t)))) for t in thr}
fail = 0
for t in thr:
    worst = max(float(r[k]) for r in runs[t][1:] for k in r if k.endswith('_depth_mm'))
    print('threshold %s mm: %d steps, largest step peak depth %.5f mm' % (t, len(runs[t]) - 1, worst))
    if worst > float(t) * (1 + 1e-6):
        print('FAIL: a step exceeded its threshold'); fail += 1
    if abs(float(runs[t][-1]['distance_km']) - 800) > 1e-6:
        print('FAIL: run at %s mm stopped at %s km' % (t, runs[t][-1]['distance_km'])); fail += 1
first, last = runs['0.3'][0], {t: runs[t][-1] for t in thr}
worst_rel, worst_chg = 0.0, 0.0
coarse_sum, fine_sum, coarse_fine_sum, wear_sum = 0.0, 0.0, 0.0, 0.0
for k in first:
    if not k.endswith(('_Sh_mm', '_Sd_mm', '_qR_mm')):
        continue
    v = [float(last[t][k]) for t in thr]
    rel = max(abs(v[0] - v[2]), abs(v[1] - v[2])) / abs(v[2])
    worst_rel = max(worst_rel, rel)
    if rel >= 0.02:
        print('FAIL: %s differs by %.2f %% between thresholds: %s' % (k, 100 * rel, v)); fail += 1
    change = [x - float(first[k]) for x in v]
    if k.endswith('_Sh_mm') or abs(change[2]) <= 0.05:
        continue
    chg = abs(change[1] - change[2]) / abs(change[2])
    worst_chg = max(worst_chg, chg)
    print('  %s change from new %.4f / %.4f / %.4f mm' % (k, change[0], change[1], change[2]))
    if chg > 0.25:
        print('FAIL: %s change from new %.4f (0.15 mm) vs %.4f (0.075 mm): %.0f %%' % (k, change[1], change[2], 100 * chg)); fail += 1
    coarse_sum += abs(change[0] - change[1])
    fine_sum += abs(change[1] - change[2])
    coarse_fine_sum += abs(change[0] - change[2])
    wear_sum += abs(change[2])
print('largest difference: %.3f %% of the value; finer pair %.1f %% of the wear change' % (100 * worst_rel, 100 * worst_chg))
print('summed differences of the wear: coarse-to-middle %.4f mm, middle-to-fine %.4f mm' % (coarse_sum, fine_sum))
if not wear_sum > 0:
    print('FAIL: no wheel wore more than 0.05 mm'); sys.exit(1)
print('finer pair summed: %.1f %% of the summed wear (%.4f mm)' % (100 * fine_sum / wear_sum, wear_sum))
if not fine_sum <= 0.10 * wear_sum:
    print('FAIL: the finer pair differs by more than 10 % of the summed wear'); fail += 1
print('shipped threshold against the finest, summed: %.1f %% of the summed wear' % (100 * coarse_fine_sum / wear_sum))
if not coarse_fine_sum <= 0.10 * wear_sum:
    print('FAIL: the 0.3 mm threshold differs from the 0.075 mm one by more than 10 % of the summed wear'); fail += 1
sys.exit(1 if fail else 0)
PY
