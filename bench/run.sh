#!/usr/bin/env bash
# bench/run.sh - benchmarks qcsg side by side with OpenSCAD 2021.01 in one run and prints a
# markdown table of wall times, peak memory and ratios.  Not a test: nothing here asserts a
# time.  Usage: bench/run.sh [--quick]   (--quick skips the largest sizes)
#
# Language benchmarks (issue 2): evaluating N spheres placed by nested for loops, and parsing
# a flat script of N statements.  Both programs do the same work: evaluate the script and
# write the evaluated tree as .csg (OpenSCAD's cheapest output that evaluates every node);
# qcsg's `check` (evaluation only) is shown too.
set -eu
cd "$(dirname "$0")/.."
QCSG=${QCSG:-build/qcsg}
quick=0
[ "${1:-}" = --quick ] && quick=1
command -v /usr/bin/time >/dev/null || { echo "bench needs /usr/bin/time (make deps)"; exit 1; }
have_openscad=1
command -v openscad >/dev/null || have_openscad=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# measure CMD...: prints "seconds peak_MiB"; "fail" if the command failed
measure() {
    if /usr/bin/time -f '%e %M' -o "$work/t" "$@" >/dev/null 2>"$work/err"; then
        awk '{printf "%.2f %.0f\n", $1, $2 / 1024}' "$work/t"
    else
        echo "fail fail"
    fi
}

loops() {  # a cube of n*n*n spheres through three nested for loops
    local n=$1
    echo "for (i = [0:$((n - 1))], j = [0:$((n - 1))], k = [0:$((n - 1))])"
    echo "    translate([i, j, k]) sphere(0.4);"
}

flat() {  # n statements, one per line
    awk -v n="$1" 'BEGIN { for (i = 0; i < n; i++)
        printf "translate([%d, %d, 0]) sphere(r = %g);\n", i % 1000, int(i / 1000), 0.25 + (i % 7) / 10 }'
}

machine="$(nproc) cores, $(awk '/model name/ {sub(/.*: /, ""); print; exit}' /proc/cpuinfo)"
echo "# qcsg benchmarks, $(date -u +%Y-%m-%d), $machine"
echo
echo "| benchmark | qcsg check | qcsg -o .csg | openscad -o .csg | ratio (openscad / qcsg .csg) | qcsg peak MiB | openscad peak MiB |"
echo "|---|---|---|---|---|---|---|"
sizes_loop="22 47 100"
sizes_flat="10000 100000 1000000"
[ $quick = 1 ] && { sizes_loop="22 47"; sizes_flat="10000 100000"; }
run_case() {
    local name=$1 file=$2
    read -r tc mc < <(measure "$QCSG" check -q "$file")
    read -r tq mq < <(measure "$QCSG" "$file" -o "$work/q.csg")
    local to="-" mo="-" ratio="-"
    if [ $have_openscad = 1 ]; then
        read -r to mo < <(measure openscad "$file" -o "$work/o.csg")
        if [ "$to" != fail ] && [ "$tq" != fail ]; then
            ratio=$(awk -v a="$to" -v b="$tq" 'BEGIN { printf "%.1fx", (b > 0 ? a / b : 0) }')
            cmp -s "$work/q.csg" "$work/o.csg" || ratio="$ratio (trees differ!)"
        fi
    fi
    echo "| $name | ${tc} s | ${tq} s | ${to} s | $ratio | $mq | $mo |"
}
for n in $sizes_loop; do
    loops "$n" > "$work/loops.scad"
    run_case "for loops, $((n * n * n)) spheres" "$work/loops.scad"
done
for n in $sizes_flat; do
    flat "$n" > "$work/flat.scad"
    run_case "flat script, $n statements" "$work/flat.scad"
done
