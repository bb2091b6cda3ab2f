#!/usr/bin/env bash
# Run make targets side by side (`make test` does, for checks that leave cores idle alone).
# Each target's output is shown whole, in the order given, once it has ended; the run fails if
# any target fails, and says which.
#   usage: tools/side_by_side.sh TARGET...     (MAKE: the make to run, default make)
set -u
make_cmd=${MAKE:-make}
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
declare -A pid
for target in "$@"; do
    $make_cmd --no-print-directory "$target" >"$logs/$target" 2>&1 &
    pid[$target]=$!
done
failed=()
for target in "$@"; do
    if wait "${pid[$target]}"; then outcome=passed; else outcome=FAILED; failed+=("$target"); fi
    echo "======== make $target: $outcome"
    cat "$logs/$target"
done
if ((${#failed[@]})); then
    echo "side by side: make ${failed[*]} failed (output above)"
    exit 1
fi
