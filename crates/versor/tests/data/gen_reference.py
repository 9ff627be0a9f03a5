#!/usr/bin/env python3
"""Generate independent reference test vectors for the `versor` crate.

What it makes (all in the folder holding this script, see README.md there):

    quat_to_matrix.txt      quaternion -> rotation matrix (incl. non-unit inputs)
    matrix_to_quat.txt      rotation matrix -> canonical quaternion
    rotvec.txt              rotation vector <-> quaternion (incl. |v| > pi wrapping)
    euler_extr_<seq>.txt    12 extrinsic Euler sequences (xyz, ..., zyz)
    euler_intr_<SEQ>.txt    12 intrinsic Euler sequences (XYZ, ..., ZYZ)
    slerp.txt               spherical linear interpolation

Source: every expected value is computed by ``scipy.spatial.transform.Rotation``
(and ``scipy.spatial.transform.Slerp``), written for scipy 1.17.0 with numpy 2.x;
the versions actually used are written into the header of every output file.

Conventions: quaternions are scalar-last (x y z w), as scipy's default; a
"canonical" quaternion is ``as_quat(canonical=True)`` (w >= 0; when w == 0 the
first non-zero component is positive).  Matrices are row-major
(m00 m01 m02 m10 ... m22).  Euler sequences use scipy's strings: lower case =
extrinsic, upper case = intrinsic.  Angles are radians.

Format: plain text.  Lines starting with ``#`` are comments (the first four are
generator, scipy version, numpy version and column names; then free-form
description lines; then each block of rows is preceded by a line
``# <block name>`` or ``# <block name>: <description>``).  Every other line
holds whitespace-separated floats, each printed with ``repr(float(x))``
(shortest round-trip form), so parsing them gives back exactly the f64 that
scipy was given or returned.

Rerun (deterministic: fixed seeds, rewrites all outputs):

    pip install scipy==1.17.0 numpy
    cd crates/versor/tests/data && python3 gen_reference.py
"""

import math
import os
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation, Slerp

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.basename(__file__)

SEED = 20240611  # base seed; each section uses SEED + a fixed offset


def rng(offset):
    return np.random.default_rng(SEED + offset)


# --------------------------------------------------------------------------
# Input set shared by most files
# --------------------------------------------------------------------------

SPECIAL_ANGLES = [
    0.0,
    1e-15,
    1e-8,
    1e-4,
    0.5,
    1.0,
    2.0,
    math.pi - 1e-4,
    math.pi - 1e-7,
    math.pi - 1e-10,
    math.pi,
]


def _random_unit_axes(n):
    g = rng(1)
    axes = []
    for _ in range(n):
        v = g.normal(size=3)
        axes.append(v / np.linalg.norm(v))
    return axes


SPECIAL_AXES = [
    np.array([1.0, 0.0, 0.0]),
    np.array([0.0, 1.0, 0.0]),
    np.array([0.0, 0.0, 1.0]),
    np.array([-1.0, 0.0, 0.0]),
    np.array([1.0, 1.0, 1.0]) / math.sqrt(3.0),
] + _random_unit_axes(2)


def build_rotations():
    rots = list(Rotation.random(200, rng=rng(0)))
    for angle in SPECIAL_ANGLES:
        for axis in SPECIAL_AXES:
            rots.append(Rotation.from_rotvec(axis * angle))
    return rots


ROTATIONS = build_rotations()

# --------------------------------------------------------------------------
# Output helpers
# --------------------------------------------------------------------------


def fmt_row(values):
    return " ".join(repr(float(x)) for x in values)


def write_file(name, columns, blocks, extra_header=()):
    """blocks: list of (block comment or None, list of rows)."""
    lines = [
        f"# generator: {SCRIPT}",
        f"# scipy: {scipy.__version__}",
        f"# numpy: {np.__version__}",
        "# columns: " + " ".join(columns),
    ]
    lines += [f"# {h}" for h in extra_header]
    n = 0
    for comment, rows in blocks:
        if comment is not None:
            lines.append(f"# {comment}")
        for row in rows:
            assert len(row) == len(columns), (name, len(row), len(columns))
            lines.append(fmt_row(row))
            n += 1
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
    return n


def canon(r):
    return r.as_quat(canonical=True)


MATRIX_COLS = [f"m{i}{j}" for i in range(3) for j in range(3)]
QUAT_COLS = ["x", "y", "z", "w"]

