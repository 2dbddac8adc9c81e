#!/usr/bin/env python3
"""Peak wall shear stress on the `soil` patch of a simpleFoam case (latest time): reads the
kinematic wallShearStress and the face centres C written by
  simpleFoam -postProcess -func wallShearStress -latestTime; postProcess -func writeCellCentres
and prints "peak P Pa at r = R mm" (rho = 1000 kg/m3; r the distance from the x axis). Also writes
CASE/soil_shear.csv (position_mm,shear_stress_pa) like erosim's flow case."""
import math
import os
import re
import sys

case = sys.argv[1]
rho = 1000.0
times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and float(d) > 0]
latest = max(times, key=float)


def soil_vectors(name):
    text = open(os.path.join(case, latest, name)).read()
    block = re.search(r"\bsoil\s*\{(.*?)\n\s*\}", text, re.S).group(1)
    values = re.search(r"List<vector>\s*\d+\s*\((.*)\)\s*;", block, re.S).group(1)
    return [tuple(map(float, v.split())) for v in re.findall(r"\(([^()]*)\)", values)]


tau, centres = soil_vectors("wallShearStress"), soil_vectors("C")
profile = sorted((1e3 * math.hypot(c[1], c[2]), rho * math.sqrt(sum(t * t for t in w)))
                 for c, w in zip(centres, tau))
with open(os.path.join(case, "soil_shear.csv"), "w") as f:
    f.write("position_mm,shear_stress_pa\n")
    f.writelines(f"{r:.4f},{s:.4f}\n" for r, s in profile)
r, s = max(profile, key=lambda p: p[1])
print(f"peak {s:.2f} Pa at r = {r:.2f} mm")
