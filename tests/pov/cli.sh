#!/usr/bin/env bash
# cli.sh - `qcsg pov` and `qcsg compare` beyond the suite: the mesh2 export checked by
# POV-Ray itself and by a comparison, compare's thresholds and exit status,
# and bad input: povray missing from PATH, povray failing, unwritable outputs, bad options.
# Every case gets its exit status and message, and never a partial or temporary file.
#   usage: tests/pov/cli.sh      env: QCSG (default build/qcsg); povray from PATH
set -u
cd "$(dirname "$0")/../.."
QCSG=${QCSG:-build/qcsg}
QCSG=$(cd "$(dirname "$QCSG")" && pwd)/$(basename "$QCSG")
TIMEOUT=$(command -v timeout)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0
fail=0

# check NAME CONDITION...: one assertion
check() {
    local name=$1
    shift
    if "$@"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        echo "FAIL: $name"
        sed 's/^/    /' "$work/err" 2>/dev/null | head -20
    fi
}

# run [ENV=V...] -- ARGS: qcsg with ARGS, status in $rc, output in $work/out and $work/err
run() {
    local envs=()
    while [ "$1" != -- ]; do envs+=("$1"); shift; done
    shift
    env "${envs[@]}" "$TIMEOUT" 120 "$QCSG" "$@" >"$work/out" 2>"$work/err"
    rc=$?
}
has() { grep -qF -- "$2" "$1"; }
# POV-Ray's warnings ("Parse Warning:", "Possible Parse Error"), not its option listing
no_pov_warning() { ! grep -qE 'Warning:|Possible Parse Error' "$1"; }
no_temp() { ! find "$work" -name '.qcsg-*' -o -name '*.tmp*' | grep -q .; }

s=$work/s.scad
echo 'light(position = [5, -5, 5]); sphere(1);' >"$s"

# --- the mesh2 export: POV-Ray parses and renders it without a warning
run -- pov tests/pov/other/polyhedron.scad -o "$work/poly.pov" -W 64 -H 48
check "pov polyhedron exits 0" [ "$rc" = 0 ]
check "pov polyhedron writes mesh2" has "$work/poly.pov" 'mesh2 {'
check "pov polyhedron has inside_vector" has "$work/poly.pov" 'inside_vector <0, 0, 1>'
check "pov polyhedron: simple faces need no warning" [ ! -s "$work/err" ]
povray -D -GR -GS +FN +W64 +H48 -A +I"$work/poly.pov" +O"$work/poly.png" >/dev/null \
    2>"$work/err"
check "povray renders the mesh2 export" [ $? = 0 -a -s "$work/poly.png" ]
check "povray has no warning for the mesh2 export" no_pov_warning "$work/err"
run -- compare tests/pov/other/polyhedron.scad -o "$work/polycmp" -W 64 -H 48
check "compare on a mesh exits 0" [ "$rc" = 0 ]
check "compare on a mesh: bit-identical" has "$work/out" ' 0 of 9216 channels differ'

# a scene with no solids agrees (its silhouette file would have no object, which POV-Ray
# warns about, so none is rendered)
echo 'light(position = [3, -4, 5]);' >"$work/nosolid.scad"
run -- compare "$work/nosolid.scad" -o "$work/nosolid" -W 16 -H 12
check "compare with no solids exits 0" [ "$rc" = 0 ]
check "compare with no solids: no POV-Ray warning" has "$work/out" ' 0 POV-Ray warnings: ok'

# the merge warning is for an eye inside a solid of a union under a difference or an
# intersection where it meets another solid of that union: the top level is POV-Ray's union
# for the kernel's first hit too, so an eye inside overlapping top-level solids is not warned
echo 'camera(eye = [0, -1, 0], center = [0, 0, 0], fov = 50); light(position = [3, -6, 4]);
sphere(3); translate([0, 50, 0]) cube(1, center = true);' >"$work/apart.scad"
run -- pov "$work/apart.scad" -o "$work/apart.pov" -W 16 -H 12
check "an eye inside a solid apart from the others: no merge warning" \
    [ "$rc" = 0 -a ! -s "$work/err" ]
sed 's/translate(\[0, 50, 0\]) cube(1, center = true)/translate([0, 2, 0]) sphere(2)/' \
    "$work/apart.scad" >"$work/overlap.scad"