# --------------------------------------------------------------------------
# 1. quat_to_matrix.txt
# --------------------------------------------------------------------------


def gen_quat_to_matrix():
    unit_rows = [list(canon(r)) + list(r.as_matrix().ravel()) for r in ROTATIONS]
    g = rng(10)
    raw_rows = []
    for _ in range(30):
        q = g.normal(size=4)
        q /= np.linalg.norm(q)
        q *= 10.0 ** g.uniform(-3.0, 3.0)
        m = Rotation.from_quat(q).as_matrix()
        raw_rows.append(list(q) + list(m.ravel()))
    return write_file(
        "quat_to_matrix.txt",
        QUAT_COLS + MATRIX_COLS,
        [
            ("unit: canonical quaternion = as_quat(canonical=True), matrix = as_matrix()",
             unit_rows),
            ("non_unit: raw quaternion (norm 1e-3..1e3, any sign) given to from_quat, "
             "matrix = from_quat(raw).as_matrix()", raw_rows),
        ],
    )


# --------------------------------------------------------------------------
# 2. matrix_to_quat.txt
# --------------------------------------------------------------------------


def gen_matrix_to_quat():
    rows = []
    for r in ROTATIONS:
        m = r.as_matrix()
        q = Rotation.from_matrix(m).as_quat(canonical=True)
        rows.append(list(m.ravel()) + list(q))
    return write_file(
        "matrix_to_quat.txt",
        MATRIX_COLS + QUAT_COLS,
        [("matrix_to_quat: q = from_matrix(m).as_quat(canonical=True), m = as_matrix() of each input", rows)],
    )


# --------------------------------------------------------------------------
# 3. rotvec.txt
# --------------------------------------------------------------------------


def gen_rotvec():
    rows = [list(r.as_rotvec()) + list(canon(r)) for r in ROTATIONS]
    g = rng(20)
    wrap = []

    def add(v):
        v = np.asarray(v, dtype=float)
        wrap.append(list(v) + list(Rotation.from_rotvec(v).as_quat(canonical=True)))

    def rand_dir():
        d = g.normal(size=3)
        return d / np.linalg.norm(d)

    for _ in range(40):  # norm in (pi, 2pi)
        add(rand_dir() * g.uniform(math.pi, 2.0 * math.pi))
    for _ in range(40):  # norm in (2pi, 8pi)
        add(rand_dir() * g.uniform(2.0 * math.pi, 8.0 * math.pi))
    for norm in [math.pi + 1e-6, 2.0 * math.pi - 1e-6, 2.0 * math.pi,
                 2.0 * math.pi + 1e-6, 3.0 * math.pi, 4.0 * math.pi, 100.0]:
        add(rand_dir() * norm)
    return write_file(
        "rotvec.txt",
        ["rx", "ry", "rz"] + QUAT_COLS,
        [
            ("as_rotvec: r = as_rotvec() (norm <= pi up to rounding), q = as_quat(canonical=True) "
             "of the same rotation (valid both directions)", rows),
            ("from_rotvec_wrapping: r = input with norm > pi, "
             "q = from_rotvec(r).as_quat(canonical=True) (from_rotvec direction only)", wrap),
        ],
    )


# --------------------------------------------------------------------------
# 4. euler_extr_<seq>.txt / euler_intr_<SEQ>.txt
# --------------------------------------------------------------------------

EULER_SEQS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
              "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
LOCK_ROWS_PER_VALUE = 5


def euler_file_name(seq):
    return f"euler_intr_{seq}.txt" if seq.isupper() else f"euler_extr_{seq}.txt"


