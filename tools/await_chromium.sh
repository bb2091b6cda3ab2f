#!/usr/bin/env bash
# Wait for the Chromium that .ci/run installs from Debian while the first checks run, if it
# does: ADVG_CHROMIUM_PENDING names the folder where that install writes its output (log) and,
# once it has ended, its exit status (rc). Without the variable there is nothing to wait for.
# Fails, showing the install's output, if the install failed or has not ended in 15 minutes.
set -eu
pending=${ADVG_CHROMIUM_PENDING:-}
[ -n "$pending" ] || exit 0
for ((waited = 0; ; waited++)); do
    [ -e "$pending/rc" ] && break
    if ((waited >= 900)); then
        echo "await_chromium: the Chromium install has not ended after 15 minutes; its output:"
        cat "$pending/log"
        exit 1
    fi
    ((waited == 0)) && echo "await_chromium: waiting for the Chromium install (.ci/run)"
    sleep 1
done
rc=$(cat "$pending/rc")
if [ "$rc" != 0 ]; then
    echo "await_chromium: installing Chromium from Debian failed (exit status $rc); its output:"
    cat "$pending/log"
    exit 1
fi
((waited == 0)) || echo "await_chromium: Chromium is installed (after $waited s of waiting)"
