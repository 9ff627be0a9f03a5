#!/usr/bin/env bash
# End-to-end tests of `versor serve` in headless Chromium: installs Debian's chromium (as root,
# when it is missing) and the pinned playwright-core (npm ci), builds the command, serves on a
# free loopback port, runs crates/versor-cli/tests/browser/run.mjs, stops the server.
# Screenshots of each lab and the server's request log land in $BROWSER_OUT (target/browser).
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$(date +%s)
lap() { printf '   [%s s] %s\n' "$(( $(date +%s) - t0 ))" "$*"; }

if [ ! -x /usr/bin/chromium ]; then
    if [ "$(id -u)" != 0 ]; then
        echo "browser.sh: /usr/bin/chromium is missing; run as root or apt-get install chromium" >&2
        exit 1
    fi
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver >/dev/null
fi
lap "chromium: $(/usr/bin/chromium --version 2>/dev/null | tail -n 1)"

(cd crates/versor-cli/tests/browser && npm ci --no-audit --no-fund --loglevel=error)
lap "npm ci (playwright-core $(node -p 'require("./crates/versor-cli/tests/browser/node_modules/playwright-core/package.json").version'))"

# The test profile: after `cargo test --workspace` (.ci/run) the binary is already built.
cargo build --profile test --workspace --bin versor --quiet
lap "cargo build --profile test --workspace --bin versor"

out=${BROWSER_OUT:-target/browser}
rm -rf "$out"
mkdir -p "$out"
target/debug/versor serve --port 0 --verbose >"$out/server.out" 2>"$out/server.log" &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
url=""
for _ in $(seq 100); do
    url=$(sed -n 's/^versor serve: //p' "$out/server.out")
    [ -n "$url" ] && break
    sleep 0.1
done
if [ -z "$url" ]; then
    echo "browser.sh: the server did not start:" >&2
    cat "$out/server.log" >&2
    exit 1
fi
lap "serving $url"

VERSOR_URL="$url" VERSOR_BIN="$PWD/target/debug/versor" OUT="$out" \
    node crates/versor-cli/tests/browser/run.mjs
lap "browser tests done ($(wc -l <"$out/server.log") requests logged; screenshots in $out)"
