"""pytest plugin: run scipy 1.17.1's own ``scipy.spatial.transform`` tests against versor.

    pytest --pyargs scipy.spatial.transform.tests -p versor_scipy_plugin

(with this directory on ``PYTHONPATH``). Before collection it replaces ``Rotation``, ``Slerp``,
``RotationSpline`` and ``RigidTransform`` in ``scipy.spatial.transform`` by versor's, makes
scipy's array-API capabilities table answer "numpy only" for versor's methods (which scipy's
decorators never registered) and turns ``lazy_xp_function`` into a no-op.

Tests that cannot pass by design are marked strict xfail, in four lists with reasons:
``SCIPY_INTERNALS`` (tests of scipy's own machinery), ``PENDING_ISSUE_16`` (features the Rust
library gains in versor issue 16; empty now that they have landed), ``LIBRARY_LIMITS``
(properties of the Rust library that a test's tolerance rejects) and ``NOT_YET`` (front-end
gaps of this package). Tests that only call scipy's private helpers pass whatever the
substitute does; they are counted separately (``PRIVATE_HELPERS``) in the summary.
"""

from __future__ import annotations

import collections
import os

import pytest

MODULES = ("test_rotation", "test_rotation_groups", "test_rotation_spline",
           "test_rigid_transform")

# Tests of scipy's internals (backend selection, private state).
SCIPY_INTERNALS = {
    "test_rotation::test_cython_backend_selection":
        "checks scipy's private `_backend` attribute (Cython vs array-API backend)",
}

# Tests needing features versor issue 16 adds to the Rust library; each name covers all of
# its parametrisations. Remove an entry when its feature lands (strict: a pass fails CI).
PENDING_ISSUE_16: dict[str, str] = {}

# Tests that fail on a property of the Rust library itself (crates/versor/src, reported to its
# maintainers, not fixable in this package); each reason says what differs and by how much.
LIBRARY_LIMITS: dict[str, str] = {}

# Front-end gaps of this package (not issue 16): to fix here.
NOT_YET: dict[str, str] = {}

# Tests that exercise only scipy's private helper functions: they pass whatever the
# substitute is, so they are not counted as versor passes.
PRIVATE_HELPERS = {
    "test_rotation_spline::test_angular_rate_to_rotvec_conversions",
    "test_rotation_spline::test_angular_rate_nonlinear_term",
    "test_rotation_spline::test_create_block_3_diagonal_matrix",
    "test_rigid_transform::test_normalize_dual_quaternion",
}

def _key(item) -> tuple[str, str]:
    mod = str(item.fspath).rsplit("/", 1)[-1].removesuffix(".py")
    return f"{mod}::{item.name}", f"{mod}::{getattr(item, 'originalname', item.name)}"


def _lookup(table: dict, keys) -> str | None:
    for k in keys:
        if k in table:
            return table[k]
    return None


def _substitute():
    import numpy as np  # noqa: F401
    import scipy.spatial.transform as sst
    import scipy._lib._array_api as aa

    import versor.transform as vt

    for name in ("Rotation", "Slerp", "RotationSpline", "RigidTransform"):
        setattr(sst, name, getattr(vt, name))

    numpy_only = dict(
        skip_backends=[], xfail_backends=[], cpu_only=False, np_only=True,
        out_of_scope=False, reason="versor: numpy only", exceptions=[],
        allow_dask_compute=False, jax_jit=True, warnings=[],
    )

    class NumpyOnly(dict):
        def __missing__(self, key):
            return numpy_only

    aa.xp_capabilities_table = NumpyOnly(aa.xp_capabilities_table)
    aa.lazy_xp_function = lambda *args, **kwargs: None


_substitute()

_categories: dict[str, str] = {}
_counts: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)


def pytest_collection_modifyitems(config, items):
    for item in items:
        keys = _key(item)
        reason = _lookup(SCIPY_INTERNALS, keys)
        cat = None
        if reason:
            cat = "xfail: scipy internals"
        if cat is None:
            reason = _lookup(PENDING_ISSUE_16, keys)
            if reason:
                cat = "xfail: pending issue 16"
        if cat is None:
            reason = _lookup(LIBRARY_LIMITS, keys)
            if reason:
                cat = "xfail: versor library limit"
        if cat is None:
            reason = _lookup(NOT_YET, keys)
            if reason:
                cat = "xfail: not yet in versor-py"
        if cat is not None:
            item.add_marker(pytest.mark.xfail(strict=True, reason=f"{cat}: {reason}"))
            _categories[item.nodeid] = cat
        elif keys[1] in PRIVATE_HELPERS or keys[0] in PRIVATE_HELPERS:
            _categories[item.nodeid] = "private helper only"


def pytest_runtest_logreport(report):
    if report.when == "call" or (report.when == "setup" and report.outcome != "passed"):
        mod = str(report.fspath).rsplit("/", 1)[-1].removesuffix(".py")
        cat = _categories.get(report.nodeid)
        if hasattr(report, "wasxfail"):
            outcome = cat or "xfailed"
        elif report.passed:
            outcome = "passed (private helper only)" if cat == "private helper only" \
                else "passed"
        elif report.skipped:
            outcome = "skipped"
        else:
            outcome = "FAILED"
        _counts[mod][outcome] += 1


def pytest_sessionfinish(session, exitstatus):
    """With ``VERSOR_MIN_PASSED="test_rotation=250,..."``, fail a session in which a module
    has fewer versor passes (private-helper passes not counted)."""
    spec = os.environ.get("VERSOR_MIN_PASSED", "")
    for part in filter(None, spec.split(",")):
        mod, _, n = part.partition("=")
        got = _counts.get(mod, {}).get("passed", 0)
        if got < int(n):
            print(f"\nversor: {mod} has {got} passes, expected at least {n}")
            session.exitstatus = 1


def pytest_terminal_summary(terminalreporter):
    tr = terminalreporter
    tr.section("versor: scipy's tests per module")
    for mod in MODULES:
        c = _counts.get(mod, {})
        parts = ", ".join(f"{v} {k}" for k, v in sorted(c.items()))
        tr.write_line(f"{mod}: {parts or 'no tests'}")
