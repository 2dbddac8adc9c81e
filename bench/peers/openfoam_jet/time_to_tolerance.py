#!/usr/bin/env python3
"""First simpleFoam iteration at which the initial residuals of p, Ux, Uy, k and epsilon/omega are all
below TOL, and its ExecutionTime: the time simpleFoam needs to reach erosim's convergence criterion
(every solved equation's initial residual below the tolerance). Uz is left out: on a wedge OpenFOAM
solves the out-of-plane component, whose residual does not fall (erosim does not solve it).
usage: time_to_tolerance.py LOG TOL"""
import re
import sys

text = open(sys.argv[1]).read()
tol = float(sys.argv[2])
parts = re.split(r"\nTime = (\d+)\n", text)
for i in range(1, len(parts) - 1, 2):
    block = parts[i + 1]
    first = {}
    for field, value in re.findall(r"Solving for (\w+), Initial residual = ([0-9.eE+-]+)", block):
        first.setdefault(field, float(value))
    second = "epsilon" if "epsilon" in first else "omega"
    if all(first.get(f, 1.0) < tol for f in ("p", "Ux", "Uy", "k", second)):
        t = re.search(r"ExecutionTime = ([0-9.]+) s", block)
        print(f"{parts[i]} {t.group(1) if t else 'nan'}")
        sys.exit(0)
print("never nan")
