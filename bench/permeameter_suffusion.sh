#!/bin/bash
# Permeameter speed target (issue 14): one suffusion sample of about 15 000-18 000 grains, 1.5 s of
# seepage, in under 10 minutes on 2 cores. Runs cases/permeameter/suffusion_G1S3.toml at the rig's
# full dimensions (D = 0.16 m, L = 0.2 m, 10 kPa on top: docs/guide/permeameter.md) and prints the
# wall time with the phase split from summary.json.
#   bench/permeameter_suffusion.sh [BUILD_DIR] [THREADS]      (default build, 2)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
threads=${2:-2}
exe=$build/erosim
[ -x "$exe" ] || { echo "build the erosim target first ($exe missing)" >&2; exit 2; }
out=$(mktemp -d /tmp/permeameter_bench.XXXXXX)
OMP_WAIT_POLICY=passive "$exe" run "$here/../cases/permeameter/suffusion_G1S3.toml" -o "$out" --threads "$threads" \
  --set geometry.diameter_m=0.16 --set geometry.sample_height_m=0.2 --set 'layer[0].thickness_m=0.2' \
  --set top.pressure_pa=10000 --set output.vtk=false
/usr/bin/python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"grains {s['grains_at_start']}, wall {s['wall_time_s']:.1f} s (target < 600 s)")
for k, v in s["phase_wall_time"].items():
    print(f"  {k:20s} {v:8.1f} s")
PY
