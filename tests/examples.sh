#!/usr/bin/env bash
# examples.sh - the gallery as an end-to-end test: every examples/*.scad must evaluate with
# `qcsg check --strict` (no error, no warning), render at a small size with exit 0 and no
# message, and give a picture that is not blank (more than one colour: a scene that lost its
# geometry, or a camera that looks away from it, renders background only).
# Exit 0 when every example passes.
#   usage: tests/examples.sh [-W W -H H] [NAME ...]      (default 160x120, every example)
#   env:   QCSG (default build/qcsg)
set -u
cd "$(dirname "$0")/.."
QCSG=${QCSG:-build/qcsg}
W=160
H=120
names=()
while [ $# -gt 0 ]; do
    case $1 in
        -W) W=$2; shift 2 ;;
        -H) H=$2; shift 2 ;;
        -*) echo "usage: tests/examples.sh [-W W -H H] [NAME ...]"; exit 64 ;;
        *) names+=("$1"); shift ;;
    esac
done
if [ ${#names[@]} -eq 0 ]; then
    for f in examples/*.scad; do names+=("$(basename "$f" .scad)"); done
fi
[ -x "$QCSG" ] || { echo "examples.sh: no qcsg binary at $QCSG (run make first)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Each example is also rendered by POV-Ray from `qcsg pov`'s export and must match qcsg's
# image bit for bit (`qcsg compare`'s default thresholds); compare=off skips that step, and
# the summary then says so.
compare=on

pass=0
fail=0
bad() { echo "FAIL $n: $*"; fail=$((fail + 1)); }

# Distinct colours of a binary PPM (P6, maxval 255) whose pixels are its last W*H*3 bytes.
colours() { tail -c $(($2 * $3 * 3)) "$1" | od -An -v -tx1 -w3 | sort -u | wc -l; }

for n in "${names[@]}"; do
    f=examples/$n.scad
    if [ ! -f "$f" ]; then bad "no $f"; continue; fi
    if ! timeout 120 "$QCSG" check -q --strict "$f" >"$work/out" 2>"$work/err"; then
        bad "qcsg check failed"; sed 's/^/    /' "$work/err"; continue
    fi
    if ! timeout 120 "$QCSG" render -q --strict "$f" -o "$work/$n.ppm" -W "$W" -H "$H" \
            2>"$work/err"; then
        bad "qcsg render failed"; sed 's/^/    /' "$work/err"; continue
    fi
    if [ -s "$work/err" ]; then
        bad "qcsg render printed messages"; sed 's/^/    /' "$work/err"; continue
    fi
    if [ "$(colours "$work/$n.ppm" "$W" "$H")" -lt 2 ]; then
        bad "the picture is blank (one colour)"; continue
    fi
    if [ "$compare" = on ]; then
        if ! timeout 300 "$QCSG" compare "$f" -o "$work/$n.cmp" -W "$W" -H "$H" \
                >"$work/out" 2>&1; then
            bad "qcsg compare: qcsg and POV-Ray differ"; sed 's/^/    /' "$work/out"; continue
        fi
    fi
    pass=$((pass + 1))
done
what="checked and rendered (${W}x$H)"
if [ "$compare" = on ]; then what="$what and matched POV-Ray"
else what="$what; not compared with POV-Ray (compare=off in tests/examples.sh)"; fi
echo "examples: $pass $what, $fail failed"
[ $fail -eq 0 ]
