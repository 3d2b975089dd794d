#!/usr/bin/env bash
# run-scripts.sh - runs every script test through the real binary ($QCSG) and checks it.
#
# A test is FILE.scad.  What it asserts comes from files beside it and comments in it:
#   FILE.echo       qcsg FILE.scad -o out.echo must write exactly this (OpenSCAD's own
#                   output, made by tests/openscad-regen.sh; regenerate only on purpose)
#   FILE.csg        qcsg FILE.scad -o out.csg must write exactly this (likewise)
#   FILE.out        qcsg check FILE.scad must print exactly this on stdout
#   // expect-echo: text        (in order, all of them) stdout is exactly these "ECHO: text"
#   // args: ...                extra command-line arguments (word-split)
#   // expect-exit: N           the exit status (default 0)
#   // expect-error: L:C: msg   stderr has "FILE:L:C: error: msg"
#   // expect-warning: L:C: msg stderr has "FILE:L:C: warning: msg"
#   // expect-note: L:C: msg    stderr has "FILE:L:C: note: msg"
#   // expect-stderr: text      stderr contains text
# With any expect-error, stderr must hold exactly that many "error:" lines (no cascades).
# A test with no expectation at all is itself a failure: nothing may pass by accident.
set -u
QCSG=${QCSG:-build/qcsg}
pass=0
fail=0
failed=()
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

check_one() {
    local t=$1 base=${1%.scad} ok=1 what=0 reason=""
    local args exit_want
    args=$(sed -n 's|^// args: ||p' "$t" | tr '\n' ' ')
    exit_want=$(sed -n 's|^// expect-exit: *||p' "$t" | head -1)
    exit_want=${exit_want:-0}
    if [ -f "$base.echo" ]; then
        what=1
        rm -f "$tmp/out.echo"
        # shellcheck disable=SC2086
        (cd "$(dirname "$t")" && timeout 60 "$QCSG_ABS" "$(basename "$t")" -o "$tmp/out.echo" $args \
            >/dev/null 2>"$tmp/echo.err")
        local rc=$?
        if [ "$rc" -ne "$exit_want" ]; then ok=0; reason="echo run exit $rc, want $exit_want"; fi
        if [ $ok = 1 ] && ! cmp -s "$tmp/out.echo" "$base.echo"; then
            ok=0; reason="echo output differs from $(basename "$base").echo"
            diff "$base.echo" "$tmp/out.echo" | head -8 > "$tmp/why"
        fi
    fi
    if [ $ok = 1 ] && [ -f "$base.csg" ]; then
        what=1
        rm -f "$tmp/out.csg"
        # shellcheck disable=SC2086
        (cd "$(dirname "$t")" && timeout 60 "$QCSG_ABS" "$(basename "$t")" -o "$tmp/out.csg" $args \
            >/dev/null 2>/dev/null)
        if ! cmp -s "$tmp/out.csg" "$base.csg"; then
            ok=0; reason="csg output differs from $(basename "$base").csg"
            diff "$base.csg" "$tmp/out.csg" | head -8 > "$tmp/why"
        fi
    fi
    if [ $ok = 1 ]; then
        # shellcheck disable=SC2086
        (cd "$(dirname "$t")" && timeout 60 "$QCSG_ABS" check "$(basename "$t")" $args \
            >"$tmp/stdout" 2>"$tmp/stderr")
        local rc=$?
        local name
        name=$(basename "$t")
        if [ "$rc" -ge 124 ]; then ok=0; reason="crashed or hung (exit $rc)"; fi
        if [ $ok = 1 ] && [ "$rc" -ne "$exit_want" ]; then
            ok=0; reason="check exit $rc, want $exit_want"
        fi
        if grep -aq '^// expect-echo: ' "$t"; then
            what=1
            sed -n 's|^// expect-echo: |ECHO: |p' "$t" > "$tmp/want.out"
            if [ $ok = 1 ] && ! cmp -s "$tmp/stdout" "$tmp/want.out"; then
                ok=0; reason="stdout differs from the expect-echo lines"
                diff "$tmp/want.out" "$tmp/stdout" | head -8 > "$tmp/why"
            fi
        fi
        if [ $ok = 1 ] && [ -f "$base.out" ]; then
            what=1
            if ! cmp -s "$tmp/stdout" "$base.out"; then
                ok=0; reason="stdout differs from $(basename "$base").out"
                diff "$base.out" "$tmp/stdout" | head -8 > "$tmp/why"
            fi
        fi
        local nerr=0 kind rest line
        while IFS= read -r line; do
            kind=${line%%:*}
            rest=${line#*: }
            case $kind in
            "// expect-error") what=1; nerr=$((nerr + 1)); want="$name:${rest%%: *}: error: ${rest#*: }" ;;
            "// expect-warning") what=1; want="$name:${rest%%: *}: warning: ${rest#*: }" ;;
            "// expect-note") what=1; want="$name:${rest%%: *}: note: ${rest#*: }" ;;
            "// expect-stderr") what=1; want=$rest ;;
            "// expect-exit") what=1; continue ;;
            *) continue ;;
            esac
            if [ $ok = 1 ] && ! grep -qF -- "$want" "$tmp/stderr"; then
                ok=0; reason="stderr lacks: $want"
                head -12 "$tmp/stderr" > "$tmp/why"
            fi
        done < <(grep -aE '^// expect-(error|warning|note|stderr|exit):' "$t")
        if [ $ok = 1 ] && [ $nerr -gt 0 ]; then
            local got
            got=$(grep -cE '^[^ ]+:[0-9]+:[0-9]+: error: |^qcsg: error: ' "$tmp/stderr")
            if [ "$got" -ne "$nerr" ]; then
                ok=0; reason="$got errors reported, want $nerr"
                head -12 "$tmp/stderr" > "$tmp/why"
            fi
        fi
    fi
    if [ $ok = 1 ] && [ $what = 0 ]; then ok=0; reason="the test asserts nothing"; fi
    if [ $ok = 1 ]; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        failed+=("$t: $reason")
        if [ -s "$tmp/why" ]; then sed 's/^/      /' "$tmp/why" >> "$tmp/report"; fi
        echo "FAIL $t: $reason" >> "$tmp/report"
    fi
    rm -f "$tmp/why"
}

QCSG_ABS=$(cd "$(dirname "$QCSG")" && pwd)/$(basename "$QCSG")
: > "$tmp/report"
for dir in "$@"; do
    for t in "$dir"/*.scad; do
        [ -e "$t" ] || continue
        case $(basename "$t") in lib-*|inc-*) continue ;; esac  # helpers of other tests
        check_one "$t"
    done
done
cat "$tmp/report"
echo "script tests: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
