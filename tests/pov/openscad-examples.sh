#!/usr/bin/env bash
# openscad-examples.sh - OpenSCAD 2021.01's own example scripts (Debian's openscad package,
# /usr/share/openscad/examples), run unchanged through `qcsg compare` by tests/pov/run.sh:
# scripts written by OpenSCAD's authors for its users, not for qcsg, must render
# bit-identical with POV-Ray.  Those left out, each with its reason:
#   example007, 008, 009, 013, 015  import() a DXF drawing (2D), which qcsg does not read:
#                                   they stop with exit 65 (docs/language.md, section 23)
#   example016                      two cutters of a difference share faces there, and
#                                   POV-Ray speckles them (each tests a point on the other's
#                                   face as inside or not by rounding); qcsg's coincident-face
#                                   rule removes such faces whole (docs/pov.md, "Flush faces")
# Every other example is run; fewer than 40 found is a failure, not a pass.
#   usage: tests/pov/openscad-examples.sh [-W W -H H]
#   env:   QCSG (default build/qcsg), OPENSCAD_EXAMPLES (default /usr/share/openscad/examples)
set -u
cd "$(dirname "$0")/../.."
dir=${OPENSCAD_EXAMPLES:-/usr/share/openscad/examples}
[ -d "$dir" ] || { echo "openscad examples: $dir not found (make deps installs openscad)"; exit 1; }
files=()
for f in "$dir"/*/*.scad; do
    case $(basename "$f" .scad) in
        example007 | example008 | example009 | example013 | example015 | example016) ;;
        *) files+=("$f") ;;
    esac
done
[ ${#files[@]} -ge 40 ] || { echo "openscad examples: only ${#files[@]} found in $dir"; exit 1; }
exec tests/pov/run.sh "$@" "${files[@]}"
