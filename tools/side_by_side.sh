#!/usr/bin/env bash
# Run make targets side by side (`make test` does, for checks that leave cores idle alone).
# Each target's output is shown whole, in the order given, once it has ended; the run fails if
# any target fails, and says which. A+B runs make A then make B in one place (B starts from what A
# leaves), both even if A fails (make -k).
#   usage: tools/side_by_side.sh TARGET[+TARGET...]...     (MAKE: the make to run, default make)
set -u
make_cmd=${MAKE:-make}
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
declare -A pid
for target in "$@"; do
    # shellcheck disable=SC2086  # (A+B: the goals A and B)
    $make_cmd --no-print-directory -k ${target//+/ } >"$logs/$target" 2>&1 &
    pid[$target]=$!
done
failed=()
for target in "$@"; do
    if wait "${pid[$target]}"; then outcome=passed; else outcome=FAILED; failed+=("$target"); fi
    echo "======== make ${target//+/ then make }: $outcome"
    cat "$logs/$target"
done
if ((${#failed[@]})); then
    echo "side by side: make ${failed[*]//+/ then make } failed (output above)"
    exit 1
fi
