#!/usr/bin/env bash
# bench/render.sh - the renderer side by side with POV-Ray 3.7 in one run: three scenes at
# 800x600, no anti-aliasing, one light with shadows, rendered by qcsg (from .scad) and by
# POV-Ray (from the equivalent .pov, generated here with the same numbers) at 1 and 2
# threads.  Times are each program's own trace time (qcsg --stats, POV-Ray's statistics),
# best of N runs; the table gives the ratios and whether the two images are bit-identical.
# Not a test: nothing here asserts a time.
#   usage: bench/render.sh [--runs N] [--size WxH] [--scenes DIR]
#   --scenes DIR writes the scenes' .scad and .pov files to DIR and stops (for profiling).
#   env:   QCSG (default build/qcsg), PNGDIFF (default build/tests/pngdiff), POVRAY
set -eu
cd "$(dirname "$0")/.."
QCSG=${QCSG:-build/qcsg}
PNGDIFF=${PNGDIFF:-build/tests/pngdiff}
POVRAY=${POVRAY:-povray}
runs=3
scenes=
W=800
H=600
while [ $# -gt 0 ]; do
    case $1 in
        --runs) runs=$2; shift 2 ;;
        --size) W=${2%x*}; H=${2#*x}; shift 2 ;;
        --scenes) scenes=$2; shift 2 ;;
        *) echo "usage: bench/render.sh [--runs N] [--size WxH] [--scenes DIR]"; exit 64 ;;
    esac
done
command -v "$POVRAY" >/dev/null || { echo "bench/render.sh: povray not found (make deps)"; exit 1; }
[ -x "$QCSG" ] && [ -x "$PNGDIFF" ] || { echo "build first: make && make build/tests/pngdiff"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# ---- scenes: each writes NAME.scad and NAME.pov with the same camera, light and solids ----

# camera EYE TARGET VFOV: the .scad camera() and its POV-Ray form (reference §2.4)
pov_head() {
    cat <<EOF
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare E = <$1>;
#declare T = <$2>;
#declare F = vnormalize(T - E);
#declare R = vnormalize(vcross(F, z));
#declare U = vcross(R, F);
camera { location E direction F * 0.5 / tan(radians($3 / 2)) up U
         right R * image_width / image_height }
light_source { <$4> color rgb <1, 1, 1> }
background { rgb <1, 1, 0.9> }
EOF
}
scad_head() {
    echo "camera(eye = [$1], center = [$2], up = [0, 0, 1], fov = $3);"
    echo "light(position = [$4]);"
    echo "background([1, 1, 0.9]);"
}

logo() {  # (a) the CSG logo
    local cam=("30, -40, 25" "0, 0, 0" 23.5 "50, -30, 60")
    { scad_head "${cam[@]}"; cat <<'EOF'
material(color = [0.9, 0.8, 0.2])
    difference() {
        sphere(10);
        cylinder(h = 30, r = 5, center = true);
        rotate([90, 0, 0]) cylinder(h = 30, r = 5, center = true);
        rotate([0, 90, 0]) cylinder(h = 30, r = 5, center = true);
    }
EOF
    } >"$work/logo.scad"
    { pov_head "${cam[@]}"; cat <<'EOF'
difference {
    sphere { 0, 10 }
    cylinder { <0, 0, -15>, <0, 0, 15>, 5 }
    cylinder { <0, 0, -15>, <0, 0, 15>, 5 rotate <90, 0, 0> }
    cylinder { <0, 0, -15>, <0, 0, 15>, 5 rotate <0, 90, 0> }
    pigment { rgb <0.9, 0.8, 0.2> }
}
EOF
    } >"$work/logo.pov"
}

grid() {  # (b) 10x10x10 of difference(){intersection(){sphere; cylinder}; cylinder}
    local cam=("60, -75, 55" "13.5, 13.5, 13.5" 30 "80, -50, 100")
    { scad_head "${cam[@]}"; cat <<'EOF'
material(color = [0.3, 0.6, 0.9])
for (i = [0:9], j = [0:9], k = [0:9])
    translate([i * 3, j * 3, k * 3])
        difference() {
            intersection() {
                sphere(1.2);
                cylinder(h = 2, r = 1, center = true);
            }
            cylinder(h = 3, r = 0.5, center = true);
        }
EOF
    } >"$work/grid.scad"
    { pov_head "${cam[@]}"
      echo "union {"
      for i in 0 1 2 3 4 5 6 7 8 9; do for j in 0 1 2 3 4 5 6 7 8 9; do for k in 0 1 2 3 4 5 6 7 8 9; do
          echo "difference { intersection { sphere { 0, 1.2 } cylinder { <0, 0, -1>, <0, 0, 1>, 1 } }" \
               "cylinder { <0, 0, -1.5>, <0, 0, 1.5>, 0.5 } translate <$((i * 3)), $((j * 3)), $((k * 3))> }"
      done; done; done
      echo "pigment { rgb <0.3, 0.6, 0.9> } }"
    } >"$work/grid.pov"
}

spheres() {  # (c) a union of 10,000 random spheres (fixed seed: the same in both files)
    local cam=("140, -180, 130" "50, 50, 50" 32 "200, -120, 250")
    awk 'BEGIN { srand(4); for (i = 0; i < 10000; i++)
        printf "%.4f %.4f %.4f %.4f\n", rand() * 100, rand() * 100, rand() * 100, 0.5 + rand() * 1.5 }' \
        >"$work/spheres.txt"
    { scad_head "${cam[@]}"
      echo "material(color = [0.9, 0.4, 0.3]) union() {"
      awk '{ printf "translate([%s, %s, %s]) sphere(%s);\n", $1, $2, $3, $4 }' "$work/spheres.txt"
      echo "}"
    } >"$work/spheres.scad"
    { pov_head "${cam[@]}"
      echo "union {"
      awk '{ printf "sphere { <%s, %s, %s>, %s }\n", $1, $2, $3, $4 }' "$work/spheres.txt"
      echo "pigment { rgb <0.9, 0.4, 0.3> } }"
    } >"$work/spheres.pov"
}

