/* ast.h - private: the syntax tree of a script, and interned names.
 * The parser builds it in the parse arena; the evaluator walks it; it never leaves lang/. */
#ifndef QCSG_AST_H
#define QCSG_AST_H

#include "lexer.h"

/* An interned name: equal names are the same pointer. */
typedef struct Atom {
    const char *name;
    uint32_t len, hash;
    bool dollar;          /* a $-variable: dynamically scoped */
    bool lexical;         /* $children: scoped by where the code is written, as OpenSCAD
                             2021.01 has it (a child block sees its writer's count) */
    bool per_call;        /* $parent_modules: bound in every module call's scope */
    struct Atom *next;    /* hash chain */
} Atom;

typedef struct AtomTable {
    Atom **buckets;
    size_t nbuckets, count;
    CsgArena *arena;
    CsgMem *mem;
} AtomTable;

/* Returns the atom for name, creating it; NULL when out of memory. */
const Atom *atom_intern(AtomTable *t, const char *name, size_t len);
void atom_table_fini(AtomTable *t);

typedef struct Expr Expr;
typedef struct Block Block;

/* An argument or a let/for binding: name is NULL for a positional argument. */
typedef struct Arg {
    const Atom *name;
    Expr *expr;
    Span span;
} Arg;
typedef struct ArgList { size_t count; Arg *items; } ArgList;

/* A parameter of a function or module; def is NULL without a default. */
typedef struct Param {
    const Atom *name;
    Expr *def;
    bool silent;          /* def can neither warn, echo nor fail (literals): an argument that
                             overrides it may skip evaluating it (bind_params) */
    Span span;
} Param;
typedef struct ParamList { size_t count; Param *items; } ParamList;

/* ORDER ExprKind */
typedef enum ExprKind {
    EX_NUM, EX_STR, EX_BOOL, EX_UNDEF, EX_VAR, EX_VEC, EX_RANGE,
    EX_UNARY,     /* op.op is TOK_MINUS, TOK_PLUS or TOK_BANG; op.a */
    EX_BINARY,    /* arithmetic and comparison; op.op, op.a, op.b */
    EX_AND, EX_OR,
    EX_TERNARY,   /* tern.cond ? tern.then : tern.els */
    EX_CALL,      /* call.callee(call.args) */
    EX_INDEX,     /* index.obj[index.idx] */
    EX_MEMBER,    /* member.obj.member.name */
    EX_FUNC,      /* function (func.params) func.body */
    EX_LET,       /* let (let.args) let.body */
    EX_ASSERT,    /* assert (let.args) let.body; body may be NULL */
    EX_ECHO,      /* echo (let.args) let.body; body may be NULL */
    /* list-comprehension elements: only inside a vector literal */
    EX_LC_FOR,    /* for (let.args) let.body */
    EX_LC_CFOR,   /* for (cfor.init; cfor.cond; cfor.update) cfor.body */
    EX_LC_IF,     /* if (tern.cond) tern.then else tern.els (els may be NULL) */
    EX_LC_LET,    /* let (let.args) let.body */
    EX_LC_EACH,   /* each unary.a */
} ExprKind;

struct Expr {
    ExprKind kind;
    Span span;
    union {
        double num;
        bool b;
        struct { const char *s; size_t len; } str;
        const Atom *var;
        struct { size_t count; Expr **items; bool has_lc; } vec;
        struct { Expr *begin, *step, *end; } range;  /* step NULL: 1 */
        struct { TokKind op; Expr *a, *b; } op;
        struct { Expr *cond, *then, *els; } tern;
        struct { Expr *callee; ArgList args; const Atom *name; } call;  /* name: callee if a bare name */
        struct { Expr *obj, *idx; } index;
        struct { Expr *obj; const Atom *name; } member;
        struct { ParamList params; Expr *body; } func;
        struct { ArgList args; Expr *body; } let;
        struct { ArgList init; Expr *cond; ArgList update; Expr *body; } cfor;
    } u;
};

typedef struct Assign {
    const Atom *name;
    Expr *expr;
    Span span;        /* where it is evaluated: the first assignment's place */
    Span expr_span;   /* where the winning expression was written */
} Assign;

typedef struct FuncDef {
    const Atom *name;
    ParamList params;
    Expr *body;
    Span span;
} FuncDef;

typedef struct ModDef {
    const Atom *name;
    ParamList params;
    Block *body;
    Span span;
    const Atom **literal_params;  /* parameters the body assigns a literal to, in its order */
    size_t nliteral_params;       /* (OpenSCAD warns of each at every call) */
} ModDef;

/* Modifier bits of an instantiation. */
enum { MOD_DISABLE = 1, MOD_ROOT = 2, MOD_HIGHLIGHT = 4, MOD_BACKGROUND = 8 };

typedef enum { INST_CALL, INST_IF } InstKind;
typedef struct Inst {
    InstKind kind;
    unsigned modifiers;
    const Atom *name;       /* INST_CALL */
    ArgList args;
    Block *children;        /* INST_CALL: NULL for `m();`.  INST_IF: the then branch */
    Expr *cond;             /* INST_IF */
    Block *els;             /* INST_IF: NULL without else */
    Span span;              /* the name (or 'if') */
} Inst;

/* A `use <file>` seen in a file's top-level block. */
typedef struct UseRef {
    const char *path;       /* resolved path */
    Span span;
} UseRef;

/* A scope's statements, sorted by what they do.  assigns holds one entry per name, in order
 * of first appearance, each with the last expression written for it (OpenSCAD's rule). */
struct Block {
    size_t nassigns, nfuncs, nmods, ninsts, nuses;
    Assign *assigns;
    FuncDef **funcs;
    ModDef **mods;
    Inst **insts;
    UseRef *uses;
    uint32_t file;          /* the file the block was opened in */
};

#endif
