#!/usr/bin/env bash
# Runs wasm-bindgen-test suites in headless Chromium (through ChromeDriver), built
# once with FEATURES (comma-separated), one runner and browser per suite:
#
#   scripts/wasm-test.sh FEATURES TEST...   e.g. scripts/wasm-test.sh simulate,check,urdf wasm_api wasm_check
#
# Why a script and not the bare `cargo test`: the runner's page for `wasm_api` used
# to stay at "Loading scripts..." for minutes (4 of 7 runs here; a 2026-12 CI run
# failed so). Its JS imported seven modules (run.js, the glue, five `inline_js`
# snippets) from the runner's server, which keeps idle connections open; Chromium
# opens six per server, so the seventh waited minutes for one. The API's JS is now
# two modules (src/api/glue.js, series.js) and 8 of 8 runs began within 10 s. The
# watchdog stays for any other stall of the browser: once the runner has started
# it, the suite must begin ("running N tests") within START_SECONDS, else the
# attempt is stopped (the runner, ChromeDriver and the browser: its process group)
# and the suite runs again, up to 3 attempts, saying so. A test that fails fails at
# once: the watchdog only waits for the start. The suites are built together
# first (one build of the library for all of them), then run one by one.
set -uo pipefail
cd "$(dirname "$0")/.."
features=${1:?usage: scripts/wasm-test.sh FEATURES TEST...}
shift
[ $# -gt 0 ] || { echo "usage: scripts/wasm-test.sh FEATURES TEST..." >&2; exit 2; }
START_SECONDS=${START_SECONDS:-60}
export CHROMEDRIVER=${CHROMEDRIVER:-/usr/bin/chromedriver}
export WASM_BINDGEN_TEST_TIMEOUT=${WASM_BINDGEN_TEST_TIMEOUT:-300}
export WASM_BINDGEN_TEST_DRIVER_TIMEOUT=${WASM_BINDGEN_TEST_DRIVER_TIMEOUT:-60}
log=$(mktemp)
trap 'rm -f "$log"' EXIT

# Every suite's test binary, built before any runs (the build is the same for each).
args=()
for test in "$@"; do args+=(--test "$test"); done
cargo test --target wasm32-unknown-unknown --features "$features" "${args[@]}" --no-run || exit $?

run_suite() {
    local test=$1
    for attempt in 1 2 3; do
        : >"$log"
        # Its own process group, so a stalled attempt is stopped whole.
        setsid cargo test --target wasm32-unknown-unknown --features "$features" --test "$test" >"$log" 2>&1 &
        pid=$!
        tail -n +1 -f --pid="$pid" "$log" &
        tailer=$!
        started=""
        stalled=""
        while kill -0 "$pid" 2>/dev/null; do
            if [ -z "$started" ] && grep -q "^Running headless tests" "$log"; then
                started=$(date +%s)
            fi
            if [ -n "$started" ] && ! grep -qE "^running [0-9]+ tests?" "$log" &&
                [ $(($(date +%s) - started)) -ge "$START_SECONDS" ]; then
                stalled=1
                kill -TERM -- "-$pid" 2>/dev/null
                sleep 2
                kill -KILL -- "-$pid" 2>/dev/null
                break
            fi
            sleep 1
        done
        wait "$pid"
        status=$?
        wait "$tailer" 2>/dev/null
        if [ -z "$stalled" ]; then
            return "$status"
        fi
        echo "wasm-test: attempt $attempt: the browser had not begun $test after ${START_SECONDS} s; stopped it and trying again" >&2
    done
    echo "wasm-test: $test did not begin in 3 attempts" >&2
    return 1
}

for test in "$@"; do
    run_suite "$test" || exit $?
done
