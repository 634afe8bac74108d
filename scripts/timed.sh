#!/usr/bin/env bash
# Runs make targets one after another and prints how long each took, at the end or
# at the first failure (whose status it returns): `make test`'s summary.
#
#   scripts/timed.sh NAME:TARGET...     e.g. scripts/timed.sh native:test-native browser:browser-suites
set -uo pipefail
cd "$(dirname "$0")/.."
names=()
times=()
status=0
start_all=$(date +%s)
for pair in "$@"; do
    name=${pair%%:*}
    target=${pair#*:}
    start=$(date +%s)
    make --no-print-directory "$target"
    status=$?
    names+=("$name")
    times+=($(($(date +%s) - start)))
    [ "$status" -eq 0 ] || break
done
echo
echo "suite                 time"
for i in "${!names[@]}"; do
    printf '%-18s %4d m %02d s\n' "${names[$i]}" $((times[i] / 60)) $((times[i] % 60))
done
total=$(($(date +%s) - start_all))
printf '%-18s %4d m %02d s\n' "all" $((total / 60)) $((total % 60))
if [ "$status" -ne 0 ]; then
    echo "failed in: ${names[-1]} (status $status)"
fi
exit "$status"
