#!/usr/bin/env bash
# check-examples.sh - keeps docs/language.md honest: every example in it is a file under
# docs/examples/ that `qcsg check` runs with exit 0, and every output shown is what qcsg prints.
#
# Markers in the markdown (HTML comments, invisible when rendered) say what a fenced block is:
#   <!-- example: NAME -->           an ```openscad block equal to docs/examples/NAME.scad
#   <!-- output: check NAME ARGS --> a block equal to the stdout of `qcsg check NAME.scad ARGS`
#   <!-- output: dump NAME ARGS -->  a block equal to the stdout of `qcsg dump NAME.scad ARGS`
#   <!-- console -->                 a ```console block: each "$ command" line is run by bash in
#                                    docs/examples with qcsg on PATH; the lines up to the next
#                                    "$ " line must equal its stdout and stderr together
# An ```openscad block without an example marker is an error: nothing goes unchecked.
# Usage: docs/check-examples.sh [path/to/qcsg]        (default build/qcsg)
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
qcsg=${1:-$root/build/qcsg}
[ -x "$qcsg" ] || { echo "docs: no qcsg binary at $qcsg (run make first)"; exit 1; }
qcsg=$(cd "$(dirname "$qcsg")" && pwd)/$(basename "$qcsg")
doc=$root/docs/language.md
ex=$root/docs/examples
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
nblocks=0

bad() { echo "FAIL: $*"; fail=$((fail + 1)); }

# Drops trailing empty lines, so a block need not show the .csg format's final blank line.
trim() { sed -e ':a' -e '/^\n*$/{$d;N;ba' -e '}' "$1"; }

# Split the document into numbered blocks with an index "N kind argument line", the fields
# separated by the unit separator (\037): an argument may hold blanks, or be empty.
awk -v dir="$tmp" '
    /^<!-- (example|output|console)(:.*)? -->$/ {
        m = $0; sub(/^<!-- /, "", m); sub(/ -->$/, "", m)
        kind = m; arg = ""
        if (index(m, ":")) { kind = substr(m, 1, index(m, ":") - 1); arg = substr(m, index(m, ":") + 2) }
        pending = 1; next
    }
    /^```/ && !inblock {
        lang = substr($0, 4); n++; inblock = 1; file = dir "/block" n
        printf "" > file
        if (pending) printf "%d\037%s\037%s\037%d\n", n, kind, arg, NR > (dir "/index")
        else if (lang == "openscad") printf "%d\037unmarked\037\037%d\n", n, NR > (dir "/index")
        pending = 0; next
    }
    /^```/ && inblock { inblock = 0; close(file); next }
    inblock { print > file; next }
    /[^ \t]/ { pending = 0 }
' "$doc"

run_console() {  # block file, line: runs each "$ cmd" and compares its output
    local blk=$1 line=$2 cmd=""
    : > "$tmp/want"
    while IFS= read -r l || [ -n "$l" ]; do
        if [[ $l == '$ '* ]]; then
            [ -n "$cmd" ] && console_one "$cmd" "$line"
            cmd=${l#\$ }
            : > "$tmp/want"
        else
            printf '%s\n' "$l" >> "$tmp/want"
        fi
    done < "$blk"
    [ -n "$cmd" ] && console_one "$cmd" "$line"
}

# Commands run in a copy of the examples, so the files they write do not land in docs/.
console_one() {
    rm -rf "$tmp/ex" && cp -r "$ex" "$tmp/ex"
    (cd "$tmp/ex" && PATH="$(dirname "$qcsg"):$PATH" bash -c "$1") < /dev/null > "$tmp/got" 2>&1
    if ! diff <(trim "$tmp/want") <(trim "$tmp/got") > "$tmp/diff"; then
        bad "language.md:$2: console output of '$1' differs (< doc, > qcsg)"
        head -10 "$tmp/diff" | sed 's/^/    /'
    fi
}

while IFS=$'\037' read -r n kind arg line; do
    nblocks=$((nblocks + 1))
    blk=$tmp/block$n
    case $kind in
    unmarked)
        bad "language.md:$line: an openscad block without an <!-- example: NAME --> marker" ;;
    example)
        f=$ex/$arg.scad
        if [ ! -f "$f" ]; then bad "language.md:$line: no file docs/examples/$arg.scad"; continue; fi
        if ! diff -q "$blk" "$f" > /dev/null; then
            bad "language.md:$line: block differs from docs/examples/$arg.scad"
            diff "$blk" "$f" | head -6 | sed 's/^/    /'
        fi ;;
    output)
        read -r mode name rest <<< "$arg"
        # shellcheck disable=SC2086
        (cd "$ex" && "$qcsg" "$mode" "$name.scad" $rest) < /dev/null > "$tmp/got" 2> /dev/null
        if ! diff <(trim "$blk") <(trim "$tmp/got") > "$tmp/diff"; then
            bad "language.md:$line: output of 'qcsg $mode $name.scad $rest' differs (< doc, > qcsg)"
            head -10 "$tmp/diff" | sed 's/^/    /'
        fi ;;
    console)
        run_console "$blk" "$line" ;;
    esac
done < "$tmp/index"

# Every example file, libraries included, must evaluate cleanly.
nfiles=0
while IFS= read -r f; do
    nfiles=$((nfiles + 1))
    (cd "$(dirname "$f")" && "$qcsg" check "$(basename "$f")") < /dev/null > /dev/null 2> "$tmp/err"
    rc=$?
    [ $rc -eq 0 ] || { bad "${f#"$root"/}: qcsg check exits $rc"; head -4 "$tmp/err" | sed 's/^/    /'; }
    name=${f#"$ex"/}
    name=${name%.scad}
    case $name in lib/*) continue ;; esac
    grep -q "^<!-- example: $name -->$" "$doc" || bad "${f#"$root"/}: not shown in language.md"
done < <(find "$ex" -name '*.scad' | sort)

echo "docs: $nblocks blocks, $nfiles example files, $fail failures"
[ $fail -eq 0 ]
