#!/usr/bin/env bash
# cli.sh - hostile command lines and inputs the .scad runner cannot express: usage errors,
# unreadable and odd input files, standard input, binary files, and the atomic echo log.
# Run as QCSG=build/qcsg tests/errors/cli.sh; prints failures and exits 1 if any.
set -u
QCSG=${QCSG:-build/qcsg}
QCSG=$(cd "$(dirname "$QCSG")" && pwd)/$(basename "$QCSG")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
pass=0
fail=0

# expect NAME RC STDERR-SUBSTRING -- ARGS... : runs qcsg ARGS (stdin from $IN, default
# /dev/null) and checks its exit status and that stderr contains the text.
expect() {
    local name=$1 want=$2 text=$3
    shift 4
    timeout 60 "$QCSG" "$@" < "${IN:-/dev/null}" > out 2> err
    local rc=$?
    if [ "$rc" -ne "$want" ]; then
        echo "FAIL $name: exit $rc, want $want"; sed 's/^/      /' err | head -5
        fail=$((fail + 1)); return 1
    fi
    if [ -n "$text" ] && ! grep -qF -- "$text" err; then
        echo "FAIL $name: stderr lacks: $text"; sed 's/^/      /' err | head -5
        fail=$((fail + 1)); return 1
    fi
    pass=$((pass + 1))
}

# ok NAME CONDITION... : a further check of the last run.
ok() {
    local name=$1
    shift
    if "$@"; then pass=$((pass + 1)); else echo "FAIL $name"; fail=$((fail + 1)); fi
}

errors() { grep -cE '^[^ ]+:[0-9]+:[0-9]+: error: |^qcsg: error: ' err; }
no_temps() { ! ls -a | grep -q '\.tmp'; }

printf 'cube(1);\n' > ok.scad
printf 'echo(x);\n' > echo-x.scad

# ---- usage errors: exit 64, one "qcsg: error:" line and a pointer to --help
expect no-args 64 "qcsg: error: missing COMMAND or FILE" --
expect no-file 64 "qcsg: error: missing FILE" -- check
expect unknown-option 64 "qcsg: error: unknown option '--bogus'" -- check --bogus ok.scad
expect unknown-command 64 "qcsg: error: unknown command 'chek' (the commands are check, dump, render, pov and compare)" -- chek ok.scad
expect two-files 64 "qcsg: error: unexpected argument 'ok.scad' (give one FILE)" -- check ok.scad ok.scad
expect no-output 64 "give a command (check, dump) or -o OUT.echo|OUT.csg for 'ok.scad'" -- ok.scad
expect bad-format 64 "cannot tell the output format of 'x.stl' (use .echo, .csg, .png or .ppm)" -- ok.scad -o x.stl
expect empty-output 64 "qcsg: error: -o needs a file name" -- ok.scad -o ''
expect option-no-value 64 "qcsg: error: option '-D' needs a value" -- check ok.scad -D
expect define-no-equals 64 "qcsg: error: -D needs name=value, got 'x' (no '=')" -- check -D x ok.scad
expect define-joined-no-equals 64 "qcsg: error: -D needs name=value, got 'x' (no '=')" -- check -Dx ok.scad
expect define-no-name 64 "qcsg: error: -D needs name=value, got '=3' (no name before '=')" -- check -D =3 ok.scad
expect define-bad-name 64 "'a-b' is not a variable name" -- check -D a-b=3 ok.scad
expect define-empty-value 64 "got 'x=' (the value is empty)" -- check -D x= ok.scad
expect memory-not-number 64 "qcsg: error: --max-memory needs a positive whole number, got 'abc'" -- check --max-memory abc ok.scad
expect memory-zero 64 "--max-memory needs a positive whole number, got '0'" -- check --max-memory=0 ok.scad
expect memory-negative 64 "--max-memory needs a positive whole number, got '-5'" -- check --max-memory -5 ok.scad
expect memory-suffix 64 "--max-memory needs a positive whole number, got '64M'" -- check --max-memory 64M ok.scad
expect memory-huge 64 "--max-memory takes at most" -- check --max-memory 99999999999999 ok.scad
expect memory-overflow 64 "--max-memory needs a positive whole number" -- check --max-memory 99999999999999999999999 ok.scad
expect memory-no-value 64 "qcsg: error: option '--max-memory' needs a value" -- check ok.scad --max-memory
expect depth-not-number 64 "--max-depth needs a positive whole number, got 'deep'" -- check --max-depth deep ok.scad
expect nodes-zero 64 "--max-nodes needs a positive whole number, got '0'" -- check --max-nodes 0 ok.scad
expect help 0 "" -- --help
ok help-text grep -q '^usage: qcsg' out
expect version 0 "" -- --version
ok version-text grep -q '^qcsg ' out
expect usage-one-error 64 "Try 'qcsg --help'." -- check --bogus ok.scad
ok usage-one-error-count [ "$(errors)" -eq 1 ]

