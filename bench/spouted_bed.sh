#!/usr/bin/env bash
# The speed target of issue 15 part 4: the spouted bed of Van Buijtenen et al. (2011)
# (cases/cfddem/spouted_bed.toml: 24 500 grains of 3 mm, 23 200 cells, k-epsilon, DEM step
# 1.136e-5 s, fluid step 1e-3 s) for 5 s of simulated time in under 15 minutes on 2 cores. Prints
# the wall time of the settling and of the coupled run, the particle-steps per second, the split
# between the coupling phases (fluid, DEM, coupling = forces + void fraction + source) and within
# the DEM (integration, neighbour lists, pair forces, reduction with the fluid force), and the
# profile's spout measures. Not a test: run it on an idle machine.
#   bench/spouted_bed.sh [build/erosim] [threads] [end_time_s] [output dir] [erosim options...]
# e.g. bench/spouted_bed.sh build/erosim 2 1 out/sb --set cfddem.neighbour_skin_m=0.0015
# A shorter end_time_s (e.g. 1) gives the per-step cost to extrapolate from; the profile then
# averages from end_time_s / 5.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/erosim}
threads=${2:-$(nproc)}
end=${3:-5}
out=${4:-$(mktemp -d)/spouted_bed}
extra=()
if [ "$end" != "5" ]; then
  extra=(--set "cfddem.end_time_s=$end" --set "output.grain_velocity_profile.start_s=$(python3 -c "print($end / 5)")")
fi
if [ $# -gt 4 ]; then
  shift 4
  extra+=("$@")
fi
start=$(date +%s.%N)
OMP_WAIT_POLICY=passive "$exe" run cases/cfddem/spouted_bed.toml -o "$out" --threads "$threads" \
  "${extra[@]}" >/dev/null
stop=$(date +%s.%N)
python3 - "$out/summary.json" "$start" "$stop" "$threads" "$out" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
wall = float(sys.argv[3]) - float(sys.argv[2])
ph = s["phase_wall_time"]
fluid, dem = ph["fluid_s"], ph["dem_s"]
coupling = ph["forces_s"] + ph["void_fraction_s"] + ph["source_s"]
run = fluid + dem + coupling
t_end = s["fluid_steps"] * 1e-3
steps = s["particles"] * s["fluid_steps"] * s["dem_steps_per_fluid_step"]
print(f"spouted bed, {s['particles']} grains, {t_end:g} s simulated, threads {sys.argv[4]}")
print(f"  wall time {wall:.0f} s ({wall / 60:.1f} min), of which the coupled run {run:.0f} s "
      f"({run / t_end:.0f} s per simulated s; 5 s: {5 * run / t_end / 60:.1f} min + the settling; target < 15 min)")
print(f"  {steps:.3g} particle-steps in the coupled run, {steps / dem:.3g} per second of DEM phase")
print(f"  phases: fluid {fluid:.0f} s ({100 * fluid / run:.0f} %), DEM {dem:.0f} s ({100 * dem / run:.0f} %), "
      f"coupling {coupling:.0f} s ({100 * coupling / run:.0f} %)")
dp = s.get("dem_phase_wall_time")
if dp:
    print("  DEM phases: " + ", ".join(f"{k[:-2]} {v:.0f} s" for k, v in dp.items() if v > 0) +
          f"; {s.get('neighbour_builds', 0)} neighbour-list builds "
          f"(one per {s['fluid_steps'] * s['dem_steps_per_fluid_step'] / max(1, s.get('neighbour_builds', 1)):.1f} DEM steps)")
g = s.get("grain_velocity_profile", {})
print(f"  at z = {g.get('z_m')} m from {g.get('averaged_from_s')} s: peak {g.get('peak_velocity_m_per_s')} m/s "
      f"at x = {g.get('peak_x_m')} m, spout width {g.get('spout_width_m')} m")
print(f"  output: {sys.argv[5]}")
PY
