"""Would PCA across joints inside a 16-frame segment pay in kaiten's codec at 0.01 cm?

Proxy measurement on a CMU BVH: per segment, the expmap curves of every joint (rotation vectors,
unwrapped over time) as a 16 x 3J matrix, centred; the smallest k such that reconstructing with
the top k principal components leaves every joint within its angle budget, budget = share x
0.01 cm / lever, lever = the joint's longest chain to a descendant (sum of offsets, an upper
bound) + the 3 cm shell. A segment's PCA stores mean (3J) + basis (3J x k) + coefficients (16 x k)
numbers against the codec's 16 x 3J keys: it cannot pay unless (3J + 3Jk + 16k) < 48J.
"""
import sys
import numpy as np
from scipy.spatial.transform import Rotation as R

path, cm_per_unit = sys.argv[1], float(sys.argv[2])
share = float(sys.argv[3]) if len(sys.argv) > 3 else 0.5
precision = float(sys.argv[4]) if len(sys.argv) > 4 else 0.01
lines = open(path).read().split("\n")
joints, parents, offsets, chans, stack = [], [], [], [], []
i = 0
while not lines[i].strip().startswith("MOTION"):
    t = lines[i].split()
    if t and t[0] in ("ROOT", "JOINT"):
        joints.append(t[1]); parents.append(stack[-1] if stack else -1)
        offsets.append(None); chans.append([]); cur = len(joints) - 1
    elif t and t[0] == "End":
        cur = None
    elif t and t[0] == "{":
        stack.append(cur if cur is not None else stack[-1])
    elif t and t[0] == "}":
        stack.pop()
    elif t and t[0] == "OFFSET" and cur is not None:
        offsets[cur] = np.array(list(map(float, t[1:4])))
    elif t and t[0] == "CHANNELS":
        chans[cur] = t[2:]
    i += 1
frames = int(lines[i + 1].split()[1]); i += 3
data = np.array([list(map(float, l.split())) for l in lines[i:i + frames] if l.strip()])
J = len(joints)
# Lever: longest offset path from joint to a descendant, + shell.
length = [np.linalg.norm(o) for o in offsets]
lever = np.zeros(J)
for d in range(J):
    p, acc = parents[d], length[d]
    while p >= 0:
        lever[p] = max(lever[p], acc)
        acc += length[p]; p = parents[p]
lever_cm = lever * cm_per_unit + 3.0
eps = share * precision / lever_cm  # radians
col = 0
rv = np.zeros((frames, J, 3))
for j in range(J):
    rot = [c for c in chans[j] if c.endswith("rotation")]
    idx = [col + chans[j].index(c) for c in rot]
    order = "".join(c[0] for c in rot).upper()
    r = R.from_euler(order, data[:, idx], degrees=True).as_rotvec()
    for f in range(1, frames):  # unwrap: v or v - 2pi v/|v|, nearer the previous
        v = r[f]; n = np.linalg.norm(v)
        if n > 1e-9:
            for m in (-1, 1):
                w = v + m * 2 * np.pi * v / n
                if np.linalg.norm(w - r[f - 1]) < np.linalg.norm(r[f] - r[f - 1]):
                    r[f] = w
    rv[:, j] = r
    col += len(chans[j])
# Only the joints the codec stores as animated: those that move more than their budget.
moving = [j for j in range(J) if np.linalg.norm(rv[:, j] - rv[0, j], axis=1).max() > eps[j] * 0.02]
print(f"animated rotation tracks: {len(moving)} of {J}")
rv = rv[:, moving]; eps = eps[moving]; J = len(moving)
ks = []
for a in range(0, frames - 15, 16):
    X = rv[a:a + 16].reshape(16, 3 * J)
    Xc = X - X.mean(0)
    U, S, Vt = np.linalg.svd(Xc, full_matrices=False)
    need = None
    for k in range(0, 17):
        Y = (U[:, :k] * S[:k]) @ Vt[:k]
        res = np.linalg.norm((Xc - Y).reshape(16, J, 3), axis=2).max(0)
        if np.all(res <= eps):
            need = k; break
    ks.append(need)
ks = np.array(ks)
pays = (3 * J + 3 * J * ks + 16 * ks) < 48 * J
print(f"{path.split('/')[-1]}: {len(ks)} segments, {J} joints, budget share {share} of {precision} cm")
print("k needed (of 15): median", np.median(ks), "min", ks.min(), "max", ks.max(),
      "histogram", np.bincount(ks, minlength=17).tolist())
print(f"segments where PCA stores fewer numbers than the keys: {pays.sum()} of {len(ks)}"
      f" (needs k < {(45 * J) / (3 * J + 16):.1f})")