# ---- good forms of the options
expect define 0 "" -- check -D x=3 echo-x.scad
ok define-value grep -qx 'ECHO: 3' out
expect define-joined 0 "" -- check -Dx=4 echo-x.scad
ok define-joined-value grep -qx 'ECHO: 4' out
expect memory-equals 0 "" -- check --max-memory=16 ok.scad

# ---- input files: exit 74 for what cannot be read
expect missing-file 74 "qcsg: error: cannot read 'nope.scad': No such file or directory" -- check nope.scad
expect missing-dir 74 "cannot read 'no/such/dir.scad': No such file or directory" -- check no/such/dir.scad
mkdir adir
expect directory 74 "qcsg: error: cannot read 'adir': is a directory" -- check adir
if [ "$(id -u)" -ne 0 ]; then  # root reads everything
    printf 'cube(1);\n' > locked.scad
    chmod 000 locked.scad
    expect unreadable 74 "cannot read 'locked.scad': Permission denied" -- check locked.scad
fi
expect dev-zero 65 "cannot read '/dev/zero': it is larger than the memory limit (16 MiB; raise it with --max-memory)" -- check --max-memory 16 /dev/zero
expect empty-file 0 "" -- check /dev/null

# ---- standard input
printf 'echo("from stdin");\n' > in.scad
IN=in.scad expect stdin 0 "" -- check -
ok stdin-echo grep -qx 'ECHO: "from stdin"' out
printf 'x = [1, 2;\n' > bad-in.scad
IN=bad-in.scad expect stdin-syntax 65 "<stdin>:1:10: error: expected ',' or ']', found ';'" -- check -
ok stdin-one-error [ "$(errors)" -eq 1 ]
IN=adir expect stdin-directory 74 "qcsg: error: cannot read standard input: Is a directory" -- check -
IN=in.scad expect stdin-echo-log 0 "" -- - -o stdin.echo
ok stdin-echo-log-text grep -qx 'ECHO: "from stdin"' stdin.echo

# ---- binary and NUL input in the main file: one error each, not twenty
{ printf '\377'; head -c 3000 /dev/urandom | tr '\n' '\0'; } > random.scad
expect binary 65 "random.scad:1:1: error: this is not a script: it holds binary data (byte 0xff)" -- check random.scad
ok binary-one-error [ "$(errors)" -eq 1 ]
printf 'x = 1;\0\ny = 2;\n' > nul.scad
expect nul 65 "nul.scad:1:7: error: unexpected NUL byte (a script is text)" -- check nul.scad
ok nul-one-error [ "$(errors)" -eq 1 ]
printf 'x = 1;\0\0\0\0\0\0\0\0\0\0;\n' > nuls.scad
expect nul-run 65 "nuls.scad:1:7: error: this is not a script: it holds binary data (byte 0x00)" -- check nuls.scad
ok nul-run-one-error [ "$(errors)" -eq 1 ]
ok no-raw-nul-on-terminal sh -c '! tr -d "\n" < err | grep -qaP "\x00"'
printf 'x = "\033]0;pwned\007";\ny = ;\n' > esc.scad
expect escape-in-source 65 "esc.scad:2:5: error: expected an expression, found ';'" -- check esc.scad
ok escape-line-shown-safely sh -c '! grep -qaP "\x1b" err'
printf '\033[2J' > esc-name.scad
expect escape-file 65 "esc-name.scad:1:1: error: unexpected control character 0x1b" -- check esc-name.scad
ok escape-file-safe sh -c '! grep -qaP "\x1b" err'

# ---- the echo log (-o x.echo) is written whole or not at all
printf 'echo("one");\necho("two");\n' > two.scad
expect log-written 0 "" -- two.scad -o two.echo
ok log-content sh -c 'printf "ECHO: \"one\"\nECHO: \"two\"\n" | cmp -s - two.echo'
ok log-no-temps no_temps
# the format by the ending in any case, as OpenSCAD takes -o x.CSG or x.Echo
expect log-upper-case 0 "" -- two.scad -o two.Echo
ok log-upper-case-content grep -qx 'ECHO: "two"' two.Echo
expect csg-upper-case 0 "" -- ok.scad -o ok.CSG
ok csg-upper-case-written test -s ok.CSG
printf 'echo("before");\nassert(false, "stop");\n' > fails.scad
expect log-on-error 65 "fails.scad:2:1: error: Assertion 'false' failed: \"stop\"" -- fails.scad -o fails.echo
ok log-on-error-whole sh -c 'grep -qx "ECHO: \"before\"" fails.echo && grep -q "^ERROR: Assertion .false. failed: \"stop\" in file fails.scad, line 2$" fails.echo'
echo "old log" > nodir.echo
expect log-no-dir 74 "qcsg: error: cannot write 'no/such/x.echo': No such file or directory" -- two.scad -o no/such/x.echo
ok log-no-dir-no-temps no_temps
mkdir isdir.echo
expect log-is-dir 74 "qcsg: error: cannot write 'isdir.echo'" -- two.scad -o isdir.echo
ok log-is-dir-kept [ -d isdir.echo ]
ok log-is-dir-no-temps no_temps
# a run killed half-way leaves the old log as it was
printf 'for (i = [0:9998]) for (j = [0:9998]) echo(i, j);\n' > long.scad
echo "old log" > long.echo
(timeout -s KILL 1 "$QCSG" long.scad -o long.echo > /dev/null 2>&1; true) 2> /dev/null
ok log-killed-kept sh -c '[ "$(cat long.echo)" = "old log" ]'
ok log-killed-no-temps no_temps
# a log that outgrows the memory limit is not written at all
printf 'for (i = [0:9998]) echo(str([for (j = [0:99]) "abcdefghij"]));\n' > big.scad
echo "old log" > big.echo
expect log-too-big 65 "qcsg: error: the echo log passed the memory limit (4 MiB; raise it with --max-memory): 'big.echo' is not written" -- big.scad -o big.echo --max-memory 4
ok log-too-big-kept sh -c '[ "$(cat big.echo)" = "old log" ]'
ok log-too-big-no-temps no_temps

