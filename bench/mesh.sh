#!/usr/bin/env bash
# bench/mesh.sh - a closed mesh of 1,000,000 triangles (a torus, 1000 x 500 quads, written
# by bench/meshgen.c as binary STL and as a POV-Ray mesh2 with the same single-precision
# corners) rendered at 800x600 with one light and shadows on 2 threads: qcsg from .scad
# (import), POV-Ray 3.7 from the equivalent .pov (mesh2 with inside_vector), side by side.
# Times: wall clock of the whole run (reading the mesh, building the BVH, tracing, writing
# the PNG) and each program's own parse and trace times, best of N runs, with the ratios.
# Not a test: nothing here asserts a time.
#   usage: bench/mesh.sh [--runs N] [--size WxH] [--quads NUxNV] [--threads T]
#   env:   QCSG (default build/qcsg), PNGDIFF (default build/tests/pngdiff), POVRAY, CC
set -eu
cd "$(dirname "$0")/.."
QCSG=${QCSG:-build/qcsg}
PNGDIFF=${PNGDIFF:-build/tests/pngdiff}
POVRAY=${POVRAY:-povray}
CC=${CC:-cc}
runs=1
W=800
H=600
NU=1000
NV=500
T=2
while [ $# -gt 0 ]; do
    case $1 in
        --runs) runs=$2; shift 2 ;;
        --size) W=${2%x*}; H=${2#*x}; shift 2 ;;
        --quads) NU=${2%x*}; NV=${2#*x}; shift 2 ;;
        --threads) T=$2; shift 2 ;;
        *) echo "usage: bench/mesh.sh [--runs N] [--size WxH] [--quads NUxNV] [--threads T]"
           exit 64 ;;
    esac
done
command -v "$POVRAY" >/dev/null || { echo "bench/mesh.sh: povray not found (make deps)"; exit 1; }
[ -x "$QCSG" ] && [ -x "$PNGDIFF" ] || { echo "build first: make && make build/tests/pngdiff"; exit 1; }
QCSG=$(cd "$(dirname "$QCSG")" && pwd)/$(basename "$QCSG")  # runs from the work folder
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$CC" -std=c11 -O2 -D_DEFAULT_SOURCE -Wall -Wextra -Werror bench/meshgen.c -lm -o "$work/meshgen"
"$work/meshgen" "$NU" "$NV" 10 3 "$work/torus.stl" "$work/torus.inc"
tris=$((2 * NU * NV))

# the same camera, light and colour in both files (reference: bench/render.sh's pov_head)
cam_eye="25, -30, 22" cam_at="0, 0, 0" fov=40 light="30, -20, 40"
cat >"$work/mesh.scad" <<EOF
camera(eye = [$cam_eye], center = [$cam_at], up = [0, 0, 1], fov = $fov);
light(position = [$light]);
background([1, 1, 0.9]);
material(color = [0.9, 0.6, 0.2]) import("torus.stl");
EOF
cat >"$work/mesh.pov" <<EOF
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <$cam_eye>;
#declare T = <$cam_at>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians($fov / 2)) up U
         right R * image_width / image_height }
light_source { <$light> color rgb <1, 1, 1> }
background { rgb <1, 1, 0.9> }
object {
#include "torus.inc"
    pigment { rgb <0.9, 0.6, 0.2> }
}
EOF

now() { date +%s.%N; }
sec() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }
# "Parse Time: ... (1.234 seconds)" and the like, from either program's statistics
stat_time() { sed -n "s/.*$1 Time:.*(\([0-9.]*\) seconds).*/\1/p" "$2" | tail -1; }
best() { printf '%s\n' "$@" | sort -g | head -1; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "-" }'; }

qw=() qp=() qb=() qt=() pw=() pp=() pt=()
for _ in $(seq "$runs"); do
    t0=$(now)
    (cd "$work" && "$QCSG" render -q mesh.scad -o mesh.qcsg.png -W "$W" -H "$H" \
        --threads "$T" --stats 2>q.err >/dev/null) || { cat "$work/q.err"; exit 1; }
    t1=$(now)
    qw+=("$(sec "$t0" "$t1")")
    qp+=("$(stat_time Parse "$work/q.err")")
    qb+=("$(stat_time Build "$work/q.err")")
    qt+=("$(stat_time Trace "$work/q.err")")
    t0=$(now)
    (cd "$work" && "$POVRAY" -D -GR -GW +FN +W"$W" +H"$H" -A +WT"$T" +Imesh.pov \
        +Omesh.pov.png >/dev/null 2>p.err) || { tail "$work/p.err"; exit 1; }
    t1=$(now)
    pw+=("$(sec "$t0" "$t1")")
    pp+=("$(stat_time Parse "$work/p.err")")
    pt+=("$(stat_time Trace "$work/p.err")")
done
QW=$(best "${qw[@]}") QP=$(best "${qp[@]}") QB=$(best "${qb[@]}") QT=$(best "${qt[@]}")
PW=$(best "${pw[@]}") PP=$(best "${pp[@]}") PT=$(best "${pt[@]}")
QL=$(awk -v a="$QP" -v b="$QB" 'BEGIN { printf "%.3f", a + b }')
if "$PNGDIFF" -q "$work/mesh.qcsg.png" "$work/mesh.pov.png" >"$work/d.txt"; then same=yes
else same="no: $(cat "$work/d.txt")"; fi

machine="$(nproc) cores, $(awk '/model name/ {sub(/.*: /, ""); print; exit}' /proc/cpuinfo)"
echo "# a closed mesh of $tris triangles, qcsg vs POV-Ray 3.7 mesh2, $(date -u +%Y-%m-%d)"
echo "# $machine, ${W}x$H, $T threads, shadows, best of $runs"
echo
echo "| | POV-Ray s | qcsg s | POV-Ray/qcsg |"
echo "|---|---|---|---|"
echo "| whole run (wall clock) | $PW | $QW | $(ratio "$PW" "$QW") |"
echo "| reading the mesh (POV-Ray: parse; qcsg: parse + build) | $PP | $QL | $(ratio "$PP" "$QL") |"
echo "| tracing | $PT | $QT | $(ratio "$PT" "$QT") |"
echo
echo "qcsg: parse (import, merging corners) $QP s, build (topology, BVH) $QB s.  Same pixels: $same"
