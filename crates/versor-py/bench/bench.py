"""versor.transform against scipy.spatial.transform, interleaved, on the same inputs.

    python crates/versor-py/bench/bench.py [--write BENCHMARKS.md] [--quick] [--rows a,b]

For N = 1, 1e3 and 1e6 rotations each row is timed alternately for versor and scipy (seven
rounds, five at 1e6, the best of each kept; small N loop many calls per round), with versor
using what a user gets by default (rayon's pool: both cores here). A child process repeats
versor's 1e6 column with ``RAYON_NUM_THREADS=1`` for the single-thread figures. ``--write``
replaces the section between the ``<!-- versor-py bench -->`` markers of the given file;
``--rows`` times only the named rows (no table).

Memory references at N = 1e6 put the cheap rows in proportion: a numpy copy of the ``(N, 4)``
quaternions (32 MB read and 32 MB written, what ``inv`` and ``from_quat`` must move at least),
and a fresh ``(N, 3, 3)`` array written once (72 MB, what ``as_matrix`` must produce; the
kernel's first-touch page faults of a fresh allocation included) next to the same array
rewritten in place (no page faults).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time

import numpy as np

SIZES = [1, 1000, 1_000_000]
ROUNDS = 7
ROUNDS_1E6 = 5
KEYS = 1000
MARK_BEGIN, MARK_END = "<!-- versor-py bench -->", "<!-- /versor-py bench -->"


def cases(mod, n: int):
    """``{row: zero-argument callable}`` for module ``mod`` (scipy's or versor's
    ``transform``) at size ``n``; inputs are the same for both modules."""
    rng = np.random.default_rng(n)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    R = mod.Rotation
    r = R.from_quat(q)
    r2 = R.from_quat(rng.normal(size=(n, 4)))
    m = r.as_matrix()
    e = r.as_euler("xyz")
    v = r.as_rotvec()
    pts = rng.normal(size=(n, 3))
    keys = R.from_quat(rng.normal(size=(KEYS, 4)))
    ktimes = np.arange(KEYS, dtype=float)
    slerp = mod.Slerp(ktimes, keys)
    spline = mod.RotationSpline(ktimes, keys)
    t = np.sort(rng.uniform(0, KEYS - 1, size=n))
    nk = min(max(n, 2), 100_000)  # scipy's build at 1e6 keys takes minutes here
    sk = R.from_quat(rng.normal(size=(nk, 4)))
    stimes = np.arange(nk, dtype=float)
    b = rng.normal(size=(max(n, 2), 3))
    a = R.from_quat(q[:1]).apply(b) + 1e-3 * rng.normal(size=b.shape)
    return {
        "from_quat": lambda: R.from_quat(q),
        "as_matrix": lambda: r.as_matrix(),
        "from_matrix": lambda: R.from_matrix(m),
        "from_euler": lambda: R.from_euler("xyz", e),
        "as_euler": lambda: r.as_euler("xyz"),
        "from_rotvec": lambda: R.from_rotvec(v),
        "as_rotvec": lambda: r.as_rotvec(),
        "apply": lambda: r.apply(pts),
        "*": lambda: r * r2,
        "inv": lambda: r.inv(),
        "mean": lambda: r.mean(),
        "Slerp eval (1000 keys)": lambda: slerp(t),
        "RotationSpline build (N keys, at most 1e5)": lambda: mod.RotationSpline(stimes, sk),
        "RotationSpline eval (1000 keys)": lambda: spline(t),
        "align_vectors (N pairs)": lambda: R.align_vectors(a, b),
    }


def loops(n: int) -> int:
    return {1: 2000, 1000: 100}.get(n, 1)


def time_once(f, k: int) -> float:
    t0 = time.perf_counter()
    for _ in range(k):
        f()
    return (time.perf_counter() - t0) / k


def memory_references(n: int = 1_000_000) -> dict:
    """Best-of-rounds times of numpy operations that move as many bytes as the cheap rows."""
    q = np.random.default_rng(0).normal(size=(n, 4))
    m = np.empty((n, 3, 3))
    m.fill(0.0)
    refs = {
        "numpy copy of the (N, 4) quaternions (32 MB read, 32 MB written)": q.copy,
        "a fresh (N, 3, 3) array written once (72 MB, page faults included)":
            lambda: np.empty((n, 3, 3)).fill(1.0),
        "the same (N, 3, 3) array rewritten in place (72 MB, no page faults)":
            lambda: m.fill(1.0),
    }
    out = {}
    for name, f in refs.items():
        f()
        out[name] = min(time_once(f, 1) for _ in range(ROUNDS))
        print(f"memory reference: {name}: {out[name]:.3e} s", file=sys.stderr, flush=True)
    return out


def run(with_scipy: bool, sizes, only=None) -> dict:
    import versor.transform as vt
    if with_scipy:
        import scipy.spatial.transform as sst
    out = {}
    for n in sizes:
        vc = cases(vt, n)
        sc = cases(sst, n) if with_scipy else {}
        for row in vc:
            if only is not None and row not in only:
                continue
            k = loops(n)
            if row.startswith("RotationSpline build") and n > 1:
                k = max(1, k // 10)
            best_v = best_s = float("inf")
            vc[row]()  # warm up
            if with_scipy:
                sc[row]()
            for _ in range(ROUNDS if n < 1_000_000 else ROUNDS_1E6):
                best_v = min(best_v, time_once(vc[row], k))
                if with_scipy:
                    best_s = min(best_s, time_once(sc[row], k))
            out[f"{row}|{n}"] = (best_v, best_s if with_scipy else None)
            print(f"{row:34s} N={n:>8d} versor {best_v:.3e} s"
                  + (f"  scipy {best_s:.3e} s  ratio {best_s / best_v:6.1f}x"
                     if with_scipy else ""), file=sys.stderr, flush=True)
    return out


def fmt_t(s: float) -> str:
    if s < 1e-3:
        return f"{s * 1e6:.1f} us"
    if s < 1:
        return f"{s * 1e3:.1f} ms"
    return f"{s:.2f} s"


TARGET20 = {"from_euler", "from_matrix", "*", "Slerp eval (1000 keys)", "as_rotvec"}


def table(res: dict, single: dict) -> str:
    rows = []
    for key in res:
        row = key.split("|")[0]
        if row not in rows:
            rows.append(row)
    lines = [
        "| row | N=1 versor / scipy | ratio | N=1e3 versor / scipy | ratio | "
        "N=1e6 versor / scipy | ratio | 1e6, 1 thread: versor | ratio | target (1e6) | met |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    met_all = []
    for row in rows:
        cells = [row]
        for n in SIZES:
            v, s = res[f"{row}|{n}"]
            cells += [f"{fmt_t(v)} / {fmt_t(s)}", f"{s / v:.1f}x"]
        v1 = single.get(f"{row}|1000000", (float("nan"), None))[0]
        s6 = res[f"{row}|1000000"][1]
        cells += [fmt_t(v1), f"{s6 / v1:.1f}x"]
        target = 20 if row in TARGET20 else 3
        ratio = s6 / res[f"{row}|1000000"][0]
        v_one, s_one = res[f"{row}|1"]
        ok = ratio >= target and v_one <= s_one * 1.0
        met_all.append((row, ok, ratio, target, v_one <= s_one))
        cells += [f">= {target}x, N=1 no slower", "yes" if ok else "no"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines), met_all


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--write", help="markdown file whose marked section is replaced")
    ap.add_argument("--single-thread-child", action="store_true")
    ap.add_argument("--quick", action="store_true", help="N = 1 and 1e3 only")
    ap.add_argument("--rows", help="comma-separated rows to time (no table)")
    args = ap.parse_args()
    sizes = SIZES[:2] if args.quick else SIZES
    if args.single_thread_child:
        print(json.dumps(run(False, [1_000_000])))
        return
    if args.rows:
        run(True, sizes, set(args.rows.split(",")))
        if not args.quick:
            memory_references()
        return
    res = run(True, sizes)
    if args.quick:
        return
    refs = memory_references()
    env = dict(os.environ, RAYON_NUM_THREADS="1")
    child = subprocess.run([sys.executable, __file__, "--single-thread-child"], env=env,
                           capture_output=True, text=True, check=True)
    single = json.loads(child.stdout)
    tab, met = table(res, single)
    import numpy
    import scipy
    n_met = sum(ok for _, ok, *_ in met)
    load = os.getloadavg()[0]
    text = "\n".join([
        MARK_BEGIN,
        "## Python: versor.transform against scipy.spatial.transform",
        "",
        f"`python crates/versor-py/bench/bench.py --write BENCHMARKS.md` on this machine "
        f"({os.cpu_count()} cores shared with other builds, load average {load:.1f} at the "
        f"end of the run, Python {platform.python_version()}, "
        f"numpy {numpy.__version__}, scipy {scipy.__version__}): the same inputs, versor and "
        "scipy timed alternately, best of the rounds; versor with its default rayon pool "
        "(both cores for batches of 16384 rows and more) and, in the single-thread column, "
        "`RAYON_NUM_THREADS=1`. Ratios are scipy's time over versor's.",
        "",
        tab,
        "",
        f"Targets met: {n_met} of {len(met)} rows (at least 20x at N=1e6 for from_euler, "
        "from_matrix, `*`, the Slerp evaluation and as_rotvec, 3x for the others, and a single "
        "call no slower than scipy's). Not met: "
        + (", ".join(f"{r} ({ratio:.1f}x of {t}x{'' if one else ', N=1 slower'})"
                     for r, ok, ratio, t, one in met if not ok) or "none") + ".",
        "",
        "Memory references at N=1e6 (numpy, same run): "
        + "; ".join(f"{name}: {fmt_t(t)}" for name, t in refs.items()) + ".",
        MARK_END,
    ])
    print(text)
    if args.write:
        path = args.write
        old = open(path).read() if os.path.exists(path) else ""
        if MARK_BEGIN in old:
            a, b = old.index(MARK_BEGIN), old.index(MARK_END) + len(MARK_END)
            new = old[:a] + text + old[b:]
        else:
            new = old.rstrip("\n") + "\n\n" + text + "\n"
        open(path, "w").write(new)


if __name__ == "__main__":
    main()
