#!/usr/bin/env bash
# openscad-regen.sh - regenerates the oracle files of script tests with OpenSCAD 2021.01:
# FILE.echo (openscad -o FILE.echo) and FILE.csg (openscad -o FILE.csg) for every test that
# already has them in tests/lang (tests/ext holds qcsg-only expectations, written by hand),
# or for the files named on the command line.  Run it on purpose only:
# the committed outputs are what `make test` holds qcsg to.
#   tests/openscad-regen.sh                 refresh every existing .echo/.csg oracle
#   tests/openscad-regen.sh t.scad [...]    (re)make t.echo for these (add --csg for t.csg)
#   tests/openscad-regen.sh --verify        check the committed oracles still match openscad
set -u
command -v openscad >/dev/null || { echo "openscad is not installed (make deps)"; exit 1; }
mode=write
csg=0
files=()
for a in "$@"; do
    case $a in --verify) mode=verify ;; --csg) csg=1 ;; *) files+=("$a") ;; esac
done
if [ ${#files[@]} -eq 0 ]; then
    while IFS= read -r f; do files+=("${f%.*}.scad"); done < <(ls tests/lang/*.echo tests/lang/*.csg 2>/dev/null | sort -u)
fi
bad=0
for t in "${files[@]}"; do
    base=${t%.scad}
    args=$(sed -n 's|^// args: ||p' "$t" | tr '\n' ' ')
    for ext in echo csg; do
        if [ "$ext" = csg ] && [ $csg = 0 ] && [ ! -f "$base.csg" ]; then continue; fi
        if [ "$ext" = echo ] && [ "$mode" = verify ] && [ ! -f "$base.echo" ]; then continue; fi
        out=$(mktemp --suffix=.$ext)
        # shellcheck disable=SC2086
        (cd "$(dirname "$t")" && openscad "$(basename "$t")" -o "$out" $args >/dev/null 2>&1)
        if [ "$mode" = verify ]; then
            cmp -s "$out" "$base.$ext" || { echo "oracle out of date: $base.$ext"; bad=1; }
        else
            mv "$out" "$base.$ext"
        fi
        rm -f "$out"
    done
done
exit $bad
