/* print.c - expressions back to text, as OpenSCAD 2021.01 re-prints a function literal
 * (`echo(f)`) and an assertion's condition: binary operations fully parenthesised. */
#include "interp.h"

#include <stdio.h>

static const char *op_str(TokKind k)
{
    switch (k) {
    case TOK_PLUS: return "+"; case TOK_MINUS: return "-"; case TOK_STAR: return "*";
    case TOK_SLASH: return "/"; case TOK_PERCENT: return "%"; case TOK_CARET: return "^";
    case TOK_LT: return "<"; case TOK_LE: return "<="; case TOK_GT: return ">";
    case TOK_GE: return ">="; case TOK_EQ: return "=="; case TOK_NE: return "!=";
    case TOK_AND: return "&&"; case TOK_OR: return "||"; case TOK_BANG: return "!";
    default: return "?";
    }
}

static void print_args(Buf *b, const ArgList *a, const char *sep)
{
    for (size_t i = 0; i < a->count; i++) {
        if (i)
            buf_puts(b, sep);
        if (a->items[i].name) {
            buf_puts(b, a->items[i].name->name);
            buf_puts(b, " = ");
        }
        expr_print(b, a->items[i].expr);
    }
}

static void print_string(Buf *b, const char *s, size_t n)
{
    buf_add(b, "\"", 1);
    for (size_t i = 0; i < n; i++) {
        switch (s[i]) {
        case '"': buf_puts(b, "\\\""); break;
        case '\\': buf_puts(b, "\\\\"); break;
        case '\n': buf_puts(b, "\\n"); break;
        case '\t': buf_puts(b, "\\t"); break;
        case '\r': buf_puts(b, "\\r"); break;
        default: buf_add(b, s + i, 1); break;
        }
    }
    buf_add(b, "\"", 1);
}

/* A comprehension for() from binding k on: OpenSCAD keeps one binding per for, so
 * for(x = a, y = b) e prints as for(x = a) (for(y = b) (e)). */
static void print_lc_for(Buf *b, const Expr *e, size_t k)
{
    const Arg *a = &e->u.let.args.items[k];
    buf_puts(b, "for(");
    if (a->name) {
        buf_puts(b, a->name->name);
        buf_puts(b, " = ");
    }
    expr_print(b, a->expr);
    buf_puts(b, ") (");
    if (k + 1 < e->u.let.args.count)
        print_lc_for(b, e, k + 1);
    else
        expr_print(b, e->u.let.body);
    buf_puts(b, ")");
}

void expr_print(Buf *b, const Expr *e)
{
    char num[40];
    switch (e->kind) {
    case EX_NUM: buf_puts(b, lang_format_number(e->u.num, num)); break;
    case EX_STR: print_string(b, e->u.str.s, e->u.str.len); break;
    case EX_BOOL: buf_puts(b, e->u.b ? "true" : "false"); break;
    case EX_UNDEF: buf_puts(b, "undef"); break;
    case EX_VAR: buf_puts(b, e->u.var->name); break;
    case EX_VEC:
        buf_puts(b, "[");
        for (size_t i = 0; i < e->u.vec.count; i++) {
            if (i)
                buf_puts(b, ", ");
            expr_print(b, e->u.vec.items[i]);
        }
        buf_puts(b, "]");
        break;
    case EX_RANGE:
        buf_puts(b, "[");
        expr_print(b, e->u.range.begin);
        if (e->u.range.step) {
            buf_puts(b, " : ");
            expr_print(b, e->u.range.step);
        }
        buf_puts(b, " : ");
        expr_print(b, e->u.range.end);
        buf_puts(b, "]");
        break;
    case EX_UNARY:
        if (e->u.op.op != TOK_PLUS)  /* OpenSCAD drops a unary plus when parsing */
            buf_puts(b, op_str(e->u.op.op));
        expr_print(b, e->u.op.a);
        break;
    case EX_BINARY: case EX_AND: case EX_OR:
        buf_puts(b, "(");
        expr_print(b, e->u.op.a);
        buf_puts(b, " ");
        buf_puts(b, op_str(e->u.op.op));
        buf_puts(b, " ");
        expr_print(b, e->u.op.b);
        buf_puts(b, ")");
        break;
    case EX_TERNARY:
        buf_puts(b, "(");
        expr_print(b, e->u.tern.cond);
        buf_puts(b, " ? ");
        expr_print(b, e->u.tern.then);
        buf_puts(b, " : ");
        expr_print(b, e->u.tern.els);
        buf_puts(b, ")");
        break;
    case EX_CALL:
        if (e->u.call.callee->kind == EX_VAR) {
            expr_print(b, e->u.call.callee);
        } else {  /* any other callee is parenthesised */
            buf_puts(b, "(");
            expr_print(b, e->u.call.callee);
            buf_puts(b, ")");
        }
        buf_puts(b, "(");
        print_args(b, &e->u.call.args, ", ");
        buf_puts(b, ")");
        break;
    case EX_INDEX:
        expr_print(b, e->u.index.obj);
        buf_puts(b, "[");
        expr_print(b, e->u.index.idx);
        buf_puts(b, "]");
        break;
    case EX_MEMBER:
        expr_print(b, e->u.member.obj);
        buf_puts(b, ".");
        buf_puts(b, e->u.member.name ? e->u.member.name->name : "?");
        break;
    case EX_FUNC:
        buf_puts(b, "function(");
        for (size_t i = 0; i < e->u.func.params.count; i++) {
            const Param *p = &e->u.func.params.items[i];
            if (i)
                buf_puts(b, ", ");
            buf_puts(b, p->name->name);
            if (p->def) {
                buf_puts(b, " = ");
                expr_print(b, p->def);
            }
        }
        buf_puts(b, ") ");
        expr_print(b, e->u.func.body);
        break;
    case EX_LC_FOR:
        print_lc_for(b, e, 0);
        break;
    case EX_LET: case EX_ASSERT: case EX_ECHO: case EX_LC_LET:
        buf_puts(b, e->kind == EX_ASSERT ? "assert(" : e->kind == EX_ECHO ? "echo(" : "let(");
        print_args(b, &e->u.let.args, ", ");
        buf_puts(b, ")");
        if (e->u.let.body) {
            buf_puts(b, " ");
            expr_print(b, e->u.let.body);
        }
        break;
    case EX_LC_CFOR:
        buf_puts(b, "for(");
        print_args(b, &e->u.cfor.init, ", ");
        buf_puts(b, ";");
        expr_print(b, e->u.cfor.cond);
        buf_puts(b, ";");
        print_args(b, &e->u.cfor.update, ", ");
        buf_puts(b, ") ");
        expr_print(b, e->u.cfor.body);
        break;
    case EX_LC_IF:
        buf_puts(b, "if(");
        expr_print(b, e->u.tern.cond);
        buf_puts(b, ") (");
        expr_print(b, e->u.tern.then);
        buf_puts(b, ")");
        if (e->u.tern.els) {
            buf_puts(b, " else (");
            expr_print(b, e->u.tern.els);
            buf_puts(b, ")");
        }
        break;
    case EX_LC_EACH:
        buf_puts(b, "each (");
        expr_print(b, e->u.op.a);
        buf_puts(b, ")");
        break;
    }
}
