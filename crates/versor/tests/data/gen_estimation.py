#!/usr/bin/env python3
"""Generate scipy reference vectors for versor's rotation estimation (means and alignment).

What it makes (in the folder holding this script):

    estimation_mean.txt    Rotation.mean, unweighted and weighted
    estimation_align.txt   Rotation.align_vectors(a, b, weights)

Source: every expected value is computed by ``scipy.spatial.transform.Rotation``, written for
scipy 1.17.0 with numpy 2.x; the versions actually used are in the header of every file.

Conventions as in gen_reference.py: quaternions scalar-last (x y z w); "canonical" is
``as_quat(canonical=True)`` (w >= 0; when w == 0 the first non-zero component is positive).
``align_vectors(a, b)`` returns the rotation R minimising sum_i w_i |a_i - R b_i|^2.

Format: as the other files here (README.md): ``#`` comment lines, the first four naming the
generator, scipy, numpy and the columns, then free-form description lines, then one block per
``# <block name>: <description>`` line. Rows have a varying length: each starts with n, the
number of items in the set, and every number is written with ``repr(float(x))`` (shortest
round trip).

Rerun (deterministic: fixed seeds, rewrites both outputs):

    pip install scipy==1.17.0 numpy
    cd crates/versor/tests/data && python3 gen_estimation.py
"""

import math
import os

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.basename(__file__)
SEED = 20250207


def rng(offset):
    return np.random.default_rng(SEED + offset)


def fmt_row(values):
    return " ".join(repr(float(x)) for x in values)


def write_file(name, columns, blocks, description):
    lines = [
        f"# generator: {SCRIPT}",
        f"# scipy: {scipy.__version__}",
        f"# numpy: {np.__version__}",
        f"# columns: {columns}",
    ]
    lines += [f"# {d}" for d in description]
    count = 0
    for title, rows in blocks:
        lines.append(f"# {title}")
        for r in rows:
            lines.append(fmt_row(r))
            count += 1
    with open(os.path.join(HERE, name), "w") as f:
        f.write("\n".join(lines) + "\n")
    return count


def top_gap(quats, weights):
    """Relative gap between the two largest eigenvalues of sum w q q^T."""
    k = (weights[:, None] * quats).T @ quats
    vals = np.linalg.eigvalsh(k)
    return (vals[-1] - vals[-2]) / vals[-1]


def random_set(g, n, spread):
    """n rotations: uniform if spread is None, else clustered within about `spread` rad."""
    if spread is None:
        return Rotation.random(n, rng=g)
    center = Rotation.random(rng=g)
    return center * Rotation.from_rotvec(g.normal(size=(n, 3)) * spread)


def gen_mean():
    g = rng(0)
    blocks = []
    for weighted in (False, True):
        rows = []
        cases = [(n, None) for n in (1, 2, 3, 5, 10, 20)] * 3
        cases += [(n, s) for n in (2, 4, 8, 30) for s in (1e-6, 0.01, 0.3, 1.0)]
        for n, spread in cases:
            while True:
                rots = random_set(g, n, spread)
                quats = rots.as_quat()
                # Random signs: the mean must not depend on them.
                signs = g.choice([-1.0, 1.0], size=n)
                quats = quats * signs[:, None]
                if weighted:
                    w = g.uniform(0.0, 2.0, size=n)
                    if n > 2:
                        w[g.integers(n)] = 0.0  # an ignored rotation
                    if w.max() == 0.0:
                        continue
                else:
                    w = np.ones(n)
                if n == 1 or top_gap(quats, w) > 1e-2:
                    break
            r = Rotation.from_quat(quats)
            mean = r.mean(weights=w if weighted else None).as_quat(canonical=True)
            rows.append([n] + list(quats.ravel()) + list(w) + list(mean))
        name = "weighted_mean" if weighted else "mean"
        what = ("Rotation.from_quat(q).mean(weights=w)" if weighted
                else "Rotation.from_quat(q).mean() (the weights column is all ones)")
        blocks.append((f"{name}: {what}, as_quat(canonical=True)", rows))
    return write_file(
        "estimation_mean.txt",
        "n, then n quaternions x y z w (random signs), then n weights, then the mean x y z w",
        blocks,
        [
            "each set is uniform (spread none) or clustered around a random centre with",
            "rotation vectors of standard deviation 1e-6, 0.01, 0.3 or 1 rad; sets whose top two",
            "eigenvalues of sum w q q^T are within 1 percent are redrawn (the mean is then",
            "ill-conditioned); weighted sets of more than two have one zero weight",
        ],
    )


def gen_align():
    g = rng(1)
    rows = []
    cases = []
    for n in (2, 3, 4, 6, 10, 25):
        for noise in (0.0, 1e-3, 0.1, 1.0):
            for weighted in (False, True):
                cases.append((n, noise, weighted))
    for n, noise, weighted in cases:
        rot = Rotation.random(rng=g)
        b = g.normal(size=(n, 3)) * g.uniform(0.5, 3.0, size=(n, 1))
        a = rot.apply(b) + g.normal(size=(n, 3)) * noise
        w = g.uniform(0.1, 3.0, size=n) if weighted else np.ones(n)
        est, rssd = Rotation.align_vectors(a, b, weights=w)
        rows.append([n] + list(a.ravel()) + list(b.ravel()) + list(w)
                    + list(est.as_quat(canonical=True)) + [rssd])
    # Single pairs: scipy returns the shortest arc (and rssd 0, which versor does not copy).
    singles = []
    for _ in range(10):
        a = g.normal(size=3)
        b = g.normal(size=3) * 2.0
        singles.append((a, b))
    for axis in (np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0]),
                 np.array([1.0, 2.0, -3.0]) / math.sqrt(14.0)):
        singles.append((axis, -axis))            # antiparallel (scipy issue #20660)
        singles.append((axis, axis * 3.0))       # parallel
    single_rows = []
    for a, b in singles:
        est, rssd = Rotation.align_vectors(a[None, :], b[None, :])
        single_rows.append([1] + list(a) + list(b) + [1.0]
                           + list(est.as_quat(canonical=True)) + [rssd])
    return write_file(
        "estimation_align.txt",
        "n, then a (3n), b (3n), weights (n), then R as x y z w and rssd",
        [
            ("align: est, rssd = Rotation.align_vectors(a, b, weights=w); "
             "R = est.as_quat(canonical=True), a = R_true b + noise", rows),
            ("align_single: one pair (shortest arc; antiparallel and parallel pairs included); "
             "scipy reports rssd = 0 for a single pair", single_rows),
        ],
        [
            "b_i normal with random lengths in [0.5, 3], a_i = R_true b_i plus normal noise of",
            "standard deviation 0, 1e-3, 0.1 or 1, weights uniform in [0.1, 3] or all ones",
        ],
    )


def main():
    n_mean = gen_mean()
    n_align = gen_align()
    print(f"scipy {scipy.__version__}, numpy {np.__version__}")
    print(f"estimation_mean.txt: {n_mean} rows")
    print(f"estimation_align.txt: {n_align} rows")


if __name__ == "__main__":
    main()
