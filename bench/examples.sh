#!/usr/bin/env bash
# bench/examples.sh - every examples/*.scad rendered by qcsg and, through its POV-Ray export
# (`qcsg pov X -o X.pov`), by POV-Ray 3.7, side by side in one run, at 640x480 with each
# program's default thread count and one ray per pixel (qcsg's default; POV-Ray's -A).
# Prints a markdown table: wall time of the whole command (read, evaluate, build, trace,
# write the PNG) and the trace time each program reports, best of N runs.  Issue 7 asks for
# under 2 s per example with qcsg.  Not a test: nothing here asserts a time.
#   usage: bench/examples.sh [--runs N] [--size WxH] [NAME ...]
#   env:   QCSG (default build/qcsg), POVRAY (default povray)
# Until `qcsg pov` is merged the POV-Ray columns read "n/a" and the table says why.
set -eu
cd "$(dirname "$0")/.."
QCSG=${QCSG:-build/qcsg}
POVRAY=${POVRAY:-povray}
runs=1
W=640
H=480
names=()
while [ $# -gt 0 ]; do
    case $1 in
        --runs) runs=$2; shift 2 ;;
        --size) W=${2%x*}; H=${2#*x}; shift 2 ;;
        -*) echo "usage: bench/examples.sh [--runs N] [--size WxH] [NAME ...]"; exit 64 ;;
        *) names+=("$1"); shift ;;
    esac
done
if [ ${#names[@]} -eq 0 ]; then
    for f in examples/*.scad; do names+=("$(basename "$f" .scad)"); done
fi
[ -x "$QCSG" ] || { echo "build first: make"; exit 1; }
have_pov=1
command -v "$POVRAY" >/dev/null || have_pov=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

now() { date +%s.%N; }
# "Trace Time: ... (1.234 seconds)" from either program's statistics
trace_time() { sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$1" | tail -1; }
best() { printf '%s\n' "$@" | sort -g | head -1; }
ratio() {  # A B: A / B, or "-" when either is not a positive number (n/a, fail)
    awk -v a="$1" -v b="$2" 'BEGIN { num = "^[0-9]*[.]?[0-9]+$"
        if (a ~ num && b ~ num && a + 0 > 0 && b + 0 > 0) printf "%.2f", a / b; else print "-" }'
}

# run_best NAME LOG CMD...: runs CMD N times; prints "best_wall best_trace" (trace from LOG)
run_best() {
    local log=$1 walls=() traces=() t0 t1
    shift
    for _ in $(seq "$runs"); do
        t0=$(now)
        "$@" >/dev/null 2>"$log" || { echo "fail fail"; return; }
        t1=$(now)
        walls+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')")
        traces+=("$(trace_time "$log")")
    done
    echo "$(best "${walls[@]}") $(best "${traces[@]}")"
}

machine="$(nproc) cores, $(awk '/model name/ {sub(/.*: /, ""); print; exit}' /proc/cpuinfo)"
echo "# examples: qcsg vs POV-Ray 3.7, $(date -u +%Y-%m-%d), $machine, ${W}x$H, best of $runs"
echo
echo "| example | qcsg wall s | qcsg trace s | POV-Ray wall s | POV-Ray trace s | POV/qcsg wall |"
echo "|---|---|---|---|---|---|"
pov_note=""
for n in "${names[@]}"; do
    f=examples/$n.scad
    read -r qw qt < <(run_best "$work/q.err" "$QCSG" render -q --stats "$f" -o "$work/$n.png" \
        -W "$W" -H "$H")
    pw=n/a pt=n/a
    if [ $have_pov = 0 ]; then
        pov_note="povray is not installed (make deps)"
    elif ! "$QCSG" pov "$f" -o "$work/$n.pov" >/dev/null 2>"$work/e.err"; then
        pov_note="qcsg pov failed: $(head -1 "$work/e.err")"
    else
        read -r pw pt < <(run_best "$work/p.err" "$POVRAY" -D -GR -GW +FN +W"$W" +H"$H" -A \
            +I"$work/$n.pov" +O"$work/$n.pov.png")
    fi
    echo "| $n | $qw | $qt | $pw | $pt | $(ratio "$pw" "$qw") |"
done
[ -z "$pov_note" ] || { echo; echo "POV-Ray columns n/a: $pov_note"; }