run -- pov "$work/overlap.scad" -o "$work/overlap.pov" -W 16 -H 12
check "an eye inside top-level solids that overlap: no merge warning" \
    [ "$rc" = 0 -a ! -s "$work/err" ]
echo 'camera(eye = [0, -1, 0], center = [0, 0, 0], fov = 50); light(position = [3, -6, 4]);
difference() { union() { sphere(3); translate([0, 2, 0]) sphere(2); }
translate([0, 50, 0]) cube(1, center = true); }' >"$work/nested.scad"
run -- pov "$work/nested.scad" -o "$work/nested.pov" -W 16 -H 12
check "an eye inside a nested union's overlapping solids: the merge warning" \
    has "$work/err" 'inside a solid of a union under a difference'

# CSG nested 198 deep is 200 braces in SDL, where POV-Ray starts to warn "Too many nested
# '{' braces"; the export says so first, and at 197 deep neither warns
printf '%s\n' 'module d(n) { if (n > 0) difference() { d(n - 1);' \
    '    translate([1, 1, 1] * (0.6 - n * 1e-3)) cube(0.6); } else cube(2, center = true); }' \
    'light(position = [5, -4, 3]); d(N);' >"$work/braces.scad"
run -- pov "$work/braces.scad" -D N=198 -o "$work/b198.pov" -W 16 -H 12
check "pov of CSG 198 deep warns about POV-Ray's brace limit" \
    has "$work/err" "nests 200 braces deep: POV-Ray 3.7 warns \"Too many nested '{' braces\""
povray -D +W16 +H12 -A +I"$work/b198.pov" +O"$work/b198.png" >"$work/err" 2>&1
check "... and POV-Ray does warn" has "$work/err" "Too many nested '{'"
run -- pov "$work/braces.scad" -D N=197 -o "$work/b197.pov" -W 16 -H 12
check "pov of CSG 197 deep: no warning" [ "$rc" = 0 -a ! -s "$work/err" ]
povray -D +W16 +H12 -A +I"$work/b197.pov" +O"$work/b197.png" >"$work/err" 2>&1
check "... and POV-Ray none either" no_pov_warning "$work/err"

# a solid with a non-finite parameter is left out by both renderers, with one warning
printf '%s\n' 'light(position = [3, -4, 5]); ellipsoid([1 / 0, 1, 1]); cube(0.5);' \
    'translate([1, 0, 0]) sphere(0 / 0);' >"$work/nonfinite.scad"
run -- compare "$work/nonfinite.scad" -o "$work/nonfinite-solid" -W 16 -H 12
check "compare with a non-finite solid exits 0" [ "$rc" = 0 ]
check "compare with a non-finite solid warns once" \
    [ "$(grep -c 'not a finite number' "$work/err")" = 1 ]
check "the warning names the solid and its place" \
    has "$work/err" 'nonfinite.scad:1:31: warning: ellipsoid has a parameter that is not a finite number'

# a polyhedron with a point that is not finite loses the triangles at it, in both renderers
printf '%s\n' 'light(position = [3, -4, 5]);' \
    'polyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0 / 0, 1, 1]],' \
    '           [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2], [1, 4, 2]]);' >"$work/nanmesh.scad"
run -- compare "$work/nanmesh.scad" -o "$work/nanmesh" -W 40 -H 30
check "compare with a non-finite polyhedron point is bit-identical" [ "$rc" = 0 ]
check "the warning names the polyhedron, its place and what is left out" \
    has "$work/err" 'nanmesh.scad:2:1: warning: polyhedron has a point that is not a finite number: the triangles at it are left out'
check "the export writes no nan" [ "$(grep -v '^//' "$work/nanmesh/scene.pov" | grep -ci 'nan')" = 0 ]

# ... and in a difference, where it needs an inside, the hole is an error naming the point
printf '%s\n' 'difference() { cube(1.5, center = true);' \
    '  polyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0 / 0]],' \
    '             [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]); }' >"$work/nanhole.scad"
run -- render "$work/nanhole.scad" -o "$work/nanhole.png" -W 16 -H 12
check "a holed polyhedron in a difference is an error" [ "$rc" = 65 ]
check "the error names the point and the operation" \
    has "$work/err" 'nanhole.scad:2:3: error: polyhedron has a point that is not a finite number: without the triangles at it, it is no closed solid and cannot be used in difference()'

