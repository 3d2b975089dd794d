# qcsg - one non-recursive Makefile.
#   make            the qcsg binary (build/qcsg)
#   make test       unit tests (Criterion) and script tests through the real binary
#   make check      the same tests under ASan + UBSan (build/asan/)
#   make demo       the default example (examples/logo.scad)
#   make examples   render every examples/*.scad into docs/gallery/NAME.png
#   make bench      benchmarks side by side with OpenSCAD / POV-Ray
#   make deps       install what building and testing need (Debian; idempotent, quiet)
#   make install PREFIX=/usr/local
#   make clean
#
# Module boundaries are enforced by include paths: csg/ sees only itself, lang/ sees csg/,
# render/ sees csg/, and only cli/ sees all three.  A forbidden #include fails to compile.

CC ?= cc
PREFIX ?= /usr/local
BUILD ?= build
OPT ?= -O3 -g
SAN ?=
WARN := -std=c11 -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes \
        -Wdouble-promotion -Wundef -Wwrite-strings -Werror
CPPFLAGS_ALL := -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE
# sqrt of a negative number is NaN without a call to libm to set errno (no code reads errno
# after a math function): the quadric test takes sqrt before it knows the discriminant's sign.
MATH := -fno-math-errno
CFLAGS_ALL := $(WARN) $(OPT) $(MATH) $(SAN) $(CPPFLAGS_ALL) -MMD -MP $(CFLAGS)
LDLIBS_ALL := -lpng -lm -lpthread $(LDLIBS)

INC_csg    := -Icsg
INC_lang   := -Ilang -Icsg
INC_render := -Irender -Icsg
INC_cli    := -Icli -Ilang -Icsg -Irender
INC_tests  := -Itests/unit -Ilang -Icsg -Irender

