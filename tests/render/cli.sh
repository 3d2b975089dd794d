#!/usr/bin/env bash
# cli.sh - the render command's bad input: each case gets its exit status and message, and
# never a crash, a hang or a partial file.  Exit 0 when every case behaves.
#   usage: tests/render/cli.sh      env: QCSG (default build/qcsg)
set -u
cd "$(dirname "$0")/../.."
QCSG=${QCSG:-build/qcsg}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0
fail=0

# expect STATUS 'stderr fragment' [file that must exist|!file that must not] -- ARGS...
expect() {
    local want=$1 frag=$2 file=$3
    shift 4
    timeout 60 "$QCSG" "$@" >"$work/out" 2>"$work/err"
    local rc=$?
    local ok=1
    [ "$rc" = "$want" ] || ok=0
    [ -z "$frag" ] || grep -qF -- "$frag" "$work/err" || ok=0
    case $file in
        '') ;;
        '!'*) [ ! -e "${file#!}" ] || ok=0 ;;
        *) [ -s "$file" ] || ok=0 ;;
    esac
    if ls "$work"/*.tmp* >/dev/null 2>&1; then ok=0; fi
    if [ $ok = 1 ]; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        echo "FAIL: qcsg $* -> $rc (want $want, '$frag', $file)"
        sed 's/^/    /' "$work/err"
    fi
}

s=$work/s.scad
echo 'sphere(1); light(position = [5, -5, 5]);' >"$s"
echo 'echo("no solids");' >"$work/empty.scad"
echo 'camera(eye = [1, 1, 1], center = [1, 1, 1]); sphere(1);' >"$work/eye.scad"
echo 'camera(eye = [0, 0, 10], center = [0, 0, 0], up = [0, 0, 1]); sphere(1);' >"$work/sky.scad"
echo 'camera(eye = [0, 0, 0.2], center = [1, 0, 0]); light(position = [0, 0, 0.5]); sphere(3);' \
    >"$work/inside.scad"
echo 'sphere(' >"$work/syntax.scad"

expect 0 '' "$work/a.png" -- render "$s" -o "$work/a.png" -W 16 -H 12
expect 0 '' "$work/a.ppm" -- "$s" -o "$work/a.ppm" --imgsize=16,12
expect 0 'no solids' "$work/e.png" -- render "$work/empty.scad" -o "$work/e.png" -W 8 -H 8
# a solid under a NaN rotation is left out, as OpenSCAD warns; the default camera frames the
# rest (it once framed the NaN box and failed on 'camera vectors')
echo 'rotate([0 / 0, 0, 0]) cube(1);' >"$work/nan.scad"
echo 'rotate([0 / 0, 0, 0]) cube(1); sphere(1);' >"$work/nan2.scad"
expect 0 'no solids' "$work/nan.png" -- render "$work/nan.scad" -o "$work/nan.png" -W 8 -H 8
expect 0 'Problem converting rotate' "$work/nan2.png" -- render "$work/nan2.scad" -o "$work/nan2.png" -W 8 -H 8
# bounds whose framing distance overflows: said so, with the way out
echo 'translate([1e300, 0, 0]) sphere(1); sphere(1);' >"$work/huge.scad"
expect 65 'too large to frame' "!$work/huge.png" -- render "$work/huge.scad" -o "$work/huge.png" -W 8 -H 8
expect 65 'same point' "!$work/eye.png" -- render "$work/eye.scad" -o "$work/eye.png" -W 8 -H 8
expect 0 'looks along its up' "$work/sky.png" -- render "$work/sky.scad" -o "$work/sky.png" -W 8 -H 8
expect 0 'camera is inside a solid' "$work/in.png" -- render "$work/inside.scad" -o "$work/in.png" -W 8 -H 8
# placed at its light() call, as the language's warnings are
expect 0 'inside.scad:1:48: warning: light 1 at [0, 0, 0.5] is inside a solid' "$work/in2.png" \
    -- render "$work/inside.scad" -o "$work/in2.png" -W 8 -H 8
# a light inside an open tube lights the world through its ends: no warning
echo 'light(position = [0, 0, 0]); cylinder(h = 2, r = 1, center = true, open = true);' \
    >"$work/opentube.scad"
expect 0 '' "$work/ot.png" -- render "$work/opentube.scad" -o "$work/ot.png" -W 8 -H 8
if grep -q 'inside a solid' "$work/err"; then
    echo "FAIL: a light inside an open tube is warned about"; fail=$((fail + 1))
else
    pass=$((pass + 1))
fi
# --strict makes the renderer's own warnings errors too, and writes nothing
expect 65 'error: the scene has no solids' "!$work/es.png" -- render --strict "$work/empty.scad" \
    -o "$work/es.png" -W 8 -H 8
expect 65 'error: the camera is inside a solid' "!$work/is.png" -- render --strict \
    "$work/inside.scad" -o "$work/is.png" -W 8 -H 8
expect 65 'expected' "!$work/syn.png" -- render "$work/syntax.scad" -o "$work/syn.png"
expect 64 '-W needs' "!$work/b.png" -- render "$s" -o "$work/b.png" -W 0
expect 64 '-H needs' "!$work/b.png" -- render "$s" -o "$work/b.png" -H -3
expect 64 '--imgsize needs' "!$work/b.png" -- render "$s" -o "$work/b.png" --imgsize=100000,10
expect 64 'more than' "!$work/b.png" -- render "$s" -o "$work/b.png" --imgsize=30000,30000
expect 64 '--imgsize needs' "!$work/b.png" -- render "$s" -o "$work/b.png" --imgsize=abc
expect 64 'image format' "!$work/b.jpg" -- render "$s" -o "$work/b.jpg"
expect 0 '' "$work/up.PNG" -- render "$s" -o "$work/up.PNG" -W 8 -H 6
head -c 8 "$work/up.PNG" | od -c | grep -q 'P   N   G' ||
    { echo "FAIL: -o up.PNG did not write a PNG"; fail=$((fail + 1)); }
# two images into one file would lose the first
expect 64 'name the same file' "!$work/same.png" -- render "$s" -o "$work/same.png" \
    --depth "$work/same.png" -W 8 -H 6
# also when spelt differently: through ./ or .., or an existing file reached by a link
expect 64 'name the same file' "!$work/same.png" -- render "$s" -o "$work/same.png" \
    --normals "$work/./same.png" -W 8 -H 6
expect 64 'name the same file' "!$work/same.png" -- render "$s" -o "$work/same.png" \
    --ids "$work/../$(basename "$work")/same.png" -W 8 -H 6
expect 0 '' "$work/first.png" -- render "$s" -o "$work/first.png" -W 8 -H 6
ln -s first.png "$work/link.png"
expect 64 'name the same file' '' -- render "$s" -o "$work/first.png" --depth "$work/link.png" \
    -W 8 -H 6
expect 74 'cannot write' '' -- render "$s" -o "$work/no/such/dir/b.png"
expect 64 '--camera needs' '' -- render "$s" -o "$work/b.png" --camera=1,2,3
expect 64 '--threads needs' '' -- render "$s" -o "$work/b.png" --threads=-1
expect 64 '--aa is' '' -- render "$s" -o "$work/b.png" --aa=maybe
expect 64 'unknown option' '' -- render "$s" -o "$work/b.png" --bogus
expect 64 'missing FILE' '' -- render -o "$work/b.png"
expect 64 'give -o' '' -- render "$s"
mkdir -p "$work/ro" && chmod 555 "$work/ro"
if [ "$(id -u)" != 0 ]; then  # root writes anywhere
    expect 74 'cannot write' "!$work/ro/b.png" -- render "$s" -o "$work/ro/b.png" -W 4 -H 4
fi
# an existing file is replaced whole, or kept when the render fails
echo old >"$work/keep.png"
expect 65 '' '' -- render "$work/syntax.scad" -o "$work/keep.png"
grep -q old "$work/keep.png" || { echo "FAIL: a failed render touched its output"; fail=$((fail + 1)); }
expect 0 '' "$work/keep.png" -- render "$s" -o "$work/keep.png" -W 4 -H 4
# meshes: an open polyhedron is drawn as a surface with a warning naming its first bad edge;
# as a solid (in a difference or intersection) it is an error, as is a polygon
T='[[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]'
echo "polyhedron($T, [[0, 1, 2], [0, 3, 1], [0, 2, 3]]);" >"$work/open.scad"
echo "difference() { sphere(2);
    polyhedron($T, [[0, 1, 2], [0, 3, 1], [0, 2, 3]]); }" >"$work/opensolid.scad"
echo "intersection() { sphere(2); polygon3d($T); }" >"$work/polysolid.scad"
echo "polyhedron($T, [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 2, 3]]);" >"$work/miswound.scad"
expect 0 'open.scad:1:1: warning: polyhedron is not a closed solid (edge 1 -> 2 belongs to one face only): it is drawn as a surface' \
    "$work/open.png" -- render "$work/open.scad" -o "$work/open.png" -W 8 -H 8
expect 65 'open.scad:1:1: error: polyhedron is not a closed solid' "!$work/open2.png" -- \
    render "$work/open.scad" -o "$work/open2.png" -W 8 -H 8 --strict
expect 65 'opensolid.scad:2:5: error: polyhedron is not a closed solid (edge 1 -> 2 belongs to one face only): it cannot be used in difference()' \
    "!$work/os.png" -- render "$work/opensolid.scad" -o "$work/os.png" -W 8 -H 8
expect 65 'polysolid.scad:1:29: error: polygon3d is a surface, not a solid: it cannot be used in intersection()' \
    "!$work/ps.png" -- render "$work/polysolid.scad" -o "$work/ps.png" -W 8 -H 8
expect 0 '(edge 1 -> 2 is traversed the same way by two faces)' "$work/mw.png" -- \
    render "$work/miswound.scad" -o "$work/mw.png" -W 8 -H 8
# warnings of two kinds: each kind's first, with its own count of the others
echo "polyhedron($T, [[0, 1, 2], [0, 3, 1], [0, 2, 3]]);
translate([3, 0, 0]) polyhedron($T, [[0, 1, 2], [0, 3, 1], [0, 2, 3]]);
sphere(0 / 0); translate([0, 3, 0]) polyhedron($T, [[0, 1, 2], [0, 3, 1], [0, 2, 3]]);" \
    >"$work/kinds.scad"
expect 0 'kinds.scad:1:1: warning: polyhedron is not a closed solid (edge 1 -> 2 belongs to one face only): it is drawn as a surface (and 2 more such warnings)' \
    "$work/kinds.png" -- render "$work/kinds.scad" -o "$work/kinds.png" -W 8 -H 8
if grep -qF 'kinds.scad:3:1: warning: sphere has a parameter that is not a finite number: it is left out' "$work/err" &&
    ! grep -q 'finite number: it is left out (and' "$work/err"; then
    pass=$((pass + 1))
else
    echo "FAIL: warnings of two kinds"; sed 's/^/    /' "$work/err"; fail=$((fail + 1))
fi
# a difference nested 30,000 deep: the kernel builds, bounds and evaluates trees
# recursively, and on the default 8 MiB stack this crashed near 10,000 levels (render and
# pov); the command and the render threads now have stacks for CSG_MAX_DEPTH levels.  The
# chain must draw what one flat difference of the same 30,000 cutters draws (the cutters
# in a BVH, not nested), on one thread and on two, and the cutters must show.
echo 'module d(n) { if (n > 0) difference() { d(n - 1);
    translate([1, 1, 1] * (0.6 - n * 1e-5)) cube(0.6); } else cube(2, center = true); }
light(position = [5, -4, 3]);
d(30000);' >"$work/deep.scad"
echo 'light(position = [5, -4, 3]);
difference() { cube(2, center = true);
    for (i = [0:99], j = [0:299]) translate([1, 1, 1] * (0.6 - (i * 300 + j + 1) * 1e-5))
        cube(0.6); }' >"$work/flat.scad"
echo 'light(position = [5, -4, 3]); cube(2, center = true);' >"$work/cube.scad"
expect 0 '' "$work/deep1.png" -- render "$work/deep.scad" -o "$work/deep1.png" -W 64 -H 48 \
    --threads 1
expect 0 '' "$work/deep2.png" -- render "$work/deep.scad" -o "$work/deep2.png" -W 64 -H 48 \
    --threads 2
expect 0 '' "$work/deep.pov" -- pov "$work/deep.scad" -o "$work/deep.pov" -W 64 -H 48
expect 0 '' "$work/flat.png" -- render "$work/flat.scad" -o "$work/flat.png" -W 64 -H 48
expect 0 '' "$work/cube.png" -- render "$work/cube.scad" -o "$work/cube.png" -W 64 -H 48
if cmp -s "$work/deep1.png" "$work/deep2.png" && cmp -s "$work/deep1.png" "$work/flat.png" &&
    ! cmp -s "$work/deep1.png" "$work/cube.png"; then
    pass=$((pass + 1))
else
    echo "FAIL: the 30,000-deep difference does not draw what the flat one draws"
    fail=$((fail + 1))
fi
# deeper than CSG_MAX_DEPTH (100,000 levels: an if, a union and a module call each level)
echo 'module d(n) { if (n > 0) union() { d(n - 1); } else cube(); }
d(34000);' >"$work/deeper.scad"
expect 65 'deeper.scad:1:15: error: solids and operations nested more than 100000 levels deep' \
    "!$work/deeper.png" -- render "$work/deeper.scad" -o "$work/deeper.png" -W 8 -H 8 \
    --max-depth 400000
# the language's limits, as qcsg check takes them
expect 65 "deep.scad:1:41: error: Recursion detected calling module 'd'" "!$work/md.png" -- \
    render "$work/deep.scad" -o "$work/md.png" -W 8 -H 8 --max-depth 50
expect 65 'the scene has more than 2 solids' "!$work/mn.png" -- \
    render "$work/flat.scad" -o "$work/mn.png" -W 8 -H 8 --max-nodes 2
expect 64 '--max-depth needs a whole number' '' -- render "$s" -o "$work/b.png" --max-depth 0

echo "render cli tests: $pass passed, $fail failed"
[ $fail -eq 0 ]