# a polygon3d with a point that is not finite is left out of both, with a placed warning;
# a collinear one is drawn by neither; one off its plane by more than 1e-10, drawn by qcsg
# only, warns in the export
printf '%s\n' 'light(position = [3, -4, 5]); cube(0.5);' \
    'polygon3d([[0, 0, 0], [1, 0, 0], [1 / 0, 0, 1]]);' \
    'polygon3d([[0, 0, 0], [1, 0, 0], [2, 0, 0]]);' >"$work/polybad.scad"
run -- compare "$work/polybad.scad" -o "$work/polybad" -W 16 -H 12
check "compare with a non-finite and a collinear polygon3d is bit-identical" [ "$rc" = 0 ]
check "the non-finite polygon3d is named at its place" \
    has "$work/err" 'polybad.scad:2:1: warning: polygon3d has a parameter that is not a finite number: it is left out'
printf '%s\n' 'polygon3d([[0, 0, 0], [1, 0, 0], [1, 0.001, 1], [0, 0, 1]]);' >"$work/nonflat.scad"
run -- pov "$work/nonflat.scad" -o "$work/nonflat.pov"
check "a polygon3d off its plane warns in the export" \
    has "$work/err" 'nonflat.scad:1:1: warning: polygon3d(): its points are not in one plane within 1e-10, so POV-Ray draws nothing of it'

# a warning about a node in a used library is placed in that file
mkdir -p "$work/uselib"
printf '%s\n' 'module open() {' \
    '  polyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 1, 2], [0, 3, 1], [0, 2, 3]]);' \
    '}' >"$work/uselib/lib.scad"
printf '%s\n' 'use <lib.scad>' 'open();' >"$work/uselib/main.scad"
run -- pov "$work/uselib/main.scad" -o "$work/uselib/main.pov"
check "the warning names the used file, line and column" \
    has "$work/err" 'lib.scad:2:3: warning: polyhedron is not a closed solid'

# non-finite lights, background and colours fall back to their defaults in both renderers
run -- compare tests/ext/nonfinite-scene.scad -o "$work/nonfinite" -W 16 -H 12
check "compare with non-finite scene values exits 0" [ "$rc" = 0 ]
check "compare with non-finite scene values: bit-identical" has "$work/out" ' 0 of 576 channels differ'

# --- repeated subtrees are declared once
run -- pov tests/pov/declare-shared.scad -o "$work/decl.pov"
check "pov declare-shared exits 0" [ "$rc" = 0 ]
check "one #declare for the repeated bolt" [ "$(grep -c '^#declare' "$work/decl.pov")" = 1 ]
check "the bolt is used 16 times" [ "$(grep -c 'object { Qcsg_1' "$work/decl.pov")" = 16 ]
run -- pov tests/pov/declare-boxes.scad -o "$work/declb.pov"
check "pov declare-boxes exits 0" [ "$rc" = 0 ]
check "a module of framed boxes is not declared, only its bare boxes" \
    [ "$(grep -c '^#declare' "$work/declb.pov")" = 2 ]
check "... which carry no transform of their own" \
    [ "$(grep -A1 '^#declare' "$work/declb.pov" | grep -c 'matrix\|translate')" = 0 ]
check "... and are used with their world matrices" \
    [ "$(grep -c 'object { Qcsg_[12] matrix' "$work/declb.pov")" = 4 ]

# --- to standard output by default, the camera written exactly
run -- pov "$s" -W 30 -H 20
check "pov to stdout exits 0" [ "$rc" = 0 ]
check "pov to stdout starts with the version" has "$work/out" '#version 3.7;'
check "pov writes assumed_gamma" has "$work/out" 'assumed_gamma 1.0'

# --- compare's report and thresholds
run -- compare "$s" -o "$work/c1" -W 24 -H 18
check "compare identical exits 0" [ "$rc" = 0 ]
for f in qcsg.png povray.png diff.png scene.pov index.html; do
    check "compare writes $f" [ -s "$work/c1/$f" ]