# ---- the tree (-o x.csg) is written only by a run without errors
echo "old tree" > fails.csg
expect csg-on-error 65 "Assertion 'false' failed" -- fails.scad -o fails.csg
ok csg-on-error-kept sh -c '[ "$(cat fails.csg)" = "old tree" ]'
expect csg-written 0 "" -- ok.scad -o ok.csg
ok csg-content grep -q '^cube(size = \[1, 1, 1\], center = false);$' ok.csg
ok csg-no-temps no_temps

# ---- include chains: 70 files each including the next stop at 64 with one error
mkdir chain
for i in $(seq 0 69); do printf 'include <c%d.scad>\n' $((i + 1)) > chain/c$i.scad; done
printf 'cube(1);\n' > chain/c70.scad
expect include-depth 65 "c64.scad:1:1: error: includes nested more than 64 files deep" -- check chain/c0.scad
ok include-depth-one-error [ "$(errors)" -eq 1 ]
ok include-depth-outermost grep -qF "chain/c0.scad:1:1: note: included from here" err
ok include-depth-chain-cut grep -qF "qcsg: note: ... 56 more levels of include ..." err

# ---- qcsg dump to standard output keeps the tree clean: ECHO lines go to stderr
printf 'echo("note");\ncube(1);\n' > echoing.scad
expect dump-echo 0 "" -- dump echoing.scad
ok dump-echo-not-in-tree [ "$(head -1 out)" = "cube(size = [1, 1, 1], center = false);" ]
ok dump-echo-on-stderr grep -qxF 'ECHO: "note"' err

# ---- write errors on standard output
if [ -w /dev/full ]; then
    timeout 60 "$QCSG" dump ok.scad > /dev/full 2> err < /dev/null
    ok dump-full [ $? -eq 74 ]
    ok dump-full-message grep -qF "qcsg: error: cannot write to standard output: No space left on device" err
    timeout 60 "$QCSG" check two.scad > /dev/full 2> err < /dev/null
    ok check-full [ $? -eq 74 ]
    ok check-full-message grep -qF "cannot write to standard output" err
fi

# import() in a library, as OpenSCAD 2021.01 resolves and writes it: a used file's names from
# its own folder, an included file's from the folder of the script including it; the tree
# names the file from the main script's folder, normalised
mkdir -p imp/sub/deep
printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' \
    >imp/sub/t.stl
echo 'module part() import("t.stl");' >imp/sub/lib.scad
echo 'include <deep/inner.scad>' >imp/sub/outer.scad
echo 'module part2() import("t.stl");' >imp/sub/deep/inner.scad
printf 'use <sub/./deep/../lib.scad>\npart();\n' >imp/used.scad
printf 'use <sub/outer.scad>\npart2();\n' >imp/usedinc.scad
printf 'include <sub/lib.scad>\npart();\n' >imp/included.scad
expect import-used 0 "" -- imp/used.scad -o imp/used.csg
ok import-used-path grep -qF 'import(file = "sub/t.stl"' imp/used.csg
expect import-used-include 0 "" -- imp/usedinc.scad -o imp/usedinc.csg
ok import-used-include-path grep -qF 'import(file = "sub/t.stl"' imp/usedinc.csg
(cd imp/sub && timeout 60 "$QCSG" ../used.scad -o ../fromsub.csg 2>/dev/null)
ok import-path-from-main grep -qF 'import(file = "sub/t.stl"' imp/fromsub.csg
expect import-included 65 "import(\"t.stl\"): cannot read 'imp/t.stl': No such file or directory (an included file's import() takes names from the folder of the script including it, as OpenSCAD's does: 'imp/sub/t.stl' is not looked at)" \
    -- imp/included.scad -o imp/included.csg
cp imp/sub/t.stl imp/t.stl
expect import-included-main 0 "" -- imp/included.scad -o imp/included.csg
ok import-included-path grep -qF 'import(file = "t.stl"' imp/included.csg

echo "cli tests: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