csg_SRC    := $(wildcard csg/*.c)
lang_SRC   := $(wildcard lang/*.c)
render_SRC := $(wildcard render/*.c)
cli_SRC    := $(wildcard cli/*.c)
unit_SRC   := $(wildcard tests/unit/*.c)

obj = $(patsubst %.c,$(BUILD)/%.o,$(1))
LIB_OBJ := $(call obj,$(csg_SRC) $(lang_SRC) $(render_SRC))
CLI_OBJ := $(call obj,$(cli_SRC))
UNIT_BIN := $(patsubst tests/unit/%.c,$(BUILD)/tests/%,$(unit_SRC))

.PHONY: all test check bench deps demo install clean depcheck test-unit test-noavx test-scripts \
        test-docs test-render test-pov examples test-examples
all: $(BUILD)/qcsg

$(BUILD)/csg/%.o: csg/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(INC_csg) -c $< -o $@
$(BUILD)/lang/%.o: lang/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(INC_lang) -c $< -o $@
$(BUILD)/render/%.o: render/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(INC_render) -c $< -o $@
$(BUILD)/cli/%.o: cli/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(INC_cli) -c $< -o $@
$(BUILD)/tests/%.o: tests/unit/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(INC_tests) -c $< -o $@

$(BUILD)/libqcsg.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BUILD)/qcsg: $(CLI_OBJ) $(BUILD)/libqcsg.a
	$(CC) $(OPT) $(SAN) $^ $(LDLIBS_ALL) -o $@

$(BUILD)/tests/%: $(BUILD)/tests/%.o $(BUILD)/libqcsg.a
	$(CC) $(OPT) $(SAN) $^ -lcriterion $(LDLIBS_ALL) -o $@

# Sources must not reach across modules with relative paths either.
depcheck:
	@! grep -nE '#include *"\.\./' csg/*.c csg/*.h lang/*.c lang/*.h cli/*.c \
	    $(wildcard render/*.c render/*.h) || { echo "relative include across modules"; exit 1; }
	@! grep -nE '#include *"(lang|render|interp|lexer|ast)\.h"' csg/*.c csg/*.h || \
	    { echo "csg/ must depend on nothing"; exit 1; }

test-unit: $(UNIT_BIN)
	@for t in $(UNIT_BIN); do $$t --jobs 2 || exit 1; done

test-scripts: $(BUILD)/qcsg
	@QCSG=$(BUILD)/qcsg tests/run-scripts.sh tests/lang tests/ext tests/errors && \
	    QCSG=$(BUILD)/qcsg tests/errors/cli.sh

test-docs: $(BUILD)/qcsg
	@docs/check-examples.sh $(BUILD)/qcsg

# The renderer's image tests: qcsg's image of every tests/render/*.scad against POV-Ray's
# image of its hand-written .pov twin (decoded pixels identical), then the render command's
# bad input.
$(BUILD)/tests/pngdiff: tests/render/pngdiff.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $< -lpng -o $@

test-render: $(BUILD)/qcsg $(BUILD)/tests/pngdiff
	@QCSG=$(BUILD)/qcsg PNGDIFF=$(BUILD)/tests/pngdiff tests/render/run.sh
	@QCSG=$(BUILD)/qcsg tests/render/cli.sh

# The gallery (issue 7): every examples/*.scad passes `qcsg check --strict` and renders a
# non-blank picture at 160x120 (tests/examples.sh).  `make examples` renders them at 640x480
# into docs/gallery/, whose PNGs are committed; new examples join by their file name alone.
test-examples: $(BUILD)/qcsg
	@QCSG=$(BUILD)/qcsg tests/examples.sh -W 160 -H 120

GALLERY := $(patsubst examples/%.scad,docs/gallery/%.png,$(wildcard examples/*.scad))
GALLERY_OPTS ?= -W 640 -H 480 --aa=adaptive
examples: $(GALLERY)
docs/gallery/%.png: examples/%.scad $(BUILD)/qcsg
	@mkdir -p $(@D)
	$(BUILD)/qcsg render -q $< -o $@ $(GALLERY_OPTS)

# The POV-Ray reference suite: qcsg compare on every tests/pov/*.scad and tests/render/*.scad
# against the real POV-Ray (bit-identical images), the same on OpenSCAD's own example
# scripts, then pov/compare's own cases and bad input.
test-pov: $(BUILD)/qcsg
	@QCSG=$(BUILD)/qcsg tests/pov/run.sh
	@QCSG=$(BUILD)/qcsg tests/pov/openscad-examples.sh
	@QCSG=$(BUILD)/qcsg tests/pov/cli.sh

# The paths of CPUs without AVX: the kernel's unit tests again, on a build of their own
# without the AVX copies (QCSG_NO_AVX), so the scalar forms and the one-ray-at-a-time
# fallbacks of the four-ray queries are built and checked too.
NOAVX_TESTS := test_kernel test_quadric test_bvh4
test-noavx:
	@$(MAKE) --no-print-directory BUILD=$(BUILD)/noavx CFLAGS="$(CFLAGS) -DQCSG_NO_AVX" \
	    $(patsubst %,$(BUILD)/noavx/tests/%,$(NOAVX_TESTS)) >/dev/null
	@for t in $(NOAVX_TESTS); do $(BUILD)/noavx/tests/$$t --jobs 2 || exit 1; done

test: depcheck all test-unit test-noavx test-scripts test-docs test-render test-pov test-examples

check:
	$(MAKE) BUILD=build/asan OPT="-O1 -g -fno-omit-frame-pointer" \
	    SAN="-fsanitize=address,undefined -fno-sanitize-recover=all" test

demo: all
	$(BUILD)/qcsg render examples/logo.scad -o build/logo.png
	@echo "wrote build/logo.png"

$(BUILD)/bench/kernel: bench/kernel.c $(BUILD)/libqcsg.a
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(INC_csg) $(filter %.c %.a,$^) $(LDLIBS_ALL) -o $@

bench: all $(BUILD)/tests/pngdiff $(BUILD)/bench/kernel
	@$(BUILD)/bench/kernel && bench/run.sh && bench/render.sh && bench/examples.sh

deps:
	@tools/deps.sh

install: $(BUILD)/qcsg
	install -d $(DESTDIR)$(PREFIX)/bin
	install -m 755 $(BUILD)/qcsg $(DESTDIR)$(PREFIX)/bin/qcsg

clean:
	rm -rf build

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
