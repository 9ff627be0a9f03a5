"""Where versor and scipy differ by more than 4e-15, versor is the accurate one: measured
against an mpmath reference (50 significant digits).

- Euler angles near gimbal lock: scipy snaps to lock within 1e-7 of the middle angle (third
  angle zero), so its angles miss the rotation by up to the distance to lock; versor's
  reproduce it to an ulp or two.
- ``align_vectors``'s rssd: scipy's comes from ``sum(w (|a|^2 + |b|^2)) - 2 sum(s)``, which
  cancels for good fits; versor's is the residual itself.

The measured errors are summarised in the README's Python section.
"""

import mpmath
import numpy as np
import pytest
import scipy.spatial.transform as sst

import versor.transform as vt

mpmath.mp.dps = 50


def mp_quat_from_euler(seq, angles):
    """The rotation of Euler angles in exact arithmetic (mpmath), as (x, y, z, w)."""
    extrinsic = seq.islower()
    q = [mpmath.mpf(0)] * 3 + [mpmath.mpf(1)]

    def mul(p, r):
        px, py, pz, pw = p
        rx, ry, rz, rw = r
        return [pw * rx + rw * px + py * rz - pz * ry,
                pw * ry + rw * py + pz * rx - px * rz,
                pw * rz + rw * pz + px * ry - py * rx,
                pw * rw - px * rx - py * ry - pz * rz]

    for ax, ang in zip(seq.lower(), angles):
        h = mpmath.mpf(float(ang)) / 2
        e = [mpmath.mpf(0)] * 3 + [mpmath.cos(h)]
        e["xyz".index(ax)] = mpmath.sin(h)
        q = mul(e, q) if extrinsic else mul(q, e)
    return q


def mp_angle_between(q, p):
    """Rotation angle between quaternion ``q`` (mpmath) and float quaternion ``p``."""
    p = [mpmath.mpf(float(c)) for c in p]
    n = mpmath.sqrt(sum(c * c for c in p))
    p = [c / n for c in p]
    d = abs(sum(a * b for a, b in zip(q, p)))
    d = min(d, mpmath.mpf(1))
    s = mpmath.sqrt(sum((a - b) ** 2 for a, b in zip(q, p)) if sum(a * b for a, b in zip(q, p)) >= 0
                    else sum((a + b) ** 2 for a, b in zip(q, p)))
    return float(4 * mpmath.asin(s / 2))


@pytest.mark.parametrize("seq", ["xyz", "ZYX", "zxz", "XYX"])
@pytest.mark.parametrize("offset", [1e-8, 1e-10, 3e-12])
def test_euler_near_gimbal_lock_versor_exact(seq, offset):
    proper = seq[0] == seq[2]
    mid = offset if proper else np.pi / 2 - offset
    angles = [0.7, mid, -0.4]
    q = mp_quat_from_euler(seq, angles)
    qf = np.array([float(c) for c in q])
    errs = {}
    for name, mod in (("versor", vt), ("scipy", sst)):
        with pytest.warns(UserWarning, match="Gimbal lock"):
            e = mod.Rotation.from_quat(qf).as_euler(seq)
        errs[name] = mp_angle_between(mp_quat_from_euler(seq, e), qf)
    assert errs["versor"] < 1e-15, errs
    # scipy's angles are off by about the distance to lock (the outer angles' split).
    assert errs["scipy"] > 0.1 * offset, errs


def test_align_vectors_rssd_exact():
    rng = np.random.default_rng(0)
    b = rng.normal(size=(50, 3))
    r = sst.Rotation.random(rng=rng)
    a = r.apply(b) + 1e-6 * rng.normal(size=b.shape)
    rv, rssd_v = vt.Rotation.align_vectors(a, b)
    _, rssd_s = sst.Rotation.align_vectors(a, b)
    # The residual of versor's rotation, exactly.
    qv = rv.as_quat()
    mat = [[mpmath.mpf(float(x)) for x in row] for row in vt.Rotation.from_quat(qv).as_matrix()]
    ssd = mpmath.mpf(0)
    for ai, bi in zip(a, b):
        for k in range(3):
            d = mpmath.mpf(float(ai[k])) - sum(mat[k][j] * mpmath.mpf(float(bi[j]))
                                               for j in range(3))
            ssd += d * d
    exact = float(mpmath.sqrt(ssd))
    assert abs(rssd_v - exact) / exact < 1e-9
    assert abs(rssd_s - exact) / exact > abs(rssd_v - exact) / exact