done
check "the page holds its images" has "$work/c1/index.html" 'data:image/png;base64,'
check "the summary counts channels" has "$work/out" '0 of 1296 channels differ'
check "compare leaves no temporary files" no_temp
# a folder whose name has a space (POV-Ray is given the names quoted), or a quote (refused
# before anything is made: POV-Ray has no escape for it)
run -- compare "$s" -o "$work/with space" -W 8 -H 6
check "compare into a folder with a space exits 0" [ "$rc" = 0 ]
check "compare into a folder with a space gets POV-Ray's image" [ -s "$work/with space/povray.png" ]
run -- compare "$s" -o "$work/q\"uote" -W 8 -H 6
check "a folder with a quote exits 64" [ "$rc" = 64 ]
check "a folder with a quote is refused" has "$work/err" 'double quote'
check "a folder with a quote is not made" [ ! -e "$work/q\"uote" ]
run -- compare tests/pov/other/open-in-difference.scad -o "$work/c2" -W 40 -H 30
check "compare outside the thresholds exits 1" [ "$rc" = 1 ]
check "compare says it is outside" has "$work/out" 'OUTSIDE THE THRESHOLDS'
run -- compare tests/pov/other/open-in-difference.scad -o "$work/c3" -W 40 -H 30 \
    --max-channels 100000 --max-diff 255 --min-psnr 10 --max-silhouette 100000
check "compare within loose thresholds exits 0" [ "$rc" = 0 ]
run -- compare tests/pov/other/open-in-difference.scad -o "$work/c4" -W 40 -H 30 \
    --max-channels 100000 --max-diff 255 --min-psnr 40 --max-silhouette 100000
check "compare below --min-psnr exits 1" [ "$rc" = 1 ]

# --- povray missing from PATH
mkdir -p "$work/emptybin"
run PATH="$work/emptybin" -- compare "$s" -o "$work/c5" -W 8 -H 8
check "missing povray exits 70" [ "$rc" = 70 ]
check "missing povray is named" has "$work/err" 'povray is not in PATH'
check "missing povray names the command" has "$work/err" "cannot run 'povray -D"
check "missing povray leaves no povray.png" [ ! -e "$work/c5/povray.png" ]
check "missing povray leaves no temporary files" no_temp

# --- povray failing: its own error output is shown
mkdir -p "$work/fakebin"
cat >"$work/fakebin/povray" <<'FAKE'
#!/bin/sh
echo "Persistence of Vision(tm) Ray Tracer (fake)" >&2
echo "File 'x.pov' line 3: Parse Error: a fake failure for the test" >&2
echo "Fatal error in parser: Cannot parse input." >&2
exit 1
FAKE
chmod +x "$work/fakebin/povray"
run PATH="$work/fakebin:$PATH" -- compare "$s" -o "$work/c6" -W 8 -H 8
check "failing povray exits 70" [ "$rc" = 70 ]
check "failing povray's status is reported" has "$work/err" 'povray failed (exit status 1)'
check "failing povray's error is shown" has "$work/err" 'povray: File '"'"'x.pov'"'"' line 3: Parse Error: a fake failure'
check "failing povray leaves no temporary files" no_temp
cat >"$work/fakebin/povray" <<'FAKE'
#!/bin/sh
kill -9 $$
FAKE
run PATH="$work/fakebin:$PATH" -- compare "$s" -o "$work/c7" -W 8 -H 8
check "killed povray exits 70" [ "$rc" = 70 ]
check "killed povray is reported" has "$work/err" 'killed by signal 9'
check "killed povray leaves no temporary files" no_temp
# compare itself stopped (SIGTERM) while POV-Ray runs: POV-Ray is stopped too, and the
# temporary files go
cat >"$work/fakebin/povray" <<FAKE
#!/bin/sh
touch "$work/povray-started"
trap 'touch "$work/povray-stopped"; exit 143' TERM
sleep 60 & wait
FAKE
rm -f "$work/povray-started" "$work/povray-stopped"
PATH="$work/fakebin:$PATH" "$QCSG" compare "$s" -o "$work/c8" -W 8 -H 8 >/dev/null 2>&1 &
cpid=$!
for _ in $(seq 100); do [ -e "$work/povray-started" ] && break; sleep 0.1; done
kill -TERM "$cpid"
wait "$cpid"
rc=$?
for _ in $(seq 50); do [ -e "$work/povray-stopped" ] && break; sleep 0.1; done
check "compare stopped by SIGTERM dies of it" [ "$rc" = 143 ]
check "compare stopped by SIGTERM stops povray" [ -e "$work/povray-stopped" ]
check "compare stopped by SIGTERM leaves no temporary files" no_temp

