#!/usr/bin/env python3
"""Generate scipy reference vectors for versor's further representations (issue 16).

What it makes (in the folder holding this script, see README.md there):

    wxyz.txt          scalar-first quaternions: as_quat(scalar_first=True)
    mrp.txt           modified Rodrigues parameters: as_mrp / from_mrp
    davenport.txt     Davenport angles: from_davenport / as_davenport, several axis sets
    groups.txt        Rotation.create_group: T, O, I, C_n and D_n about X, Y, Z
    reduce.txt        Rotation.reduce(left, right, return_indices=True)

Source: every expected value is computed by ``scipy.spatial.transform.Rotation``, written for
scipy 1.17.1 with numpy 2.4.6; the versions actually used are in the header of every file.

Conventions as in gen_reference.py: quaternions scalar-last (x y z w) unless a column says
otherwise; "canonical" is ``as_quat(canonical=True)`` (w >= 0; when w == 0 the first non-zero
component is positive). Angles are radians. The input rotations ``ROTATIONS`` are those of
gen_reference.py (imported from it): 200 random rotations, then special angles (0, tiny, near
and at pi) about seven axes.

Format: as the other files here: ``#`` comment lines, the first four naming the generator,
scipy, numpy and the columns, then free-form description lines, then one block per
``# <block name>: <description>`` line; every number written with ``repr(float(x))``.

Rerun (deterministic: fixed seeds, rewrites all outputs):

    python3 -m venv .venv && .venv/bin/pip install scipy==1.17.1 numpy==2.4.6
    cd crates/versor/tests/data && ../../../../.venv/bin/python gen_representations.py
"""

import math
import os
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

from gen_reference import ROTATIONS

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.basename(__file__)
SEED = 20261221


def rng(offset):
    return np.random.default_rng(SEED + offset)


def fmt_row(values):
    return " ".join(repr(float(x)) for x in values)


def write_file(name, columns, blocks, extra_header=()):
    """blocks: list of (block comment, list of rows); rows may vary in length if columns
    says so."""
    lines = [
        f"# generator: {SCRIPT}",
        f"# scipy: {scipy.__version__}",
        f"# numpy: {np.__version__}",
        "# columns: " + " ".join(columns),
    ]
    lines += [f"# {h}" for h in extra_header]
    n = 0
    for comment, rows in blocks:
        lines.append(f"# {comment}")
        for row in rows:
            lines.append(fmt_row(row))
            n += 1
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
    return n


def canon(r):
    return r.as_quat(canonical=True)


# --------------------------------------------------------------------------
# wxyz.txt
# --------------------------------------------------------------------------


def gen_wxyz():
    rows = []
    for r in ROTATIONS:
        rows.append(list(canon(r)) + list(r.as_quat(canonical=True, scalar_first=True)))
    return write_file(
        "wxyz.txt",
        ["x", "y", "z", "w", "qw", "qx", "qy", "qz"],
        [("wxyz: as_quat(canonical=True) and as_quat(canonical=True, scalar_first=True)", rows)],
    )


# --------------------------------------------------------------------------
# mrp.txt
# --------------------------------------------------------------------------


def gen_mrp():
    as_rows = [list(canon(r)) + list(r.as_mrp()) for r in ROTATIONS]
    g = rng(1)
    from_rows = []
    for k in range(100):
        d = g.normal(size=3)
        d /= np.linalg.norm(d)
        # |p| in (0, 3): canonical and shadow parameters.
        p = d * (3.0 * g.uniform() if k % 2 else g.uniform())
        from_rows.append(list(Rotation.from_mrp(p).as_quat(canonical=True)) + list(p))
    for p in [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.6, 0.0, -0.8],
              [1e-9, 2e-9, -3e-9], [1e6, -2e6, 3e6], [0.0, 0.0, 1.0 + 1e-12]]:
        from_rows.append(list(Rotation.from_mrp(p).as_quat(canonical=True)) + list(p))
    return write_file(
        "mrp.txt",
        ["x", "y", "z", "w", "px", "py", "pz"],
        [
            ("as_mrp: q = as_quat(canonical=True), p = as_mrp() (|p| <= 1; at w = 0 scipy keeps "
             "the sign of its stored quaternion)", as_rows),
            ("from_mrp: q = from_mrp(p).as_quat(canonical=True) for |p| up to 3 (shadow set "
             "included) and special vectors", from_rows),
        ],
    )


# --------------------------------------------------------------------------
# davenport.txt
# --------------------------------------------------------------------------

