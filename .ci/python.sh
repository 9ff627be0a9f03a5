#!/usr/bin/env bash
# CI for the Python package crates/versor-py: a fresh virtual environment with the pinned
# test requirements, the package built from source by pip (maturin from PyPI, cargo from
# crates.io), then scipy 1.17.1's own scipy.spatial.transform tests run against versor's
# classes through the project's plugin, and the project's own Python tests.
# Runs in a fresh clone (also as root, CI=true); about 3 minutes with a warm cargo cache.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

step() { printf '\n== %s\n' "$*"; }

python=${PYTHON:-python3}
venv="$root/target/python-ci/venv"
export PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_ROOT_USER_ACTION=ignore

step "fresh virtual environment ($($python --version)) in target/python-ci/venv"
rm -rf "$venv"
"$python" -m venv "$venv"
py="$venv/bin/python"
# The build backend runs `maturin` by name.
export PATH="$venv/bin:$PATH" VIRTUAL_ENV="$venv"

step "pip install -r crates/versor-py/requirements-test.txt"
"$py" -m pip install --quiet -r crates/versor-py/requirements-test.txt

# --no-build-isolation: build with the pinned maturin just installed.
step "pip install ./crates/versor-py (maturin build from source)"
"$py" -m pip install --quiet --no-build-isolation ./crates/versor-py

# pytest outside the source tree, so `import versor` is the installed package.
work="$root/target/python-ci/run"
rm -rf "$work" && mkdir -p "$work" && cd "$work"

# Exit codes: 0 passed; 5 "no tests collected" is a failure here (the suite or the plugin
# did not load); anything else is a failure.
run_pytest() {
    local what=$1
    shift
    local rc=0
    "$py" -m pytest -p no:cacheprovider "$@" || rc=$?
    case $rc in
        0) ;;
        5) echo "error: $what collected no tests (pytest exit code 5)" >&2; exit 1 ;;
        *) echo "error: $what failed (pytest exit code $rc)" >&2; exit 1 ;;
    esac
}

step "scipy's suite against versor: pytest --pyargs scipy.spatial.transform.tests -p versor_scipy_plugin"
# The plugin fails the session if a module has fewer versor passes than these (a guard
# against a suite that silently stops exercising versor).
PYTHONPATH="$root/crates/versor-py/tests" \
VERSOR_MIN_PASSED="test_rotation=301,test_rotation_groups=232,test_rotation_spline=4,test_rigid_transform=92" \
    run_pytest "scipy's suite" -q --pyargs scipy.spatial.transform.tests -p versor_scipy_plugin

step "versor-py's own tests (side by side with scipy, bad input)"
run_pytest "versor-py's tests" -q "$root/crates/versor-py/tests"

step "versor's docstring examples: pytest --doctest-modules --pyargs versor"
run_pytest "versor's doctests" -q --doctest-modules --pyargs versor

step "python CI passed"
