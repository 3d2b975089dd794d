/* interp.h - private: the language context, values, environments and the evaluator's API.
 * One Lang per run holds everything (no globals): sources, atoms, diagnostics, the heap of
 * values, and the scene being built. */
#ifndef QCSG_INTERP_H
#define QCSG_INTERP_H

#include "ast.h"

#include <setjmp.h>
#include <stdarg.h>

/* ---- Values ------------------------------------------------------------------------------ */

/* ORDER ValType: keep type_names in value.c in this order. */
typedef enum ValType {
    VAL_UNDEF, VAL_BOOL, VAL_NUM, VAL_STR, VAL_VEC, VAL_RANGE, VAL_FUNC, OBJ_ENV
} ValType;

/* Header of every heap object: reference count and a place in the all-objects list, which
 * lets the context free what an error unwinding past C frames left behind. */
typedef struct Obj {
    uint32_t rc;
    uint32_t type;          /* ValType */
    struct Obj *prev, *next;
} Obj;

typedef struct Value {
    ValType type;
    union {
        bool b;
        double n;
        Obj *o;
        struct Str *s;
        struct Vec *v;
        struct Range *r;
        struct Closure *f;
    } u;
} Value;

typedef struct Str { Obj o; size_t len; char s[]; } Str;       /* UTF-8, NUL-terminated */
/* A vector; depth is how deeply vectors nest in it (0: no vector among its items), kept by
 * vec_push, which refuses to nest past VEC_DEPTH_MAX: every recursive operation on values
 * (arithmetic, comparison, printing) then stays within the evaluator's stack. */
typedef struct Vec { Obj o; size_t count, cap; Value *items; uint32_t depth; } Vec;
enum { VEC_DEPTH_MAX = 100000 };
typedef struct Range { Obj o; double begin, step, end; } Range;
typedef struct Env Env;
typedef struct Closure { Obj o; const Expr *lit; Env *env; } Closure;  /* function literal */

/* A variable binding in a scope. */
typedef struct Binding { const Atom *name; Value v; } Binding;

/* A scope.  Normal names resolve along parent (lexical); $-names along dyn (the caller's
 * scope at a call, the parent otherwise).  A module call's scope records its children. */
struct Env {
    Obj o;
    Env *parent, *dyn;
    /* The nearest scope up the dyn chain (not this one) that binds a dynamic $-name other
     * than $parent_modules, which every module call binds: a lookup of $fn in a recursion N
     * deep goes there directly instead of through N module scopes (env_lookup).  Set when
     * dyn is, and valid while this scope is used: a scope on its dyn chain binds nothing new
     * until the call that made this one returns (evaluation is synchronous). */
    Env *dskip;
    bool binds_dollar;      /* this scope binds such a $-name */
    const Block *block;     /* functions and modules defined in this scope, or NULL */
    struct Source *file;    /* the file whose top level this is (file scopes only) */
    size_t count, cap;
    Binding *vars;
    /* module scopes only */
    bool is_module;
    const Atom *module_name;
    const Block *children;  /* the call's child block, NULL for none */
    Env *children_env;      /* where the child block was written */
};

/* ---- The context ------------------------------------------------------------------------- */

typedef struct Source {
    char *path;             /* as opened */
    char *display;          /* as shown in messages */
    char *dir;              /* folder, for include/use relative paths */
    char *text;
    size_t len;
    uint32_t *lines;        /* byte offset of each line start */
    size_t nlines;
    Block *block;           /* parsed top level (use: cached) */
    Env *env;               /* use: the top-level scope evaluated once, when top is TOP_PURE */
    enum { TOP_UNKNOWN, TOP_PURE, TOP_IMPURE } top;  /* use: may calls share that scope? */
    bool used;              /* loaded by `use` */
    uint32_t included_from; /* source index + 1 of the includer; 0: none */
    Span included_at;
} Source;

/* A call in progress, for traces. */
typedef struct Frame {
    const char *kind;       /* "function", "module" */
    const Atom *name;
    Span call;
    struct Frame *up;
} Frame;

