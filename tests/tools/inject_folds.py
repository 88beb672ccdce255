#!/usr/bin/env python3
"""Injects folds into a seamless OBJ: N regular vertices (one vt, one position,
a vt no other vertex uses, so the map stays seamless) are pushed over one of
their neighbours, which folds UV triangles around them. A derived input for the
tmq-repair tests.  Usage: inject_folds.py IN.obj OUT.obj N SEED"""
import random
import sys
from collections import Counter

src, dst, count, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
lines = open(src).read().split('\n')
pos, vt, faces = [], [], []
for line in lines:
    p = line.split()
    if not p:
        continue
    if p[0] == 'v':
        pos.append(' '.join(p[1:4]))
    elif p[0] == 'vt':
        vt.append([float(p[1]), float(p[2])])
    elif p[0] == 'f':
        faces.append([tuple(int(x) - 1 for x in c.split('/')[:2]) for c in p[1:]])
corners, users = {}, {}
for f in faces:
    for v, t in f:
        corners.setdefault(v, set()).add(t)
        users.setdefault(t, set()).add(v)
same_pos = Counter(pos)
candidates = sorted(v for v, ts in corners.items()
                    if len(ts) == 1 and same_pos[pos[v]] == 1 and len(users[next(iter(ts))]) == 1)
rng = random.Random(seed)
rng.shuffle(candidates)
taken, done = set(), 0
for v in candidates:
    if done == count:
        break
    ring = set()
    for f in faces:
        vs = [c[0] for c in f]
        if v in vs:
            ring.update(vs)
    if ring & taken:
        continue
    neighbours = sorted(x for x in ring if x != v and len(corners[x]) == 1)
    if not neighbours:
        continue
    t, tn = next(iter(corners[v])), next(iter(corners[neighbours[0]]))
    vt[t] = [vt[tn][0] + 0.6 * (vt[tn][0] - vt[t][0]), vt[tn][1] + 0.6 * (vt[tn][1] - vt[t][1])]
    taken |= ring
    done += 1
if done < count:
    sys.exit('inject_folds.py: only %d of %d vertices could be folded' % (done, count))
out, k = [], 0
for line in lines:
    p = line.split()
    if p and p[0] == 'vt':
        out.append('vt %.17g %.17g' % tuple(vt[k]))
        k += 1
    else:
        out.append(line)
open(dst, 'w').write('\n'.join(out))
