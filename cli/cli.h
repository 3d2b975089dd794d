/* cli.h - private to the driver: what its commands (check/dump in main.c, render in
 * render_cmd.c) share. */
#ifndef QCSG_CLI_H
#define QCSG_CLI_H

#include "lang.h"

#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>

/* Prints a diagnostic to stderr in the compiler's format (ECHO lines to echo unless quiet),
 * with unsafe characters of the script replaced so they cannot drive the terminal. */
void cli_print_message(const LangMessage *m, FILE *echo, bool quiet);
/* Does s end with suffix, in any case (an output format, as OpenSCAD reads -o out.PNG)? */
bool cli_ends_with(const char *s, const char *suffix);
/* "qcsg: error: ..." then "Try 'help'." on stderr. */
void cli_vusage_error(const char *help, const char *fmt, va_list ap);

#endif
