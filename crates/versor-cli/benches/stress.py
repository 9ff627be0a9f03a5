"""The `versor` command under stress: throughput and peak memory of long streams.

    cargo build --release -p versor-cli
    python3 crates/versor-cli/benches/stress.py [--bin target/release/versor] [--write BENCHMARKS.md]

A benchmark, not a test (timings on a shared machine are no pass/fail criterion for CI):

- ``versor convert --from euler:ZYX --to quat`` on 1e5, 1e6 and 1e7 lines, each run its own
  process: wall time, CPU time (user + system), lines per second, and the child's peak resident
  set size (``VmHWM`` of /proc/PID/status, read before the child exits; see ``run``). Flat memory
  means the peak RSS does not grow with the number of lines.
- ``versor interpolate`` over 1e6 keyframes, 1000 requested times, for ``slerp`` and
  ``spline``: wall and CPU time and peak RSS, against the budget ``BUDGET`` below.

The input is generated here (a fixed seed; standard library only) and streamed through a pipe
from a thread, and the output is read back and its lines counted, so every input line is
checked to have produced one output line. ``--write FILE`` replaces the section between the
``<!-- cli stress -->`` markers of FILE. Exit status 1 if a run fails or a budget is exceeded.
"""

from __future__ import annotations

import argparse
import os
import platform
import random
import subprocess
import sys
import threading
import time

MARK_BEGIN, MARK_END = "<!-- cli stress -->", "<!-- /cli stress -->"
BLOCK_LINES = 100_000
# More lines than the child's 64 KiB output buffer holds (a quaternion line has 40-80 bytes).
OUT_BUFFER_LINES = 2000
STREAM_SIZES = (100_000, 1_000_000, 10_000_000)
KEYFRAMES = 1_000_000
# Enough requested times that the output (about 90 bytes a line) overfills a pipe buffer.
AT_TIMES = 5000
# The budget of `versor interpolate` over a million keyframes, per method: seconds of CPU
# time (user + system: wall time on a shared machine measures the other work too, and here
# includes the pause that samples the peak RSS), and MiB of peak RSS. The keyframes are held
# in memory (a `KeyframeTrack` stores 8 + 32 bytes per key, plus the slack of the growing
# vectors it is read into); the spline fit adds per key its rotation vector, two Jacobians,
# the block-tridiagonal system and the cubic's coefficients, about 500 bytes. The budget is
# that storage with some headroom: memory is linear in the keyframes, and nothing else grows.
BUDGET = {"slerp": (5.0, 128.0), "spline": (20.0, 640.0)}
# The budget of a convert stream: peak RSS (MiB) at every size, and the largest ratio of the
# 1e7-line peak to the 1e5-line peak (flat memory).
STREAM_RSS_MIB, STREAM_RSS_GROWTH = 16.0, 1.25


def euler_block(rng: random.Random) -> bytes:
    """BLOCK_LINES lines of ZYX Euler angles in radians, as a script would write them."""
    lines = []
    for _ in range(BLOCK_LINES):
        a, b, c = rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3)
        lines.append(f"{a!r} {b!r} {c!r}\n")
    return "".join(lines).encode()


def keyframes(rng: random.Random) -> bytes:
    """KEYFRAMES lines `t x y z w`: unit quaternions turning a little from key to key."""
    lines = []
    x, y, z, w = 0.0, 0.0, 0.0, 1.0
    for i in range(KEYFRAMES):
        # A random small step, composed and renormalised.
        dx, dy, dz = (rng.uniform(-0.05, 0.05) for _ in range(3))
        x, y, z, w = (
            w * dx + x + y * dz - z * dy,
            w * dy + y + z * dx - x * dz,
            w * dz + z + x * dy - y * dx,
            w - x * dx - y * dy - z * dz,
        )
        n = (x * x + y * y + z * z + w * w) ** 0.5
        x, y, z, w = x / n, y / n, z / n, w / n
        lines.append(f"{i * 0.01!r} {x!r} {y!r} {z!r} {w!r}\n")
    return "".join(lines).encode()


def hwm_mib(pid: int) -> float:
    """The peak resident set size of process `pid` since its exec (`VmHWM`), in MiB."""
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmHWM in /proc/PID/status")