if [ -n "$scenes" ]; then
    mkdir -p "$scenes"
    for n in logo grid spheres; do $n; cp "$work/$n.scad" "$work/$n.pov" "$scenes/"; done
    exit 0
fi

# ---- timing -------------------------------------------------------------------------------

# "Trace Time: ... (1.234 seconds)" from either program's statistics
trace_time() { sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$1" | tail -1; }

best() { printf '%s\n' "$@" | sort -g | head -1; }

time_qcsg() {  # NAME THREADS [W H] -> best trace seconds
    local n=$1 t=$2 w=${3:-$W} h=${4:-$H} all=()
    for _ in $(seq "$runs"); do
        "$QCSG" render -q "$work/$n.scad" -o "$work/$n.qcsg.png" -W "$w" -H "$h" --threads "$t" \
            --stats 2>"$work/q.err" >/dev/null
        all+=("$(trace_time "$work/q.err")")
    done
    best "${all[@]}"
}

time_pov() {
    local n=$1 t=$2 all=()
    for _ in $(seq "$runs"); do
        "$POVRAY" -D -GR -GW +FN +W"$W" +H"$H" -A +WT"$t" +I"$work/$n.pov" \
            +O"$work/$n.pov.png" >/dev/null 2>"$work/p.err"
        all+=("$(trace_time "$work/p.err")")
    done
    best "${all[@]}"
}

ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "-" }'; }

machine="$(nproc) cores, $(awk '/model name/ {sub(/.*: /, ""); print; exit}' /proc/cpuinfo)"
echo "# qcsg renderer vs POV-Ray 3.7, $(date -u +%Y-%m-%d), $machine, ${W}x$H, best of $runs"
echo
echo "| scene | POV-Ray 1T s | qcsg 1T s | POV/qcsg 1T | POV-Ray 2T s | qcsg 2T s | POV/qcsg 2T | qcsg 1T/2T | same pixels |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in logo grid spheres; do
    $n
    p1=$(time_pov "$n" 1)
    q1=$(time_qcsg "$n" 1)
    p2=$(time_pov "$n" 2)
    q2=$(time_qcsg "$n" 2)
    if "$PNGDIFF" -q "$work/$n.qcsg.png" "$work/$n.pov.png" >"$work/d.txt"; then same=yes
    else same="no: $(cat "$work/d.txt")"; fi
    echo "| $n | $p1 | $q1 | $(ratio "$p1" "$q1") | $p2 | $q2 | $(ratio "$p2" "$q2") | $(ratio "$q1" "$q2") | $same |"
done

# ---- what two cores give here ---------------------------------------------------------------
# The 1T/2T column can only reach what the machine gives two independent processes: two
# one-thread renders of the logo started together, against one alone (best of N each; for the
# pair, the slower of the two).  On a VM whose two cores share a physical core this is below 2.
# Both at twice the width and height: at 800x600 a trace is short enough next to a
# program's start-up that the pair need not overlap, and the best of N then flatters the
# machine.  qcsg's own 1T/2T at that size follows (its times there have four times as many
# milliseconds, so the ratio is good to under 1%).
W2=$((2 * W))
H2=$((2 * H))
pair_time() {
    local all=()
    for _ in $(seq "$runs"); do
        "$QCSG" render -q "$work/logo.scad" -o "$work/a.png" -W "$W2" -H "$H2" --threads 1 \
            --stats 2>"$work/a.err" >/dev/null &
        "$QCSG" render -q "$work/logo.scad" -o "$work/b.png" -W "$W2" -H "$H2" --threads 1 \
            --stats 2>"$work/b.err" >/dev/null &
        wait
        all+=("$(printf '%s\n' "$(trace_time "$work/a.err")" "$(trace_time "$work/b.err")" | sort -g | tail -1)")
    done
    best "${all[@]}"
}
logo
alone=$(time_qcsg logo 1 "$W2" "$H2")
two=$(time_qcsg logo 2 "$W2" "$H2")
pair=$(pair_time)
echo
echo "Two cores here (the logo at ${W2}x$H2): one 1T render alone ${alone} s, two at once" \
     "${pair} s each (the slower); the machine's own 1-to-2 scaling is" \
     "$(awk -v a="$alone" -v p="$pair" 'BEGIN { printf "%.2f", 2 * a / p }'); qcsg with two" \
     "threads ${two} s, 1T/2T $(ratio "$alone" "$two")."
