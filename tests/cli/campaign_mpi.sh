#!/usr/bin/env bash
# MPI layout (issue 6): mpirun -np 2 railwear-mpi, and -np 3 with 2 threads per rank, give the
# byte-identical history.csv of a single-process run. railwear-mpi is built whenever OpenMPI is installed (tools/setup-deps.sh does).
set -u
if [ -z "${RAILWEAR_MPI:-}" ] || [ ! -x "$RAILWEAR_MPI" ]; then
  echo "FAIL: railwear-mpi was not built (OpenMPI missing? run tools/setup-deps.sh)"; echo "0 passed, 1 failed"; exit 1
fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
M="$RW_SOURCE_DIR/tests/data/missions/short.yaml"
pass=0; fail=0
"$RAILWEAR" campaign "$M" --out "$tmp/one" --distance 2 > /dev/null || { echo "FAIL single run"; fail=$((fail+1)); }
# OpenMPI's own allocations at finalize are reported by LeakSanitizer (libmpi, not railwear): under an
# ASan build the MPI run does not check leaks; the single-process run above still does
mpi_env=()
if grep -q __asan_init "$RAILWEAR_MPI" 2>/dev/null; then mpi_env=(-x "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"); fi
mpirun "${mpi_env[@]}" --allow-run-as-root --oversubscribe -np 2 "$RAILWEAR_MPI" campaign "$M" --out "$tmp/two" --distance 2 > "$tmp/log" 2>&1 \
  || { echo "FAIL mpirun: $(cat "$tmp/log")"; fail=$((fail+1)); }
if cmp -s "$tmp/one/history.csv" "$tmp/two/history.csv"; then pass=$((pass+1)); else echo "FAIL: histories differ"; fail=$((fail+1)); fi
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); sys.exit(0 if s['mpi_ranks']==2 else 1)" "$tmp/two/summary.json" \
  && pass=$((pass+1)) || { echo "FAIL: summary.json does not record 2 ranks"; fail=$((fail+1)); }
# more drawers than cases (3 ranks x 2 threads, 2 cases per step): the queue hands every case of every
# step to exactly one of them (a case left over or drawn by no rank stops the run), one rank runs none
mpirun "${mpi_env[@]}" --allow-run-as-root --oversubscribe -np 3 "$RAILWEAR_MPI" campaign "$M" --out "$tmp/three" --distance 2 \
  --threads 2 > "$tmp/log3" 2>&1 || { echo "FAIL mpirun -np 3: $(cat "$tmp/log3")"; fail=$((fail+1)); }
steps=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['steps'])" "$tmp/three/summary.json" 2>/dev/null || echo 0)
[ "$steps" -ge 2 ] && pass=$((pass+1)) || { echo "FAIL: -np 3 ran $steps wear steps, the check needs 2 or more"; fail=$((fail+1)); }
if cmp -s "$tmp/one/history.csv" "$tmp/three/history.csv"; then pass=$((pass+1)); else echo "FAIL: -np 3 --threads 2 history differs"; fail=$((fail+1)); fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
