#!/usr/bin/env bash
# run.sh - image tests: every NAME.scad here is rendered by qcsg and its hand-written twin
# NAME.pov by POV-Ray 3.7 (-A: one ray per pixel centre), and the decoded pixels must be
# identical.  The .pov files take their aspect ratio from image_width/image_height, so any
# size works.  Exit 0 when every pair matches.
#   usage: tests/render/run.sh [-W W -H H] [NAME ...]
#   env:   QCSG (default build/qcsg), PNGDIFF (default build/tests/pngdiff), POVRAY
set -u
cd "$(dirname "$0")/../.."
QCSG=${QCSG:-build/qcsg}
PNGDIFF=${PNGDIFF:-build/tests/pngdiff}
POVRAY=${POVRAY:-povray}
W=64
H=48
names=()
while [ $# -gt 0 ]; do
    case $1 in
        -W) W=$2; shift 2 ;;
        -H) H=$2; shift 2 ;;
        *) names+=("$1"); shift ;;
    esac
done
if [ ${#names[@]} -eq 0 ]; then
    for f in tests/render/*.scad; do names+=("$(basename "$f" .scad)"); done
fi
command -v "$POVRAY" >/dev/null || { echo "run.sh: povray not found (make deps)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0
fail=0
for n in "${names[@]}"; do
    scad=tests/render/$n.scad pov=tests/render/$n.pov
    if [ ! -f "$pov" ]; then
        echo "FAIL $n: no $pov"; fail=$((fail + 1)); continue
    fi
    if ! "$QCSG" render -q "$scad" -o "$work/$n.qcsg.png" -W "$W" -H "$H" 2>"$work/$n.err"; then
        echo "FAIL $n: qcsg failed"; sed 's/^/    /' "$work/$n.err"; fail=$((fail + 1)); continue
    fi
    if ! "$POVRAY" -D -GR -GS -GW +FN +W"$W" +H"$H" -A +I"$pov" +O"$work/$n.pov.png" \
            >/dev/null 2>"$work/$n.pov.err"; then
        echo "FAIL $n: povray failed"; tail -5 "$work/$n.pov.err" | sed 's/^/    /'
        fail=$((fail + 1)); continue
    fi
    if out=$("$PNGDIFF" "$work/$n.qcsg.png" "$work/$n.pov.png"); then
        pass=$((pass + 1))
    else
        echo "FAIL $n (${W}x$H): qcsg vs povray"; echo "$out" | sed 's/^/    /'
        fail=$((fail + 1))
    fi
done
echo "render tests: $pass bit-identical with POV-Ray, $fail failed (${W}x$H)"
[ $fail -eq 0 ]