typedef struct Lang {
    const LangOptions *opt;
    CsgMem *mem;
    CsgArena parse;         /* AST, decoded strings, atoms, source paths */
    AtomTable atoms;
    Source **sources;
    size_t nsources, capsources;
    uint32_t main_file;     /* the script run (its source's index) */
    size_t nerrors, nwarnings;
    bool stop_parsing;      /* 20 syntax errors reached */
    /* evaluation */
    Obj objects;            /* sentinel of the all-objects list */
    jmp_buf *bail;          /* error exit of lang_run */
    bool evaluating;        /* past parsing: --strict stops at a warning */
    CsgScene *scene;
    Env *builtins;          /* the root scope: PI and $-defaults */
    Frame *frame;
    size_t depth, max_depth;
    size_t max_nodes;
    char *stack_base;       /* address near the evaluator thread's stack start */
    size_t stack_budget;    /* bytes of stack the evaluator may use */
    CsgNode *root_node;     /* from a `!` modifier */
    int roots_seen;
    bool in_root;
    const struct Atoms *a;  /* common names */
    uint64_t rand_state;    /* for rands() without a seed */
    size_t ndefines;
    Span here;              /* the statement being run: the place of a placeless error */
    bool unplaced;          /* the next message has no place in OpenSCAD's log (diag.c) */
    /* repeated messages, cut as OpenSCAD cuts them (diag.c) */
    uint64_t last_warning;  /* key of the last warning: text and place */
    int last_warning_runs;  /* how many times in a row it came */
    uint64_t *deprecated;   /* keys of DEPRECATED messages already shown */
    size_t ndeprecated, capdeprecated;
    struct Overwrite *overwrites; /* "x was assigned ... overwritten", held until the file is
                                     parsed so they come out in source order */
    size_t noverwrites, capoverwrites;
    Obj **dead;             /* objects whose count reached zero, freed iteratively */
    size_t ndead, capdead;
    bool freeing;
} Lang;

/* Names the evaluator looks up often. */
typedef struct Atoms {
    const Atom *fn, *fa, *fs, *t, *preview, *children, *parent_modules, *vpr, *vpt, *vpd, *vpf;
    const Atom *pi, *r, *d, *h, *r1, *r2, *d1, *d2, *center, *size, *v, *a, *x, *y, *z;
    const Atom *begin, *step, *end, *points, *faces, *triangles, *convexity, *alpha, *c;
    const Atom *m, *newsize, *auto_, *open, *n, *dist, *sheets, *bounded, *coef;
    const Atom *intersection_for, *for_, *let, *echo, *assert_, *children_mod, *assign, *child;
} Atoms;

/* ---- Diagnostics (diag.c) ------------------------------------------------------------------ */

