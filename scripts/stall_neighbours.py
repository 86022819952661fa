#!/usr/bin/env python3
"""For each stuck run of a campaign folder's passable families: the ego's last speed and curvature
and every actor within 15 m ahead and 6 m beside it at the end (kind:along/lateral/relative
heading/speed), and the stop reason. Usage: scripts/stall_neighbours.py CAMPAIGN_DIR"""
import csv, math, glob, json, sys
camp=sys.argv[1]
for d in sorted(glob.glob(camp+'/runs/*passable*')):
    try:
        s=json.load(open(d+'/summary.json'))
    except FileNotFoundError:
        continue  # crashed
    if s.get('outcome')!='stuck': continue
    tr=list(csv.DictReader(open(d+'/trajectory.csv'))); e=tr[-1]
    ex,ey,eh=float(e['x']),float(e['y']),float(e['theta'])
    rows=list(csv.DictReader(open(d+'/actors.csv')))
    last=max(float(r['t']) for r in rows)
    near=[]
    for r in rows:
        if abs(float(r['t'])-last)>1e-6: continue
        dx,dy=float(r['x'])-ex,float(r['y'])-ey
        along=dx*math.cos(eh)+dy*math.sin(eh); lat=-dx*math.sin(eh)+dy*math.cos(eh)
        if -3<along<15 and abs(lat)<6:
            rel=math.remainder(float(r['theta'])-eh,2*math.pi)
            near.append(f"{r['kind'][0]}:{along:.0f}/{lat:.1f}/{math.degrees(rel):.0f}/{float(r['speed']):.1f}")
    reason=s.get('reason','')[:60]
    print(d.split('/')[-1][:22], f"v={float(e['v']):.2f} k={float(e['kappa']):.3f}", ' '.join(near[:6]), '|', reason)