R2 = 1.0 / math.sqrt(2.0)
DAVENPORT_AXES = [
    ("extrinsic", [[1, 0, 0], [0, 1, 0], [0, 0, 1]]),
    ("intrinsic", [[0, 0, 1], [1, 0, 0], [0, 0, 1]]),
    # A tilted third axis.
    ("extrinsic", [[1, 0, 0], [0, 1, 0], [R2, 0, R2]]),
    ("intrinsic", [[1, 0, 0], [0, 1, 0], [R2, 0, R2]]),
    # A skewed first axis.
    ("extrinsic", [[0.6, 0, -0.8], [0, 1, 0], [0, 0, 1]]),
    ("intrinsic", [[0.6, 0, -0.8], [0, 1, 0], [0, 0, 1]]),
    # Signed and general axes.
    ("extrinsic", [[0, -1, 0], [1, 0, 0], [0, 0.28, 0.96]]),
    ("intrinsic", [[0, 0.28, 0.96], [1, 0, 0], [0, 0, -1]]),
]


def gen_davenport():
    g = rng(2)
    as_rows, from_rows = [], []
    for order, axes in DAVENPORT_AXES:
        axes = np.array(axes, dtype=float)
        head = [0.0 if order == "extrinsic" else 1.0] + list(axes.ravel())
        for r in ROTATIONS:
            a = r.as_davenport(axes, order, suppress_warnings=True)
            as_rows.append(head + list(canon(r)) + list(a))
        for _ in range(60):
            a = [g.uniform(-math.pi, math.pi), g.uniform(-math.pi, math.pi),
                 g.uniform(-math.pi, math.pi)]
            q = Rotation.from_davenport(axes, order, a).as_quat(canonical=True)
            from_rows.append(head + list(q) + a)
    return write_file(
        "davenport.txt",
        ["frame", "e1x", "e1y", "e1z", "e2x", "e2y", "e2z", "e3x", "e3y", "e3z",
         "x", "y", "z", "w", "a", "b", "c"],
        [
            ("as_davenport: a b c = as_davenport(axes, order, suppress_warnings=True) of each "
             "ROTATIONS element (frame 0 extrinsic, 1 intrinsic; 8 axis sets, the axes as "
             "given, scipy normalises them)", as_rows),
            ("from_davenport: q = from_davenport(axes, order, [a, b, c]).as_quat(canonical=True) "
             "for 60 random triples in [-pi, pi] per axis set", from_rows),
        ],
    )


# --------------------------------------------------------------------------
# groups.txt and reduce.txt
# --------------------------------------------------------------------------

GROUPS = ["T", "O", "I"] + [f"{k}{n}" for k in "CD" for n in [1, 2, 3, 4, 5, 6, 7, 12]]


def group_blocks():
    for name in GROUPS:
        axes = ["Z"] if name in ["T", "O", "I"] else ["X", "Y", "Z"]
        for axis in axes:
            yield f"{name}_{axis}", Rotation.create_group(name, axis)


def gen_groups():
    blocks = []
    for label, g in group_blocks():
        blocks.append((f"{label}: create_group({label.split('_')[0]!r}, {label.split('_')[1]!r}).as_quat(), in scipy's order", list(g.as_quat())))
    return write_file(
        "groups.txt",
        ["x", "y", "z", "w"],
        blocks,
        extra_header=["one block per group NAME_AXIS (T, O, I only with Z: the axis is ignored)"],
    )


REDUCE_PAIRS = [("O", "Z", "C1", "Z"), ("C1", "Z", "O", "Z"), ("O", "Z", "O", "Z"),
                ("I", "Z", "T", "Z"), ("D6", "X", "C4", "Y"), ("T", "Z", "D3", "Z")]


def gen_reduce():
    g = rng(3)
    blocks = []
    for ln, la, rn, ra in REDUCE_PAIRS:
        left = Rotation.create_group(ln, la)
        right = Rotation.create_group(rn, ra)
        rows = []
        ps = list(Rotation.random(40, rng=g)) + [ROTATIONS[i] for i in range(200, 277, 7)]
        for p in ps:
            red, li, ri = p.reduce(left, right, return_indices=True)
            rows.append(list(canon(p)) + [float(np.ravel(li)[0]), float(np.ravel(ri)[0])] + list(canon(red)))
        blocks.append((f"{ln}_{la}_{rn}_{ra}: p.reduce(create_group({ln!r}, {la!r}), "
                       f"create_group({rn!r}, {ra!r}), return_indices=True) for 40 random "
                       "and 11 special p", rows))
    return write_file(
        "reduce.txt",
        ["x", "y", "z", "w", "left", "right", "rx", "ry", "rz", "rw"],
        blocks,
        extra_header=["p canonical, left and right indices into the groups of groups.txt, "
                      "reduced rotation canonical"],
    )


