/* lang.h - the public face of the scene language: OpenSCAD 2021.01 extended for ray tracing.
 *
 * lang_run reads a script, evaluates it and returns the scene model (csg.h).  Nothing of the
 * AST or the evaluator leaves this module.  Diagnostics go to a callback; lang never prints.
 */
#ifndef QCSG_LANG_H
#define QCSG_LANG_H

#include "csg.h"

#include <stdio.h>

/* Message levels, as OpenSCAD prints them (ECHO:, WARNING:, ...).
 * ORDER LangLevel: keep level_names in diag.c in this order. */
typedef enum LangLevel {
    LANG_ECHO, LANG_WARNING, LANG_DEPRECATED, LANG_ERROR, LANG_NOTE, LANG_TRACE
} LangLevel;

/* One diagnostic.  Every pointer is valid only during the callback. */
typedef struct LangMessage {
    LangLevel level;
    const char *text;      /* the message, without level or location */
    const char *path;      /* file as the user names it; NULL when there is no location */
    int line, col;         /* 1-based; 0 when unknown */
    int span;              /* columns under the caret, at least 1 */
    const char *src_line;  /* the source line (not NUL-terminated), or NULL */
    int src_len;
    bool log_unplaced;     /* OpenSCAD's own log gives this message no place */
} LangMessage;

typedef void (*LangMessageFn)(void *ctx, const LangMessage *msg);

typedef struct LangOptions {
    const char *const *defines;  /* "name=expr" strings, as OpenSCAD's -D */
    size_t ndefines;
    bool strict;                 /* warnings become errors */
    LangMessageFn on_message;    /* may be NULL: messages are dropped */
    void *ctx;
    const char *const *libpath;  /* extra library folders searched after the file's own */
    size_t nlibpath;
    size_t max_memory;           /* bytes; 0 picks the default */
    size_t max_depth;            /* nested calls; 0 picks the default */
    size_t max_nodes;            /* scene nodes; 0 picks the default */
} LangOptions;

/* Exit statuses shared with the driver (sysexits.h values). */
enum { LANG_OK = 0, LANG_EX_USAGE = 64, LANG_EX_SCENE = 65, LANG_EX_INTERNAL = 70,
       LANG_EX_IO = 74 };

/* Evaluates the script at path ("-" reads standard input) into a new scene.
 * Returns LANG_OK, LANG_EX_SCENE (syntax or runtime error, or a warning under strict),
 * or LANG_EX_IO (the main file cannot be read).  *out receives the scene on LANG_OK and NULL
 * otherwise; the caller frees it with csg_scene_free.  The scene charges mem, which must
 * outlive it. */
int lang_run(const char *path, const LangOptions *opt, CsgMem *mem, CsgScene **out);

/* As lang_run, for a script held in memory; name is used in messages. */
int lang_run_string(const char *name, const char *text, size_t len, const LangOptions *opt,
                    CsgMem *mem, CsgScene **out);

/* Writes the scene tree in OpenSCAD's .csg format (qcsg's extensions in qcsg syntax).
 * Returns 0, or -1 on a write error. */
int lang_scene_dump(const CsgScene *s, FILE *out);

/* Formats a number as OpenSCAD prints it (6 significant digits, inf, nan) into buf of at
 * least 32 bytes; returns buf. */
char *lang_format_number(double x, char *buf);

#endif
