#!/usr/bin/env python3
"""Writes docs/validation-status.md from ctest's JUnit XML of `ctest -L validation` (scripts/validate.sh).

Each test is one of
  pass        every assertion met its reference;
  known miss  passed, but one or more results miss their reference by no more than the range
              recorded in docs/validation.md (tests/validation_util.hpp prints "known miss: ..." lines);
  fail        an assertion failed (including a known miss that now meets its reference, or got worse);
  disabled    not run (DISABLED_ gtest, ctest's "Disabled").
"""
import argparse
import datetime
import os
import platform
import re
import subprocess
import sys
import xml.etree.ElementTree as ET


def git(*args):
    try:
        return subprocess.run(["git", *args], capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def suites_of(path):
    """The <testsuite> elements of a JUnit XML file (ctest writes one at the root)."""
    root = ET.parse(path).getroot()
    return [root] if root.tag == "testsuite" else root.findall("testsuite")


def parse_case(tc):
    """(name, result, time, known-miss lines, failure lines) of one JUnit testcase."""
    name = tc.get("name")
    time = float(tc.get("time") or 0)
    status = tc.get("status") or "run"
    out = "".join((e.text or "") for e in tc.iter("system-out"))
    failed = tc.find("failure") is not None or status == "fail"
    misses = [m.strip() for m in re.findall(r"^known miss: (.*)$", out, re.M)]
    if status in ("disabled", "notrun") or tc.find("skipped") is not None:
        result = "disabled"
    elif failed:
        result = "fail"
    elif misses:
        result = "known miss"
    else:
        result = "pass"
    fails = [l.strip() for l in re.findall(r"^.*(?:: Failure|Actual: .*|Expected: .*|Which is: .*)$", out, re.M)]
    return (name, result, time, misses, fails)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--junit", required=True)
    ap.add_argument("--log", default="")
    ap.add_argument("--started", default="")
    ap.add_argument("--output", required=True)
    ap.add_argument("--commit", default="", help="the commit the run tested (default: HEAD, and its dirty state)")
    ap.add_argument("--label", default="validation", help="the ctest label that was run (validation or validation-long)")
    ap.add_argument("--merge", action="append", default=[], metavar="JUNIT@COMMIT",
                    help="an earlier run's JUnit XML and the commit it tested: its tests that this run did not "
                         "repeat are listed too, marked with that commit (may be given more than once)")
    a = ap.parse_args()

    rows = []
    suites = []
    if os.path.exists(a.junit):
        suites = suites_of(a.junit)
    elif a.log and os.path.exists(a.log):
        # ctest was interrupted before writing its JUnit XML: the results of the tests that finished,
        # from its console log (passed tests' output, hence their known-miss lines, is not in it).
        print(f"{a.junit} missing: reading {a.log}", file=sys.stderr)
        done = set()
        for m in re.finditer(r"Test +#\d+: (\S+) \.+\s*(\*{3})?(Passed|Failed|Not Run \(Disabled\)|Timeout|Exception)"
                             r"[^\d]*([\d.]+) sec", open(a.log).read()):
            name, verdict, t = m.group(1), m.group(3), float(m.group(4))
            if name in done:
                continue
            done.add(name)
            result = {"Passed": "pass (output not captured)", "Not Run (Disabled)": "disabled"}.get(verdict, "fail")
            rows.append((name, result, t, [], []))
    for suite in suites:
        for tc in suite.findall("testcase"):
            rows.append(parse_case(tc))

    head = git("rev-parse", a.commit or "HEAD")
    rows = [r + (head,) for r in rows]
    earlier = []
    for spec in a.merge:
        path, _, commit = spec.partition("@")
        commit = git("rev-parse", commit) or commit
        if not os.path.exists(path):
            sys.exit(f"validation_status.py: --merge {spec}: no such file {path}")
        seen = {r[0] for r in rows}
        n = 0
        for suite in suites_of(path):
            for tc in suite.findall("testcase"):
                if tc.get("name") in seen:
                    continue
                rows.append(parse_case(tc) + (commit,))
                n += 1
        earlier.append((commit, n, path))

    total = sum(r[2] for r in rows)
    counts = {k: sum(1 for r in rows if r[1].split(" (")[0] == k) for k in ("pass", "known miss", "fail", "disabled")}
    # (the status files themselves do not count: an earlier run in this tree rewrote them)
    dirty = "" if a.commit else git("status", "--porcelain", "--untracked-files=no", "--", ".",
                                    ":(exclude)docs/validation-status.md", ":(exclude)docs/validation-status-long.md")
    branch = git("rev-parse", "--abbrev-ref", "HEAD")
    subject = git("log", "-1", "--format=%s", head)
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    try:
        load = " / ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        load = "?"

    L = []
    L.append("# Validation status at a commit")
    L.append("")
    how = "scripts/validate.sh --long" if a.label == "validation-long" else "scripts/validate.sh"
    L.append(f"Generated by `{how}` (ctest label `{a.label}`, JUnit XML parsed by "
             "`scripts/validation_status.py`); do not edit by hand. The results themselves, their references "
             "and tolerances are in [validation.md](validation.md).")
    L.append("")
    L.append(f"- commit: `{head}`{' (with uncommitted changes to tracked files)' if dirty else ''} on `{branch}`: {subject[:120]}")
    L.append(f"- run: started {a.started or '?'}, status written {now}; total test time {total / 60:.1f} min")
    for commit, n, path in earlier:
        L.append(f"- also listed: {n} test{'s' if n != 1 else ''} this run did not repeat, from an earlier run at `{commit}` "
                 f"({git('log', '-1', '--format=%s', commit)[:100]}); the table's last column names each test's commit")
    L.append(f"- machine: {os.cpu_count()} logical CPUs (`nproc` {os.cpu_count()}), {cpu_model()}; "
             f"load average at the end {load} (shared machine: wall times vary with the load)")
    L.append(f"- result: **{counts['pass']} pass, {counts['known miss']} known miss, {counts['fail']} fail, "
             f"{counts['disabled']} disabled** of {len(rows)}")
    L.append("")
    L.append("Status: *pass* = every assertion met its reference; *known miss* = passed with results that miss "
             "their reference within the range recorded in validation.md (listed below, tests/validation_util.hpp); "
             "*fail* = an assertion failed, including a known miss that now meets its reference (make it a plain "
             "assertion) or got worse than its record. Labels: `validation` (files tests/*/validation_*.cpp, "
             "about 35 min on one core, 18 min with -j2; status in validation-status.md) and `validation-long` (files "
             "tests/*/validation_long_*.cpp: the CFD-DEM applications, the far-field impinging jets, the balanced JET mesh series and the Re = 1000 cavity, minutes to an hour each, about 5 h in "
             "all; status in validation-status-long.md). This file lists the label "
             f"`{a.label}`.")
    L.append("")
    L.append("| test | status | wall time (s) |" + (" commit |" if earlier else ""))
    L.append("|---|---|---|" + ("---|" if earlier else ""))
    for name, result, time, misses, _, commit in rows:
        shown = f"**{result}**" if result == "fail" else result
        extra = f" ({len(misses)})" if misses else ""
        L.append(f"| `{name}` | {shown}{extra} | {time:.1f} |" + (f" `{commit[:7]}` |" if earlier else ""))
    L.append("")
    slow = sorted(rows, key=lambda r: -r[2])[:8]
    L.append("Slowest: " + ", ".join(f"`{r[0]}` {r[2] / 60:.1f} min" for r in slow) + ".")
    L.append("")
    failing = [r for r in rows if r[1] == "fail"]
    if failing:
        L.append("## Failures")
        L.append("")
        for name, _, _, misses, fails, _ in failing:
            L.append(f"- `{name}`:")
            for f_ in fails[:12]:
                if f_.startswith("Expected: true"):
                    continue
                L.append(f"  - {f_}")
        L.append("")
    L.append("## Known misses (deviation against the reference, its tolerance, the recorded range and where it is recorded)")
    L.append("")
    for name, result, _, misses, _, _ in rows:
        for m in misses:
            L.append(f"- `{name}`{' (a failing test, see Failures)' if result == 'fail' else ''}: {m}")
    L.append("")
    with open(a.output, "w") as f:
        f.write("\n".join(L))
    print(f"{a.output}: {counts['pass']} pass, {counts['known miss']} known miss, {counts['fail']} fail, "
          f"{counts['disabled']} disabled; {total / 60:.1f} min", file=sys.stderr)


if __name__ == "__main__":
    main()