/* Reports a message at span (span.line 0: no location).  Warnings count toward strict mode. */
void diag_at(Lang *L, LangLevel lv, Span sp, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
void diag_vat(Lang *L, LangLevel lv, Span sp, const char *fmt, va_list ap);
/* A runtime error: reports it with the call trace, then unwinds to lang_run.  No return. */
_Noreturn void lang_raise(Lang *L, Span sp, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Out of memory or another limit: reported at span and unwound like lang_raise. */
_Noreturn void lang_oom(Lang *L, Span sp);

/* An error where no span is at hand (a limit inside a builtin): reported at the innermost
 * call, or else at the statement being run, and unwound like lang_raise. */
_Noreturn void lang_raise_here(Lang *L, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
/* The display name of a span's file. */
const char *diag_file(const Lang *L, Span sp);

/* ---- Sources and parsing (source.c, parser.c) -------------------------------------------- */

/* Registers a loaded file; returns its index.  Takes ownership of text (heap, via L->mem). */
uint32_t source_add(Lang *L, const char *path, const char *display, char *text, size_t len);
/* path (as opened) as OpenSCAD names files: from the main script's folder, normalised
 * ("sub/t.stl"), copied into arena (sp: where to report running out of memory). */
char *source_path_from_main(Lang *L, const char *path, CsgArena *arena, Span sp);
/* The same for source file (in the parse arena). */
const char *source_from_main(Lang *L, uint32_t file);
/* Reads a whole file into memory owned by L->mem; returns NULL and sets *err on failure. */
char *source_read(Lang *L, const char *path, size_t *len, const char **err);
/* Resolves a name from include/use: the including file's folder, then the library path.
 * Returns a path in the parse arena, or NULL. */
char *source_find(Lang *L, uint32_t from_file, const char *name);
/* Parses source file's text into its top-level block.  Errors go to diag; returns NULL only
 * when out of memory.  A block with errors is still returned (with L->nerrors > 0). */
Block *parse_file(Lang *L, uint32_t file);
/* Parses an expression text (a -D value) in its own pseudo-file. */
Expr *parse_expression(Lang *L, uint32_t file);

/* ---- Values (value.c) ---------------------------------------------------------------------- */

static inline Value val_undef(void) { Value v; v.type = VAL_UNDEF; v.u.n = 0; return v; }
static inline Value val_num(double n) { Value v; v.type = VAL_NUM; v.u.n = n; return v; }
static inline Value val_bool(bool b) { Value v = {0}; v.type = VAL_BOOL; v.u.b = b; return v; }
static inline bool val_is_obj(Value v) { return v.type >= VAL_STR; }
static inline Value val_retain(Value v)
{
    if (val_is_obj(v))
        v.u.o->rc++;
    return v;
}
void val_release(Lang *L, Value v);
void obj_release(Lang *L, Obj *o);

/* Constructors: each returns a value with one reference, or unwinds on out of memory. */
Value val_str(Lang *L, const char *s, size_t len);
Value val_vec(Lang *L, size_t cap);      /* empty vector with room for cap items */
void vec_push(Lang *L, Vec *v, Value item);  /* takes the reference to item */
Value val_range(Lang *L, double b, double s, double e);
Value val_closure(Lang *L, const Expr *lit, Env *env);

const char *val_type_name(ValType t);  /* "number", "undefined", ...: as OpenSCAD names them */
bool val_truthy(Value v);
bool val_equal(Value a, Value b);
/* x against y, both numbers, both bools or both strings: -1 for x < y, 1 for y < x, 0 for
 * neither (equal, or nan). */
int val_order_scalar(Value x, Value y);
/* Number of UTF-8 code points in s. */
size_t utf8_count(const char *s, size_t len);

/* A block an error unwinding past its owner cannot leak (it is an object of the run):
 * tracked_alloc unwinds on out of memory; tracked_free(NULL) is a no-op. */
void *tracked_alloc(Lang *L, size_t bytes);
void tracked_free(Lang *L, void *p);

/* A growable text buffer for printing values. */
typedef struct Buf { char *p; size_t len, cap; Lang *L; } Buf;
void buf_init(Buf *b, Lang *L);
void buf_add(Buf *b, const char *s, size_t n);
void buf_puts(Buf *b, const char *s);
void buf_fini(Buf *b);
/* Appends v as echo prints it (strings quoted) or as str() does (top-level string bare). */
void val_print(Buf *b, Value v, bool quote);
void expr_print(Buf *b, const Expr *e);

/* ---- Environments (env.c) ------------------------------------------------------------------ */

Env *env_new(Lang *L, Env *parent, Env *dyn, const Block *block);
/* Bytes of a scope's variable block of cap bindings (with its index from ENV_INDEX_MIN). */
enum { ENV_INDEX_MIN = 32 };
size_t env_vars_bytes(size_t cap);
void env_set(Lang *L, Env *e, const Atom *name, Value v);   /* takes the reference to v */
/* The binding of name along the lexical ($: dynamic) chain, or NULL. */
Binding *env_lookup(Env *e, const Atom *name);
/* The binding of name in e itself, or NULL. */
Binding *env_local(Env *e, const Atom *name);
/* Finds function or module `name` visible from e; *def_env receives its defining scope,
 * borrowed.  For a definition in a used file it is instead a new scope for this one call
 * (*fresh true): owned by the caller, and the dynamic parent of the callee's scope. */
const FuncDef *env_find_func(Lang *L, Env *e, const Atom *name, Env **def_env, bool *fresh);
const ModDef *env_find_module(Lang *L, Env *e, const Atom *name, Env **def_env, bool *fresh);
static inline Env *env_retain(Env *e) { e->o.rc++; return e; }
static inline void env_release(Lang *L, Env *e) { if (e) obj_release(L, &e->o); }

/* ---- Evaluation (eval.c, exec.c, builtins.c, modules.c) ----------------------------------- */

/* Evaluates e in env; returns an owned value.  Runtime errors unwind. */
Value eval_expr(Lang *L, const Expr *e, Env *env);
/* let's bindings (the expression, the comprehension element and the module) into env:
 * sequential; a name bound twice keeps its first value, and a value without a name is
 * dropped, each with OpenSCAD's warning showing the value. */
void bind_let(Lang *L, const ArgList *args, Env *env);
/* Evaluated arguments of a call. */
typedef struct CallArgs {
    size_t count;
    const Atom **names;
    Value *vals;
    Span *spans;
    Span call;
} CallArgs;
void callargs_eval(Lang *L, const ArgList *args, Env *env, Span call, CallArgs *out);
void callargs_fini(Lang *L, CallArgs *a);
/* Binds call arguments to parameters in env (positional, then by name), evaluating the
 * defaults of the parameters left over in env itself. */
void bind_params(Lang *L, const ParamList *p, CallArgs *a, Env *env, const char *what,
                 const Atom *fname);

/* Calls builtin function name; returns false if there is no such builtin. */
bool builtin_call(Lang *L, const Atom *name, CallArgs *a, Env *env, Value *out);

/* A list of scene nodes being collected. */
typedef struct NodeList { size_t count, cap; CsgNode **items; } NodeList;
void nodes_push(Lang *L, NodeList *l, CsgNode *n);
void nodes_fini(Lang *L, NodeList *l);
/* A node of kind k with the collected children (the list is emptied). */
CsgNode *node_make(Lang *L, CsgKind k, NodeList *children, Span sp);

/* Runs a scope: its assignments, then its instantiations, appending geometry to out. */
void exec_block(Lang *L, const Block *b, Env *env, NodeList *out);
/* The nodes of the enclosing module's children (all when index < 0, else that child) for the
 * geometry queries; false outside a module. */
bool children_nodes(Lang *L, Env *env, double index, NodeList *out);
/* bbox(), inside(), ray_hit(), volume(): queries of a module's children (query.c).  v holds
 * the n evaluated arguments. */
Value geometry_query(Lang *L, const char *name, const Value *v, size_t n, Env *env, Span sp);

/* Instantiates builtin module name; returns false if there is no such builtin. */
bool module_builtin(Lang *L, const Inst *in, Env *env, NodeList *out);
/* Runs a child block in a new scope under env (for builtin modules). */
void exec_children(Lang *L, const Block *b, Env *env, NodeList *out);

/* Ranges: element count (SIZE_MAX for a bad range); the count to iterate, 0 with
 * OpenSCAD's warning for an empty or over-long range. */
size_t range_count(const Range *r);
size_t range_iterations(Lang *L, const Range *r, size_t limit, Span sp);
/* Calls fn for each element of v as for() iterates it: range, vector, string characters,
 * any other non-undef value once. */
void iterate_value(Lang *L, Value v, size_t limit, Span sp,
                   void (*fn)(Lang *L, Value item, void *ctx), void *ctx);
void exec_echo(Lang *L, const ArgList *args, Env *env, Span sp);
void exec_assert(Lang *L, const ArgList *args, Env *env, Span sp);

/* Reads the mesh of an STL (ASCII or binary) or OFF file at path into n's polyhedron arrays
 * (scene arena).  Returns false with a message in msg (cap bytes) for a file that cannot be
 * read or is malformed (import.c). */
bool import_mesh(Lang *L, const char *path, CsgNode *n, char *msg, size_t cap);

/* Number helpers shared by builtins and modules. */
bool val_to_vec3(Value v, double out[3], bool allow2);
double deg_sin(double x);
double deg_cos(double x);

/* Warns "Ignoring unknown ..." etc: a warning with OpenSCAD's text. */
#define warn(L, sp, ...) diag_at((L), LANG_WARNING, (sp), __VA_ARGS__)

#endif
