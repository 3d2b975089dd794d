/* diag.c - the renderer's messages: formatted into a bounded buffer and handed to the
 * driver's sink (render never prints). */
#include "render_int.h"

#include <stdarg.h>
#include <stdio.h>

enum { MSG_MAX = 512 };  /* a message longer than this is cut; none of ours is */

static const CsgPlace nowhere = {NULL, 0, 0};

static void send(RenderDiag *d, RenderLevel level, CsgPlace where, const char *fmt,
                 va_list ap)
{
    char buf[MSG_MAX];
    vsnprintf(buf, sizeof buf, fmt, ap);
    if (level == RENDER_ERROR)
        d->errors++;
    else if (level == RENDER_WARNING)
        d->warnings++;
    if (d->fn)
        d->fn(d->ctx, level, where, buf);
}

int rdiag_error(RenderDiag *d, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (d)
        send(d, RENDER_ERROR, nowhere, fmt, ap);
    va_end(ap);
    return code;
}

void rdiag_warn(RenderDiag *d, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (d)
        send(d, RENDER_WARNING, nowhere, fmt, ap);
    va_end(ap);
}

void rdiag_warn_at(RenderDiag *d, CsgPlace where, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (d)
        send(d, RENDER_WARNING, where, fmt, ap);
    va_end(ap);
}

void rdiag_note(RenderDiag *d, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (d)
        send(d, RENDER_NOTE, nowhere, fmt, ap);
    va_end(ap);
}
