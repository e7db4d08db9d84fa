#!/bin/sh
# fake_hv.sh: a stand-in for `autorot hv --scenario S -o OUT ... --progress-fd 3`, which the H-V
# cache runs (app/view/hv_cache.h), so that test_hv_cache checks the cache's own logic (keys,
# reads, writes, cancel, failure) in milliseconds. FAKE_HV_MODE says what it does:
#   ok    progress lines on descriptor 3, then FAKE_HV_DIAGRAM copied to OUT (default)
#   slow  a progress line, then a sleep of 60 s (the test cancels it)
#   wait  as ok, after a sleep of FAKE_HV_WAIT_S (default 2) s between its progress lines
#   fail  a message on stderr and exit 1
# Each run appends a line to FAKE_HV_COUNT (if set): how many times it was asked.
set -eu
out=""
while [ $# -gt 0 ]; do
    case $1 in
    -o) out=$2; shift ;;
    esac
    shift
done
[ -n "${FAKE_HV_COUNT:-}" ] && echo run >>"$FAKE_HV_COUNT"
case ${FAKE_HV_MODE:-ok} in
ok)
    echo "0 2 hover points" >&3
    echo "0 12 boundary" >&3
    cp "$FAKE_HV_DIAGRAM" "$out"
    ;;
slow)
    echo "0 2 hover points" >&3
    sleep 60
    ;;
wait)
    echo "0 2 hover points" >&3
    sleep "${FAKE_HV_WAIT_S:-2}"
    echo "0 12 boundary" >&3
    cp "$FAKE_HV_DIAGRAM" "$out"
    ;;
fail)
    echo "autorot hv: the fake diagram failed on purpose" >&2
    exit 1
    ;;
esac
