#!/usr/bin/env python3
"""Tallies a permeameter suffusion sweep against the geometric criteria (issue 14).

Reads every row folder of an `erosim sweep` of permeameter runs (summary.json and criteria.csv, as
`cases/sweeps/suffusion_samples.toml` writes them) and prints, as markdown:
  * one line per sample: the fines kept after packing, the loss, its rate, erosim's verdict and the
    dissertation's simulated verdict (Fig. 5-66, Tables 5-8 to 5-12) where the sample is one of its 12;
  * the six criteria's verdicts beside erosim's;
  * how often each criterion agrees with erosim's simulations, and with the dissertation's.

  scripts/suffusion_tally.py sweep-suffusion
"""
import csv
import json
import os
import sys

# the dissertation's simulated verdicts (§5.3.3: stable G1S1, G2S1, G3S1, G1S2, G2S2; the rest unstable)
DISSERTATION = {s: "stable" for s in ("G1S1", "G2S1", "G3S1", "G1S2", "G2S2")}
DISSERTATION.update({s: "unstable" for s in ("G1S3", "G2S3", "G3S3", "G1S4", "G2S4", "G3S4", "G3S2")})
CRITERIA = ["istomina", "kezdi", "kenney_lau", "burenkova", "li_fannin", "wan_fell"]


def criteria_of(path):
    """criterion -> verdict. A row one cell too wide per comma in its quantity (files written before
    the CSV writer quoted such cells) still has its verdict third from the end."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {r[0]: r[-3] for r in rows[1:] if r}


def main(root):
    rows = []
    for name in sorted(os.listdir(root)):
        d = os.path.join(root, name)
        if not os.path.isfile(os.path.join(d, "summary.json")):
            continue
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        if s.get("case_type") != "permeameter":
            continue
        crit = criteria_of(os.path.join(d, "criteria.csv")) if os.path.exists(os.path.join(d, "criteria.csv")) else {}
        rows.append((name, s, crit))
    if not rows:
        sys.exit(f"{root}: no permeameter row folders (summary.json with case_type permeameter)")
    short = {"stable": "S", "unstable": "U"}
    print("| sample | fines kept (%) | loss (% of the basis) | rate at the end (%/s) | erosim | dissertation | "
          + " | ".join(CRITERIA) + " |")
    print("|" + "---|" * (6 + len(CRITERIA)))
    ours_agree = {c: 0 for c in CRITERIA}
    diss_agree = {c: 0 for c in CRITERIA}
    n_diss = 0
    for name, s, crit in rows:
        ours, diss = s["verdict"], DISSERTATION.get(name, "")
        n_diss += bool(diss)
        for c in CRITERIA:
            ours_agree[c] += crit.get(c) == ours
            diss_agree[c] += bool(diss) and crit.get(c) == diss
        print(f"| {name} | {s['fines_content_percent']:.1f} | {s['final_mass_loss_percent']:.2f} | "
              f"{s['final_loss_rate_percent_per_s']:.2f} | {ours} | {diss or '-'} | "
              + " | ".join(short.get(crit.get(c, ""), "?") for c in CRITERIA) + " |")
    matches = sum(1 for name, s, _ in rows if DISSERTATION.get(name) == s["verdict"])
    print(f"\nerosim's verdict as the dissertation's: {matches} of {n_diss}\n")
    print("| criterion | agrees with erosim | agrees with the dissertation's simulations |")
    print("|---|---|---|")
    for c in CRITERIA:
        print(f"| {c} | {ours_agree[c]}/{len(rows)} | {diss_agree[c]}/{n_diss} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: scripts/suffusion_tally.py SWEEP_FOLDER")
    main(sys.argv[1])
