#!/bin/bash
# DEM settle benchmark against the LIGGGHTS peer (bench/peers/settle.in, the same case).
#   bench/dem_settle.sh [BUILD_DIR] [N]      (default build, 10000)
# Generates the common initial condition (peers/gen_init.py), runs erosim's dem_settle on it
# (settle 12000 steps, time 2000 on 1 and 2 threads), and when `liggghts` is installed runs the
# peer on the same file (1 rank, and 2 ranks with mpirun when present), then prints the ratios.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
n=${2:-10000}
exe=$build/bench/dem_settle
[ -x "$exe" ] || { echo "build the dem_settle target first ($exe missing)" >&2; exit 2; }
work=$(mktemp -d /tmp/dem_settle.XXXXXX)
cd "$work"
/usr/bin/python3 "$here/peers/gen_init.py" "$n" "init_N$n.data" > /dev/null

echo "== erosim (N = $n)"
"$exe" --n "$n" --init "init_N$n.data" --settle 12000 --steps 2000 --threads 1,2 | tee erosim.txt
e1=$(grep "RESULT threads=1 " erosim.txt | sed 's/.*=//')
e2=$(grep "RESULT threads=2 " erosim.txt | sed 's/.*=//')
# the engine is thread-count independent: the final states must be bitwise equal
if [ "$(grep -c "state hash" erosim.txt)" -gt 1 ] && [ "$(grep "state hash" erosim.txt | sort -u | wc -l)" -ne 1 ]; then
  echo "ERROR: 1- and 2-thread runs differ (state hashes above)" >&2
  exit 1
fi

if ! command -v liggghts > /dev/null; then
  echo "liggghts not installed: no peer ratio (apt-get install liggghts)"
  exit 0
fi
echo "== LIGGGHTS (N = $n, rolling cdt)"
loop_time() { grep "Loop time of" "$1" | tail -1 | awk '{print $4}'; }
liggghts -in "$here/peers/settle.in" -var N "$n" -var rm cdt -var data . -var mode 0 -log log.settle > /dev/null
liggghts -in "$here/peers/settle.in" -var N "$n" -var rm cdt -var mode 1 -var nrun 2000 -log log.bench1 > /dev/null
l1=$(python3 -c "print($n*2000/$(loop_time log.bench1))")
echo "LIGGGHTS 1 rank: $l1 particle-steps/s"
l2=""
if command -v mpirun > /dev/null; then
  mpirun --allow-run-as-root --oversubscribe -np 2 liggghts -in "$here/peers/settle.in" -var N "$n" -var rm cdt \
    -var mode 1 -var nrun 2000 -log log.bench2 > /dev/null 2>&1 && l2=$(python3 -c "print($n*2000/$(loop_time log.bench2))")
  [ -n "$l2" ] && echo "LIGGGHTS 2 ranks: $l2 particle-steps/s"
fi
python3 - "$e1" "$e2" "$l1" "${l2:-0}" <<'PY'
import sys
e1, e2, l1, l2 = map(float, sys.argv[1:])
print(f"ratio erosim/LIGGGHTS, 1 core : {e1 / l1:.2f}")
if l2 > 0: print(f"ratio erosim/LIGGGHTS, 2 cores: {e2 / l2:.2f}")
print(f"erosim speed-up on 2 threads: {e2 / e1:.2f}")
PY
echo "(work files in $work)"
