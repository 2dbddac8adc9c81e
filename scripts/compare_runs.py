# Compares two output trees of scripts/compare_runs.sh: prints IDENTICAL per case or the differences.
import json, sys, os, glob, filecmp
a, b = sys.argv[1], sys.argv[2]
skip = ('time_s', 'wall_time', 'solve_time', 'flow_time', 'motion_time', 'output_time', 'erosim_version', 'case_file', 'files','settle', 'provenance')
for d in sorted(os.listdir(a)):
    pa, pb = os.path.join(a, d), os.path.join(b, d)
    if not os.path.isdir(pa): continue
    if not os.path.isdir(pb): print(d, 'MISSING'); continue
    sa = os.path.join(pa, 'summary.json'); sb = os.path.join(pb, 'summary.json')
    diffs = []
    if os.path.exists(sa) != os.path.exists(sb): diffs.append('summary presence differs')
    elif os.path.exists(sa):
        ja, jb = json.load(open(sa)), json.load(open(sb))
        for k in sorted(set(ja) | set(jb)):
            if any(s in k for s in skip): continue
            if ja.get(k) != jb.get(k): diffs.append(f'{k}: {ja.get(k)} -> {jb.get(k)}')
    for f in sorted(glob.glob(pa + '/*.csv')):
        g = os.path.join(pb, os.path.basename(f))
        if not os.path.exists(g): diffs.append('missing ' + os.path.basename(f)); continue
        if not filecmp.cmp(f, g, shallow=False):
            # residual histories etc: report
            diffs.append('differs ' + os.path.basename(f))
    for f in sorted(glob.glob(pb + '/*.csv')):
        if not os.path.exists(os.path.join(pa, os.path.basename(f))): diffs.append('new ' + os.path.basename(f))
    pa_plots = sorted(os.path.basename(x) for x in glob.glob(pa + '/plots/*.gp'))
    pb_plots = sorted(os.path.basename(x) for x in glob.glob(pb + '/plots/*.gp'))
    if pa_plots != pb_plots: diffs.append(f'plots {pa_plots} -> {pb_plots}')
    else:
        for x in pa_plots:
            if not filecmp.cmp(os.path.join(pa,'plots',x), os.path.join(pb,'plots',x), shallow=False): diffs.append('plot script differs ' + x)
    ra, rb = os.path.join(pa,'case.resolved.toml'), os.path.join(pb,'case.resolved.toml')
    if os.path.exists(ra) and os.path.exists(rb) and not filecmp.cmp(ra, rb, shallow=False): diffs.append('case.resolved.toml differs')
    print(d, 'IDENTICAL' if not diffs else '\n  ' + '\n  '.join(diffs))