# --- a POV-Ray warning fails the comparison (the export promises warning-free SDL)
real_povray=$(command -v povray)
cat >"$work/fakebin/povray" <<FAKE
#!/bin/sh
echo "File 'scene.pov' line 1: Parse Warning: a fake warning for the test" >&2
exec "$real_povray" "\$@"
FAKE
run PATH="$work/fakebin:$PATH" -- compare "$s" -o "$work/c8" -W 8 -H 8
check "a POV-Ray warning exits 1" [ "$rc" = 1 ]
check "the warning is shown" has "$work/err" 'povray: File '"'"'scene.pov'"'"' line 1: Parse Warning'
check "the warning is counted" has "$work/out" '2 POV-Ray warnings'

# --- POV-Ray timing out on its own threads' start (a loaded machine) is run again: here
# every run's first attempt times out; then one whose every attempt does
cat >"$work/fakebin/povray" <<FAKE
#!/bin/sh
n=\$(cat "$work/attempts" 2>/dev/null || echo 0)
echo \$((n + 1)) >"$work/attempts"
if [ "\$((n % 2))" = 0 ]; then
    echo "povray: Timed out waiting for worker thread startup" >&2
    exit 1
fi
exec "$real_povray" "\$@"
FAKE
run PATH="$work/fakebin:$PATH" -- compare "$s" -o "$work/c9" -W 8 -H 8
check "a thread start-up timeout is retried" [ "$rc" = 0 ]
check "the retried comparison is bit-identical" has "$work/out" '0 of 192 channels differ'
check "each of the two POV-Ray runs took two attempts" [ "$(cat "$work/attempts")" = 4 ]
cat >"$work/fakebin/povray" <<FAKE
#!/bin/sh
echo x >>"$work/tries"
echo "povray: Timed out waiting for worker thread startup" >&2
exit 1
FAKE
run PATH="$work/fakebin:$PATH" -- compare "$s" -o "$work/c10" -W 8 -H 8
check "a timeout every time exits 70" [ "$rc" = 70 ]
check "after three attempts" [ "$(wc -l <"$work/tries")" = 3 ]
check "the timeout is shown" has "$work/err" 'Timed out waiting for worker thread startup'
check "the timed-out runs leave no temporary files" no_temp

# --- unwritable outputs and bad options
run -- pov "$s" -o /etc/passwd/x.pov
check "unwritable .pov exits 74" [ "$rc" = 74 ]
check "unwritable .pov is reported" has "$work/err" "cannot write '/etc/passwd/x.pov'"
run -- compare "$s" -o /etc/passwd/dir -W 8 -H 8
check "unwritable compare folder exits 74" [ "$rc" = 74 ]
check "unwritable compare folder is reported" has "$work/err" "cannot create the folder"
echo x >"$work/keep.pov"
echo 'sphere(' >"$work/syntax.scad"
run -- pov "$work/syntax.scad" -o "$work/keep.pov"
check "a scene error exits 65" [ "$rc" = 65 ]
check "a scene error keeps the old .pov" [ "$(cat "$work/keep.pov")" = x ]
run -- pov "$s" -o "$work/x.txt"
check "a .pov name is required" [ "$rc" = 64 ]
run -- compare "$s" --max-diff 300
check "--max-diff out of range exits 64" [ "$rc" = 64 ]
run -- compare "$s" --min-psnr abc
check "--min-psnr needs a number" [ "$rc" = 64 ]
run -- pov "$s" --aa=grid
check "pov rejects --aa" [ "$rc" = 64 ]
run -- pov "$s" --max-diff 3
check "pov rejects compare's thresholds" [ "$rc" = 64 ]
check "the threshold error names compare" has "$work/err" "options of 'qcsg compare'"
run -- pov --help
check "pov --help exits 0" [ "$rc" = 0 ]
check "pov --help shows its usage" has "$work/out" 'usage: qcsg pov'
run -- compare --help
check "compare --help shows its usage" has "$work/out" 'usage: qcsg compare'
check "no temporary files anywhere" no_temp

echo "pov cli tests: $pass passed, $fail failed"
[ $fail -eq 0 ]
