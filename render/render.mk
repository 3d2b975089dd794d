# render/render.mk - the renderer's image tests, for the one Makefile to include after its
# variables (include render/render.mk) and to run from `make test` (test: ... test-render).
#   make test-render   qcsg's image of every tests/render/*.scad against POV-Ray's image of
#                      its hand-written .pov twin: decoded pixels must be identical; then
#                      the render command's bad input (tests/render/cli.sh)
.PHONY: test-render

$(BUILD)/tests/pngdiff: tests/render/pngdiff.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $< -lpng -o $@

test-render: $(BUILD)/qcsg $(BUILD)/tests/pngdiff
	@QCSG=$(BUILD)/qcsg PNGDIFF=$(BUILD)/tests/pngdiff tests/render/run.sh
	@QCSG=$(BUILD)/qcsg tests/render/cli.sh