def run(args: list[str], chunks, repeat: int, expect: int, hold_stdin: bool) -> dict:
    """Runs `args` with `chunks` written `repeat` times to its stdin and `expect` output
    lines; returns its exit status, output line count, stderr, wall and CPU seconds and peak
    RSS (MiB).

    The peak RSS is read from /proc while the child cannot have exited yet: with `hold_stdin`
    (a stream) once all output lines but the child's last buffer of them have arrived,
    before its stdin is closed;
    otherwise (a command that reads all input first) while its output, larger than a pipe
    buffer, is not yet being read, once its peak has stopped growing. (`ru_maxrss` from
    `wait4` would also count this script's memory, which the child inherits at the fork.)"""
    start = time.perf_counter()
    p = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    count = [0]
    err = []
    peak = [0.0]
    all_out = threading.Event()
    sampled = threading.Event()

    def feed():
        try:
            for _ in range(repeat):
                for c in chunks:
                    p.stdin.write(c)
            p.stdin.flush()
            if hold_stdin:
                all_out.wait()
                peak[0] = hwm_mib(p.pid)
                sampled.set()
            p.stdin.close()
        except BrokenPipeError:
            sampled.set()

    def drain():
        if not hold_stdin:
            # Wait until the child's peak is stable for a second: it is then blocked writing
            # its output to the full pipe.
            last, stable = -1.0, 0
            while stable < 10 and p.poll() is None:
                now = hwm_mib(p.pid)
                stable = stable + 1 if now == last else 0
                last = now
                time.sleep(0.1)
            peak[0] = last
        while block := p.stdout.read(1 << 16):
            count[0] += block.count(b"\n")
            # The child writes through a 64 KiB buffer: its last lines come only at exit.
            if count[0] >= expect - OUT_BUFFER_LINES:
                all_out.set()
        all_out.set()

    threads = [threading.Thread(target=feed), threading.Thread(target=drain),
               threading.Thread(target=lambda: err.append(p.stderr.read()))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - start
    p.returncode = os.waitstatus_to_exitcode(status)
    return {
        "code": p.returncode,
        "lines": count[0],
        "stderr": err[0].decode(errors="replace"),
        "wall": wall,
        "cpu": usage.ru_utime + usage.ru_stime,
        "rss": peak[0],
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default="target/release/versor")
    ap.add_argument("--write", help="markdown file whose marked section is replaced")
    opts = ap.parse_args()
    rng = random.Random(20)
    failures = []

    block = euler_block(rng)
    stream_rows = []
    for n in STREAM_SIZES:
        r = run([opts.bin, "convert", "--from", "euler:ZYX", "--to", "quat"], [block],
                n // BLOCK_LINES, n, hold_stdin=True)
        if r["code"] != 0 or r["lines"] != n:
            failures.append(f"convert {n}: exit {r['code']}, {r['lines']} lines, {r['stderr']!r}")
        stream_rows.append((n, r))
        print(f"convert {n:>10} lines: {r['wall']:.2f} s wall, {r['cpu']:.2f} s CPU, "
              f"{n / r['wall'] / 1e6:.2f} M lines/s, peak RSS {r['rss']:.1f} MiB", flush=True)
    peaks = [r["rss"] for _, r in stream_rows]
    growth = peaks[-1] / peaks[0]
    if max(peaks) > STREAM_RSS_MIB or growth > STREAM_RSS_GROWTH:
        failures.append(f"convert memory not flat: peaks {peaks} MiB")

    keys = keyframes(rng)
    end = (KEYFRAMES - 1) * 0.01
    at = ",".join(repr(end * (i + 0.5) / AT_TIMES) for i in range(AT_TIMES))
    interp_rows = []
    for method in BUDGET:
        r = run([opts.bin, "interpolate", "--method", method, "--at", at], [keys], 1, AT_TIMES,
                hold_stdin=False)
        if r["code"] != 0 or r["lines"] != AT_TIMES:
            failures.append(f"interpolate {method}: exit {r['code']}, {r['lines']} lines, {r['stderr']!r}")
        secs, mib = BUDGET[method]
        ok = r["cpu"] <= secs and r["rss"] <= mib
        if not ok:
            failures.append(f"interpolate {method} over budget: {r['wall']:.2f} s, {r['rss']:.1f} MiB")
        interp_rows.append((method, r, ok))
        print(f"interpolate {method} over {KEYFRAMES} keys: {r['wall']:.2f} s wall, "
              f"{r['cpu']:.2f} s CPU, peak RSS {r['rss']:.1f} MiB (budget {secs} s CPU, {mib} MiB)", flush=True)

    if opts.write:
        load = os.getloadavg()[0]
        text = [
            MARK_BEGIN,
            "",
            f"`python3 crates/versor-cli/benches/stress.py --write BENCHMARKS.md` on "
            f"{time.strftime('%Y-%m-%d')}, release build, {platform.machine()} with "
            f"{os.cpu_count()} logical cores shared with other work (load average {load:.1f} "
            "at the end). The input comes through a pipe from the script and the output is read "
            "back and counted; peak RSS is the child's `VmHWM` (/proc/PID/status) read before it "
            "exits. Wall time includes the script's writer and, for `interpolate`, a one-second "
            "pause that samples the peak; CPU time is versor's own (user + system).",
            "",
            "| `versor convert --from euler:ZYX --to quat` | wall | CPU | lines/s (wall) | "
            "lines/s (CPU) | peak RSS |",
            "|---|---:|---:|---:|---:|---:|",
        ]
        for n, r in stream_rows:
            text.append(f"| {n:,} lines | {r['wall']:.2f} s | {r['cpu']:.2f} s | "
                        f"{n / r['wall'] / 1e6:.2f} M | {n / r['cpu'] / 1e6:.2f} M | "
                        f"{r['rss']:.1f} MiB |")
        text += [
            "",
            f"Memory is flat: the peak RSS at 1e7 lines is {growth:.2f} times that at 1e5 "
            f"(budget: at most {STREAM_RSS_GROWTH} times, and at most {STREAM_RSS_MIB:.0f} MiB).",
            "",
            f"| `versor interpolate`, {KEYFRAMES:,} keyframes, {AT_TIMES} times | wall | CPU | "
            "peak RSS | budget (CPU, RSS) | met |",
            "|---|---:|---:|---:|---|---|",
        ]
        for method, r, ok in interp_rows:
            secs, mib = BUDGET[method]
            text.append(f"| `--method {method}` | {r['wall']:.2f} s | {r['cpu']:.2f} s | "
                        f"{r['rss']:.0f} MiB | {secs:.0f} s, {mib:.0f} MiB | {'yes' if ok else 'no'} |")
        text += ["", MARK_END]
        section = "\n".join(text)
        with open(opts.write) as f:
            doc = f.read()
        if MARK_BEGIN in doc:
            a, b = doc.index(MARK_BEGIN), doc.index(MARK_END) + len(MARK_END)
            doc = doc[:a] + section + doc[b:]
        else:
            doc = doc.rstrip("\n") + "\n\n## The command line under stress\n\n" + section + "\n"
        with open(opts.write, "w") as f:
            f.write(doc)

    for f in failures:
        print("FAILED:", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
