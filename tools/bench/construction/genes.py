#!/usr/bin/env python3
"""Per setting of a bench_construction sweep: the best individual of each run (first max-fitness row
over its .gen files), the distribution of its VAR_FOLLOW_WALL_LEFT_ANGLE (thesis: "bouncing" = near -20),
and the last generation's population mean of it."""
import csv, glob, json, os, statistics, sys
sweep = sys.argv[1]
plan = json.load(open(os.path.join(sweep, 'sweep.json')))
p = plan.get('plan', plan)
settings = p['settings']; runs = p['runs']
for si, s in enumerate(settings):
    label = os.path.basename(s['experiment'])
    best_angles, last_means, bests = [], [], []
    for r in runs:
        if r['setting'] != si: continue
        folder = os.path.join(sweep, r['folder'])
        gens = sorted(glob.glob(os.path.join(folder, '[0-9][0-9][0-9][0-9].gen')))
        best = None
        for g in gens:
            for row in csv.DictReader(open(g)):
                f = float(row['fitness'])
                if best is None or f > best[0]:
                    best = (f, row, os.path.basename(g))
        if not best: continue
        bests.append((best[0], r['run'], r['seed'], best[2], best[1]['individual']))
        best_angles.append(float(best[1]['VAR_FOLLOW_WALL_LEFT_ANGLE']))
        last = list(csv.DictReader(open(gens[-1])))
        last_means.append(statistics.mean(float(x['VAR_FOLLOW_WALL_LEFT_ANGLE']) for x in last))
    if not best_angles: continue
    near = sum(1 for a in best_angles if a <= -15)
    bests.sort(reverse=True)
    print('%s: %d runs; best individuals\' FOLLOW_WALL_LEFT_ANGLE median %.1f (min %.1f, max %.1f), %d of %d at -15 or beyond; '
          'last generation mean %.1f ± %.1f (range -20..-1, uniform start mean -10.5); top: fitness %.1f run %04d seed %s %s ind %s'
          % (label, len(best_angles), statistics.median(best_angles), min(best_angles), max(best_angles), near, len(best_angles),
             statistics.mean(last_means), statistics.stdev(last_means) if len(last_means) > 1 else 0, *bests[0]))
