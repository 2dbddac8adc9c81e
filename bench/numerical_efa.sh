#!/usr/bin/env bash
# The speed target of issue 13: the 8-velocity erosion function of the 5 mm sand of Table 5-1
# (cases/numerical_efa/sand_5mm.toml: 2 s per velocity, the last 1.5 s fitted; a 1.5 s window
# resolves 143 mm/hr, one grain) in under 15 minutes on 2 cores. Prints the wall time, the
# particle-steps per second and the split between the coupling phases (DEM, void fraction, fluid,
# forces, source), summed over the velocities. Not a test: run it on an idle machine.
#   bench/numerical_efa.sh [build/erosim] [jobs]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/erosim}
jobs=${2:-$(nproc)}
out=$(mktemp -d)/sand_5mm
start=$(date +%s.%N)
OMP_WAIT_POLICY=passive "$exe" run cases/numerical_efa/sand_5mm.toml -o "$out" --no-plots \
  --set numerical_efa.jobs="$jobs" --set output.vtk=false >/dev/null
end=$(date +%s.%N)
python3 - "$out/summary.json" "$start" "$end" "$jobs" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
wall = float(sys.argv[3]) - float(sys.argv[2])
runs = s["runs"]
steps = sum(r["particle_steps"] for r in runs)
phases = {}
for r in runs:
    for k, v in r["phase_wall_time"].items():
        phases[k] = phases.get(k, 0) + v
total = sum(phases.values())
print(f"numerical EFA, 5 mm sand, {len(runs)} velocities, {s['sample_grains']} grains, jobs {sys.argv[4]}")
print(f"  wall time {wall:.0f} s ({wall / 60:.1f} min; target < 15 min on 2 cores)")
print(f"  {steps:.3g} particle-steps, {steps / wall:.3g} particle-steps/s of wall time")
print("  phases (summed over the runs): " +
      ", ".join(f"{k[:-2]} {v:.0f} s ({100 * v / total:.0f} %)" for k, v in sorted(phases.items(), key=lambda x: -x[1])))
print(f"  v_c {s['critical_velocity']['value']} m/s ({s['critical_velocity']['method']}), "
      f"tau_c {s['critical_shear_stress']['value']} Pa, category {s['category']}")
PY
