#!/usr/bin/env bash
# run.sh - the POV-Ray reference suite: `qcsg compare` on every tests/pov/*.scad (and on the
# renderer's tests/render/*.scad) against the real POV-Ray 3.7, asserting bit-identical
# images, identical silhouettes and warning-free SDL (compare's defaults).  A scene may add
# options on a line `// compare: ...` (image size, camera options, trace level); a tolerance
# may only be given on a line `// tolerance: ...` with its reason next to it.
#   usage: tests/pov/run.sh [-W W -H H] [FILE.scad ...]
#   env:   QCSG (default build/qcsg); povray from PATH
set -u
cd "$(dirname "$0")/../.."
QCSG=${QCSG:-build/qcsg}
W=80
H=60
files=()
while [ $# -gt 0 ]; do
    case $1 in
        -W) W=$2; shift 2 ;;
        -H) H=$2; shift 2 ;;
        *) files+=("$1"); shift ;;
    esac
done
[ ${#files[@]} -gt 0 ] || files=(tests/pov/*.scad tests/render/*.scad)
command -v povray >/dev/null || { echo "pov tests: povray not found in PATH (make deps)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# a scene's extra options: the words after "// compare:" and "// tolerance:" (up to a '(')
opts() { sed -n "s|^// $1:\([^(]*\).*|\1|p" "$2" | head -1; }
run_one() {
    local f=$1 n extra tol
    n=$(basename "$(dirname "$f")")-$(basename "$f" .scad)
    extra=$(opts compare "$f")
    tol=$(opts tolerance "$f")
    # shellcheck disable=SC2086
    if "$QCSG" compare -q "$f" -o "$work/$n" -W "$W" -H "$H" $extra $tol --threads 1 \
        >"$work/$n.out" 2>"$work/$n.err"; then
        echo ok >"$work/$n.status"
    else
        echo "exit $?" >"$work/$n.status"
    fi
}
# POV-Ray spends most of its 0.7 s per run waiting, not computing: four at a time
JOBS=${JOBS:-4}
running=0
for f in "${files[@]}"; do
    run_one "$f" &
    running=$((running + 1))
    if [ $running -ge "$JOBS" ]; then
        wait -n
        running=$((running - 1))
    fi
done
wait
pass=0
fail=0
for f in "${files[@]}"; do
    n=$(basename "$(dirname "$f")")-$(basename "$f" .scad)
    if [ "$(cat "$work/$n.status" 2>/dev/null)" = ok ]; then
        pass=$((pass + 1))
    else
        echo "FAIL $f ($(cat "$work/$n.status" 2>/dev/null || echo 'did not run'))"
        sed 's/^/    /' "$work/$n.out" "$work/$n.err" | head -20
        fail=$((fail + 1))
    fi
done
echo "pov tests: $pass scenes bit-identical with POV-Ray (${W}x$H unless given), $fail failed"
[ $fail -eq 0 ]
