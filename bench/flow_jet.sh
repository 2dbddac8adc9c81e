#!/bin/bash
# Steady laboratory-JET benchmark against OpenFOAM's simpleFoam on the same mesh.
#   bench/flow_jet.sh [BUILD_DIR] [extra flow_jet arguments, e.g. --set turbulence.model=k_omega_sst]
# Runs erosim's flow_jet (default JET, 4 m/s, from rest to the case's tolerance) on 1 thread, and 2
# threads, exports the mesh and the boundary values, and when OpenFOAM (Debian package `openfoam`,
# /usr/share/openfoam/etc/bashrc) is installed builds the simpleFoam case on that mesh
# (peers/openfoam_jet/make_case.py), runs it to the same residual tolerance, and prints the wall-time
# ratio and both peak soil shear stresses.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
shift || true
exe=$build/bench/flow_jet
[ -x "$exe" ] || { echo "build the flow_jet target first ($exe missing)" >&2; exit 2; }
work=$(mktemp -d /tmp/flow_jet.XXXXXX)
echo "== erosim (work dir $work)"
"$exe" --threads 1 --export "$work/of" "$@" | tee "$work/erosim1.txt" || exit 1
"$exe" --threads 2 "$@" | tee "$work/erosim2.txt" || exit 1
e1=$(grep "erosim wall" "$work/erosim1.txt" | awk '{print $4}')
e2=$(grep "erosim wall" "$work/erosim2.txt" | awk '{print $4}')

if [ ! -f /usr/share/openfoam/etc/bashrc ]; then
  echo "OpenFOAM not installed: no peer ratio (apt-get install openfoam)"
  exit 0
fi
echo "== OpenFOAM simpleFoam on the same mesh"
# OpenFOAM's bashrc reads unset variables: not under `set -u`.
set +u
# shellcheck disable=SC1091
source /usr/share/openfoam/etc/bashrc > /dev/null 2>&1
export WM_PROJECT_DIR=/usr/share/openfoam
/usr/bin/python3 "$here/peers/openfoam_jet/make_case.py" "$work/of" || exit 1
cd "$work/of" || exit 1
t0=$(date +%s.%N)
simpleFoam > log.simpleFoam 2>&1
t1=$(date +%s.%N)
iters=$(grep -c '^Time =' log.simpleFoam)
simpleFoam -postProcess -func wallShearStress -latestTime > log.wss 2>&1
postProcess -func writeCellCentres -latestTime > log.cc 2>&1
peak=$(/usr/bin/python3 "$here/peers/openfoam_jet/soil_peak.py" "$work/of")
total=$(/usr/bin/python3 -c "print(f'{$t1 - $t0:.2f}')")
tol=$(grep '^tolerance' erosim_bc.txt | awk '{print $3}')
read -r tol_iter of < <(/usr/bin/python3 "$here/peers/openfoam_jet/time_to_tolerance.py" log.simpleFoam "$tol")
echo "simpleFoam: $iters iterations in $total s; p, Ux, Uy, k, eps below $tol at iteration $tol_iter after $of s; $peak"
[ "$of" = "nan" ] && of=$total
/usr/bin/python3 - "$e1" "$e2" "$of" <<'PY'
import sys
e1, e2, of = map(float, sys.argv[1:])
print(f"ratio erosim / simpleFoam time to the same tolerance: 1 thread {e1 / of:.3f}, 2 threads {e2 / of:.3f}"
      " (aim <= 0.5; simpleFoam runs on one core)")
PY
