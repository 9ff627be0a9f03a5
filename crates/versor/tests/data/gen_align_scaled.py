#!/usr/bin/env python3
"""Generate mpmath references for Wahba's problem with badly scaled weights.

What it makes (in the folder holding this script):

    estimation_align_scaled.txt   the optimal rotation of sum_i w_i |a_i - R b_i|^2 when one
                                  weight exceeds the others by 1e10, 1e15 or 1e300

Source: computed with mpmath alone (no scipy: scipy's own answer loses digits at these ratios),
at 400 significant digits, from the float64 inputs exactly as written. The attitude profile
matrix B = sum_i w_i a_i b_i^T is formed exactly at that precision, its SVD B = U S V^T taken
with mpmath.svd_r, and R = U diag(1, 1, det U det V) V^T (Markley 1988, "Attitude
determination using vector observations and the singular value decomposition", J. Astronaut.
Sci. 36(3), eq. 8 and its determinant correction). The quaternion is read from R with
Shepperd's method in mpmath and rounded to float64 once; rssd = sqrt(sum w |a - R b|^2) is
computed with the unrounded R.

Format: as estimation_align.txt (README.md): ``#`` comment lines, the first four naming the
generator, the mpmath version and precision, and the columns, then one block per
``# <block name>: <description>`` line. Each row is n, a (3n), b (3n), weights (n), the
canonical quaternion x y z w (w >= 0) and rssd, every number written with ``repr(float(x))``.

Rerun (deterministic: fixed seed):

    pip install mpmath==1.4.1 numpy
    cd crates/versor/tests/data && python3 gen_align_scaled.py
"""

import os

import mpmath
import numpy as np
from mpmath import mp, mpf

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.basename(__file__)
SEED = 20261221
mp.dps = 400


def random_rotation(g):
    """A float64 rotation matrix from a normalised Gaussian quaternion (x y z w)."""
    q = g.normal(size=4)
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def reference(a, b, w):
    """Canonical quaternion (x y z w) and rssd of the optimum, in mpmath."""
    n = len(w)
    bm = mpmath.zeros(3, 3)
    for i in range(n):
        for r in range(3):
            for c in range(3):
                bm[r, c] += mpf(w[i]) * mpf(a[i][r]) * mpf(b[i][c])
    u, _, vt = mpmath.svd_r(bm)
    d = mpmath.det(u) * mpmath.det(vt)
    rot = u * mpmath.diag([1, 1, d]) * vt
    # Shepperd: the largest of 4 w^2, 4 x^2, 4 y^2, 4 z^2 picks the stable formula.
    tr = rot[0, 0] + rot[1, 1] + rot[2, 2]
    cands = [tr, rot[0, 0], rot[1, 1], rot[2, 2]]
    k = max(range(4), key=lambda i: cands[i])
    if k == 0:
        s = mpmath.sqrt(1 + tr) * 2
        q = [(rot[2, 1] - rot[1, 2]) / s, (rot[0, 2] - rot[2, 0]) / s,
             (rot[1, 0] - rot[0, 1]) / s, s / 4]
    else:
        i = k - 1
        j, m = (i + 1) % 3, (i + 2) % 3
        s = mpmath.sqrt(1 + rot[i, i] - rot[j, j] - rot[m, m]) * 2
        q = [0, 0, 0, (rot[m, j] - rot[j, m]) / s]
        q[i] = s / 4
        q[j] = (rot[j, i] + rot[i, j]) / s
        q[m] = (rot[m, i] + rot[i, m]) / s
    norm = mpmath.sqrt(sum(x * x for x in q))
    q = [x / norm for x in q]
    if q[3] < 0 or (q[3] == 0 and next(x for x in q if x != 0) < 0):
        q = [-x for x in q]
    ssd = mpf(0)
    for i in range(n):
        for r in range(3):
            e = mpf(a[i][r]) - sum(rot[r, c] * mpf(b[i][c]) for c in range(3))
            ssd += mpf(w[i]) * e * e
    return q, mpmath.sqrt(ssd)


def rows_for(ratio, g):
    rows = []
    for k in range(12):
        n = [2, 2, 3, 5][k % 4]
        rot = random_rotation(g)
        b = g.normal(size=(n, 3)) * g.uniform(0.5, 3.0, size=(n, 1))
        noise = [0.0, 1e-3, 0.1][k % 3]
        a = b @ rot.T + noise * g.normal(size=(n, 3))
        w = g.uniform(0.1, 3.0, size=n)
        w[k % n] *= ratio
        if k == 11:
            # scipy's test_align_vectors_antiparallel: a near half turn about z, heavy first pair.
            a = np.array([[np.cos(1e-4), np.sin(1e-4), 0.0], [0.0, 1.0, 0.0]])
            b = np.array([[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
            w = np.array([ratio, 1.0])
            n = 2
        q, rssd = reference(a, b, w)
        rows.append([n, *a.ravel(), *b.ravel(), *w, *q, rssd])
    return rows


def main():
    g = np.random.default_rng(SEED)
    lines = [
        f"# generator: {SCRIPT}",
        f"# mpmath: {mpmath.__version__} at {mp.dps} digits",
        f"# numpy: {np.__version__}",
        "# columns: n, then a (3n), b (3n), weights (n), then R as x y z w and rssd",
        "# b_i normal with lengths in [0.5, 3], a_i = R_true b_i plus normal noise of standard",
        "# deviation 0, 1e-3 or 0.1, weights uniform in [0.1, 3] with one of them multiplied",
        "# by the ratio; the last row of each block is scipy's antiparallel test case",
    ]
    count = 0
    for name, ratio in [("ratio_1e10", 1e10), ("ratio_1e15", 1e15), ("ratio_1e300", 1e300)]:
        lines.append(f"# {name}: one weight {ratio:g} times the others; mpmath SVD optimum")
        for r in rows_for(ratio, g):
            lines.append(" ".join(repr(float(x)) for x in r))
            count += 1
    with open(os.path.join(HERE, "estimation_align_scaled.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"estimation_align_scaled.txt: {count} rows")


if __name__ == "__main__":
    main()