# --------------------------------------------------------------------------
# estimation_primary.txt
# --------------------------------------------------------------------------


def gen_primary():
    g = rng(4)
    prim, sens = [], []
    for k in range(60):
        n = [1, 2, 3, 5, 8][k % 5]
        r = Rotation.random(rng=g)
        b = g.normal(size=(n, 3))
        a = r.apply(b) + 0.05 * g.normal(size=(n, 3))
        if k % 10 == 3:
            a[0] = -b[0]  # antiparallel primary
        w = g.uniform(0.1, 2.0, size=n)
        wi = w.copy()
        wi[0] = np.inf
        q, rssd = Rotation.align_vectors(a, b, weights=wi)
        prim.append([n] + list(a.ravel()) + list(b.ravel()) + list(w[1:]) + list(canon(q)) + [rssd])
        if n >= 2:
            q, rssd, s = Rotation.align_vectors(a, b, weights=w, return_sensitivity=True)
            sens.append([n] + list(a.ravel()) + list(b.ravel()) + list(w) + list(canon(q)) + [rssd] + list(s.ravel()))
    return write_file(
        "estimation_primary.txt",
        ["n", "a(3n)", "b(3n)", "weights", "x", "y", "z", "w", "rssd", "[S(9)]"],
        [
            ("primary: align_vectors(a, b, weights=[inf, w1, ...]): row n, a, b, the n - 1 "
             "finite weights, canonical q, rssd (every 10th from k = 3 has a antiparallel "
             "primary)", prim),
            ("sensitivity: align_vectors(a, b, weights, return_sensitivity=True): row n, a, b, "
             "the n weights, canonical q, rssd, S row-major", sens),
        ],
    )


# --------------------------------------------------------------------------
# interp_spline_extrapolate.txt
# --------------------------------------------------------------------------


def gen_spline_extrapolate():
    from scipy.spatial.transform import RotationSpline
    g = rng(5)
    blocks = []
    for k, n in enumerate([2, 3, 5, 8]):
        times = np.cumsum(g.uniform(0.5, 1.5, size=n)) - 1.0
        # Gentle steps (up to 0.6 rad), where scipy's 10 fixed-point passes converge.
        rots = [Rotation.identity()]
        for _ in range(n - 1):
            rots.append(rots[-1] * Rotation.from_rotvec(0.35 * g.normal(size=3)))
        rots = Rotation.concatenate(rots)
        spline = RotationSpline(times, rots)
        rows = [[0.0, t] + list(q) for t, q in zip(times, rots.as_quat(canonical=True))]
        span = times[-1] - times[0]
        ts = [times[0] - 0.7 * span, times[0] - 0.1, times[0] - 1e-9,
              times[-1] + 1e-9, times[-1] + 0.1, times[-1] + 0.7 * span]
        for t in ts:
            q = spline(t).as_quat(canonical=True)
            rows.append([1.0, t] + list(q) + list(spline(t, 1)) + list(spline(t, 2)))
        blocks.append((f"track{k}: {n} keys (0 t x y z w), samples outside the key times "
                       "(1 t x y z w wx wy wz ax ay az): spline(t), spline(t, 1), spline(t, 2)",
                       rows))
    return write_file(
        "interp_spline_extrapolate.txt",
        ["kind", "t", "x", "y", "z", "w", "[wx", "wy", "wz", "ax", "ay", "az]"],
        blocks,
        extra_header=["RotationSpline evaluated outside its times: scipy continues the end "
                      "polynomials (PPoly extrapolate=True); rates are body-frame"],
    )


def main():
    counts = {}
    counts["wxyz.txt"] = gen_wxyz()
    counts["mrp.txt"] = gen_mrp()
    counts["davenport.txt"] = gen_davenport()
    counts["groups.txt"] = gen_groups()
    counts["reduce.txt"] = gen_reduce()
    counts["estimation_primary.txt"] = gen_primary()
    counts["interp_spline_extrapolate.txt"] = gen_spline_extrapolate()
    print(f"scipy {scipy.__version__}, numpy {np.__version__}")
    for name, n in counts.items():
        print(f"{name}: {n} rows")


if __name__ == "__main__":
    main()