def gen_euler(seq, offset):
    proper = seq[0].lower() == seq[2].lower()
    if proper:
        lo, hi = 0.0, math.pi
        locks = [0.0, 1e-12, 1e-6, math.pi, math.pi - 1e-12, math.pi - 1e-6]
    else:
        lo, hi = -math.pi / 2.0, math.pi / 2.0
        locks = [math.pi / 2.0, math.pi / 2.0 - 1e-12, math.pi / 2.0 - 1e-6,
                 -math.pi / 2.0, -math.pi / 2.0 + 1e-12, -math.pi / 2.0 + 1e-6]
    g = rng(100 + offset)
    triples = []
    for _ in range(100):
        triples.append([g.uniform(-math.pi, math.pi), g.uniform(lo, hi),
                        g.uniform(-math.pi, math.pi)])
    for mid in locks:
        for _ in range(LOCK_ROWS_PER_VALUE):
            triples.append([g.uniform(-math.pi, math.pi), mid,
                            g.uniform(-math.pi, math.pi)])
    from_rows = []
    for a in triples:
        a = np.array(a, dtype=float)
        q = Rotation.from_euler(seq, a).as_quat(canonical=True)
        from_rows.append(list(a) + list(q))

    as_rows = []
    n_locked = 0
    for r in ROTATIONS:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            angles = r.as_euler(seq)
        if any("Gimbal lock" in str(w.message) for w in caught):
            n_locked += 1
        as_rows.append(list(angles) + list(canon(r)))

    kind = "intrinsic" if seq.isupper() else "extrinsic"
    write_file(
        euler_file_name(seq),
        ["a", "b", "c"] + QUAT_COLS,
        [
            ("from_euler", from_rows),
            ("as_euler", as_rows),
        ],
        extra_header=[
            f"sequence: {seq} ({kind}, {'proper Euler' if proper else 'Tait-Bryan'})",
            "block 1 (from_euler): q = from_euler(seq, [a, b, c]).as_quat(canonical=True); "
            f"100 random rows, then {LOCK_ROWS_PER_VALUE} rows each with b = "
            + ", ".join(repr(x) for x in locks),
            "block 2 (as_euler): [a, b, c] = as_euler(seq), q = as_quat(canonical=True)",
            f"gimbal-lock warnings in block 2 (suppressed, rows kept): {n_locked} "
            f"of {len(ROTATIONS)} rows; there scipy sets c = 0 and does not snap b "
            "(lock test: |b - lock| <= 1e-7)",
        ],
    )
    return len(from_rows), len(as_rows), n_locked


# --------------------------------------------------------------------------
# 5. slerp.txt
# --------------------------------------------------------------------------

SLERP_TS = [0.0, 0.1, 0.25, 0.5, 0.9, 1.0]


def gen_slerp():
    g = rng(30)
    pairs = []
    r0s = Rotation.random(50, rng=g)
    r1s = Rotation.random(50, rng=g)
    for i in range(50):
        pairs.append((r0s[i], r1s[i]))
    # a few special pairs
    base = Rotation.random(rng=g)
    axis = SPECIAL_AXES[5]
    pairs.append((base, base))                                            # identical
    pairs.append((base, base * Rotation.from_rotvec(axis * 1e-8)))        # very close
    pairs.append((base, base * Rotation.from_rotvec(axis * 1e-4)))        # close
    pairs.append((base, base * Rotation.from_rotvec(axis * (math.pi - 1e-6))))  # nearly opposite
    pairs.append((Rotation.identity(), Rotation.from_rotvec([0.0, 0.0, 3.0])))

    rows = []
    for r0, r1 in pairs:
        q0, q1 = canon(r0), canon(r1)
        s = Slerp([0.0, 1.0], Rotation.from_quat([q0, q1]))
        for t in SLERP_TS:
            q = s([t]).as_quat(canonical=True)[0]
            rows.append(list(q0) + list(q1) + [t] + list(q))
    return write_file(
        "slerp.txt",
        ["x0", "y0", "z0", "w0", "x1", "y1", "z1", "w1", "t", "x", "y", "z", "w"],
        [("slerp: q = Slerp([0, 1], from_quat([q0, q1]))(t).as_quat(canonical=True); "
          "q0, q1 canonical; scipy takes the shortest arc regardless of quaternion sign",
          rows)],
    )


def main():
    counts = {}
    counts["quat_to_matrix.txt"] = gen_quat_to_matrix()
    counts["matrix_to_quat.txt"] = gen_matrix_to_quat()
    counts["rotvec.txt"] = gen_rotvec()
    locked = {}
    for i, seq in enumerate(EULER_SEQS + [s.upper() for s in EULER_SEQS]):
        nf, na, nl = gen_euler(seq, i)
        counts[euler_file_name(seq)] = nf + na
        locked[seq] = nl
    counts["slerp.txt"] = gen_slerp()
    print(f"scipy {scipy.__version__}, numpy {np.__version__}")
    for name, n in counts.items():
        print(f"{name}: {n} rows")
    print("as_euler gimbal-lock warnings per sequence:", locked)


if __name__ == "__main__":
    main()
