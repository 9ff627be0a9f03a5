"""Reference vectors for keyframe interpolation, made with scipy's Slerp and RotationSpline.

Source: scipy.spatial.transform.Slerp and RotationSpline (scipy 1.17.0, numpy 2.x), an
implementation independent of versor. Writes `interp_slerp.txt`, `interp_spline.txt` and `interp_spline_converged.txt` in this
folder (`interp_spline.txt` with scipy's defaults, `interp_spline_converged.txt` with its
fixed-point iteration run to convergence: MAX_ITER = 200, TOL = 1e-13). Rerun with `python3 gen_interpolation.py` (deterministic: fixed seed).

Keyframes: several tracks with uneven, strictly increasing times; random rotations, plus a
track with large steps (near half turns between neighbours) and one with tiny steps.

Format: `#` lines are comments; a `# trackN` line opens a block; inside a block, lines
`k t x y z w` are keyframes (k = 0) and lines `s t x y z w wx wy wz ax ay az` are samples
(s = 1): the interpolated quaternion (canonical, w >= 0) and, for the spline, scipy's angular
rate and acceleration (`spline(t, 1)`, `spline(t, 2)`: body frame, radians per unit time).
"""
import numpy as np
import scipy
from scipy.spatial.transform import Rotation, RotationSpline, Slerp

rng = np.random.default_rng(20261212)


def tracks():
    out = []
    for n in [2, 3, 5, 8, 12]:
        dt = rng.uniform(0.2, 2.0, n - 1)
        times = np.concatenate([[rng.uniform(-1, 1)], dt]).cumsum()
        out.append((times, Rotation.random(n, random_state=rng)))
    # Large steps: neighbours close to half a turn apart.
    n = 6
    times = np.arange(n) * 0.7
    rv = [np.zeros(3)]
    for _ in range(n - 1):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        rv.append(axis * rng.uniform(2.6, 3.1))
    rots = [Rotation.identity()]
    for r in rv[1:]:
        rots.append(rots[-1] * Rotation.from_rotvec(r))
    out.append((times, Rotation.concatenate(rots)))
    # Tiny steps.
    n = 7
    times = np.cumsum(rng.uniform(0.5, 1.5, n))
    base = Rotation.random(random_state=rng)
    rots = [base * Rotation.from_rotvec(rng.normal(size=3) * 1e-5) for _ in range(n)]
    out.append((times, Rotation.concatenate(rots)))
    return out


def canon(q):
    q = np.array(q, dtype=float)
    return -q if q[3] < 0 or (q[3] == 0 and q[np.nonzero(q)[0][0]] < 0) else q


def fmt(v):
    return " ".join(repr(float(x)) for x in v)


def write(name, with_rates, converged=False):
    header = [
        f"# generator: gen_interpolation.py",
        f"# scipy: {scipy.__version__}",
        f"# numpy: {np.__version__}",
        "# columns: keyframes `0 t x y z w`; samples `1 t x y z w"
        + (" wx wy wz ax ay az` (body-frame rate and acceleration)" if with_rates else "`"),
    ]
    lines = header[:]
    for n, (times, rots) in enumerate(tracks()):
        lines.append(f"# track{n}")
        for t, q in zip(times, rots.as_quat()):
            lines.append("0 " + fmt([t, *q]))
        samples = np.concatenate([times, np.linspace(times[0], times[-1], 23)[1:-1]])
        samples.sort()
        if with_rates:
            if converged:
                # scipy stops its fixed-point iteration after 10 passes at 1e-9; let it run to
                # convergence for the reference that checks versor's converged spline.
                RotationSpline.MAX_ITER, RotationSpline.TOL = 200, 1e-13
            else:
                RotationSpline.MAX_ITER, RotationSpline.TOL = 10, 1e-9
            spline = RotationSpline(times, rots)
            qs = spline(samples).as_quat()
            w = spline(samples, 1)
            a = spline(samples, 2)
            for t, q, wi, ai in zip(samples, qs, w, a):
                lines.append("1 " + fmt([t, *canon(q), *wi, *ai]))
        else:
            slerp = Slerp(times, rots)
            for t, q in zip(samples, slerp(samples).as_quat()):
                lines.append("1 " + fmt([t, *canon(q)]))
    with open(name, "w") as f:
        f.write("\n".join(lines) + "\n")


write("interp_slerp.txt", with_rates=False)
write("interp_spline.txt", with_rates=True)
write("interp_spline_converged.txt", with_rates=True, converged=True)
