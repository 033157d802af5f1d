#!/usr/bin/env python3
"""The best individual's genes (from a run folder's .gen file) -> .var -> bebal run --trail ($BEBAL, default build/bin/bebal) -> PNG (PPM via ImageMagick's convert)
and a few numbers about its wall following.
usage: trail.py SWEEP_RUN_DIR GEN IND EXAMPLE_DIR N VARIANT OUT_PREFIX SEED"""
import csv, math, os, subprocess, sys
run, gen, ind, exdir, n, variant, out, seed = sys.argv[1:9]
gen, ind, n = int(gen), int(ind), int(n)
rows = list(csv.DictReader(open(os.path.join(run, '%04d.gen' % gen))))
row = next(r for r in rows if int(r['individual']) == ind)
genes = {k: v for k, v in row.items() if k.startswith('VAR_')}
var = []
for line in open(os.path.join(exdir, 'construction.var')):
    parts = line.split()
    if parts and parts[0] in genes:
        line = '%s %s\n' % (parts[0], genes[parts[0]])
    var.append(line)
open(out + '.var', 'w').write(''.join(var))
world = os.path.join(exdir, ('construction-stage-%d.world' if variant == 'stage' else 'construction-%d.world') % n)
xml = os.path.join(exdir, 'construction-%d.xml' % n)
res = subprocess.run([os.environ.get('BEBAL', 'build/bin/bebal'), 'run', '-w', world, '-b', xml, '-v', out + '.var', '--time', '900',
                      '--seed', seed, '--trail', out + '.csv'], capture_output=True, text=True)
summary = [l for l in res.stdout.splitlines() if 'blocks dropped' in l or 'simulated' in l]
trail = list(csv.DictReader(open(out + '.csv')))
# raster: 24 x 24 m arena, 30 px/m, written as PPM and turned into PNG (+ caption) by ImageMagick
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from raster import Img
S, H = 30, 12
def px(x, y): return ((x + H) * S + 10, (H - y) * S + 10)
img = Img(24 * S + 20, 24 * S + 20)
zx, zy = px(-7, 12); zx1, zy1 = px(-1, 10)
img.rect(zx, zy, zx1, zy1, (255, 255, 120))
a, b = px(-12, 12); c, d = px(12, -12)
for k in range(3): img.rect(a - k, b - k, c + k, d + k, (60, 60, 60), fill=False)
cols = [(31, 119, 180), (214, 39, 40), (44, 160, 44), (148, 103, 189)]
robots = sorted({r['robot'] for r in trail})
for k, rob in enumerate(robots):
    pts = [px(float(r['x']), float(r['y'])) for r in trail if r['robot'] == rob]
    for (p0, p1) in zip(pts, pts[1:]):
        img.line(p0[0], p0[1], p1[0], p1[1], cols[k % 4], 0.35)
for (x, y) in [(-1.92, -8.69), (-2.19, -7.57), (-0.95, -8.58), (-1.04, -7.65), (-0.18, -8.53), (-0.04, -7.31), (1.19, -8.34), (1.16, -7.52), (2.12, -8.49), (2.08, -7.54)]:
    a, b = px(x - 0.1, y + 0.1); c, d = px(x + 0.1, y - 0.1); img.rect(a, b, c, d, (0, 150, 0), fill=False)
a, b = px(-4.1, 11.7); c, d = px(-3.9, 11.5); img.rect(a, b, c, d, (0, 150, 0))
ly0, ly1 = px(-7, 11.75)[1], px(-7, 11.45)[1]
if variant == 'stage':
    img.line(px(-7, 11.75)[0], ly0, px(-1, 11.75)[0], ly0, (0, 120, 0), 0.6); img.line(px(-7, 11.45)[0], ly1, px(-1, 11.45)[0], ly1, (0, 120, 0), 0.6)
drops = []
prev = {}
for r in trail:
    rob, b = r['robot'], r['behaviour']
    if b == 'build_wall' and prev.get(rob) != 'build_wall':
        h = math.radians(float(r['heading']))
        drops.append((float(r['x']) + 0.32 * math.cos(h), float(r['y']) + 0.32 * math.sin(h)))
    prev[rob] = b
for (x, y) in drops:
    a, b = px(x, y); img.circle(a, b, 4, (0, 0, 0))
img.save_ppm(out + '.ppm')
# wall following: per robot, carrying phases along a wall: switches between steering away and back
fl = sum(1 for r in trail if r['behaviour'] == 'follow_wall_left')
fr = sum(1 for r in trail if r['behaviour'] in ('follow_wall_right', 'regain_wall'))
fs = sum(1 for r in trail if r['behaviour'] == 'follow_wall')
sw = 0
last = {}
for r in trail:
    b = r['behaviour']
    kind = 'away' if b == 'follow_wall_left' else 'back' if b in ('follow_wall_right', 'regain_wall') else 'straight' if b == 'follow_wall' else None
    if kind in ('away', 'back'):
        if last.get(r['robot']) and last[r['robot']] != kind:
            sw += 1
        last[r['robot']] = kind
follow_s = (fl + fr + fs) * 0.1
text = '%s, %d robot(s), best individual (%s gen %d ind %d), seed %s: %s' % (variant, n, os.path.basename(os.path.dirname(run)), gen, ind, seed, '; '.join(s.strip() for s in summary if 'blocks' in s))
caption = text + '\ntrails: one colour per robot; green squares: the 10 blocks at the start and the seed; black circles: drops (build_wall)' + ('; green lines: the wall line ± 0.15 m' if variant == 'stage' else '')
subprocess.run(['convert', out + '.ppm', out + '.png'], check=False)
print(text)
print('genes:', ' '.join('%s=%.3g' % (k[4:], float(v)) for k, v in genes.items()))
print('wall following: %.0f s (steer away %.0f s, straight %.0f s, steer back %.0f s); away<->back switches %d = %.1f per minute of following'
      % (follow_s, fl * 0.1, fs * 0.1, fr * 0.1, sw, sw / max(follow_s / 60, 1e-9)))
print('drops (block estimates):', ' '.join('(%.2f,%.2f)' % d for d in drops))
