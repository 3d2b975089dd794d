/* lexer.h - private: tokens of the scene language. */
#ifndef QCSG_LEXER_H
#define QCSG_LEXER_H

#include "lang.h"

/* A place in the source: file index, 1-based line and column, byte offset and length. */
typedef struct Span {
    uint32_t file, line, col, off, len;
} Span;

/* ORDER TokKind: keep tok_names in lexer.c in this order. */
typedef enum TokKind {
    TOK_EOF, TOK_ERROR, TOK_NUMBER, TOK_STRING, TOK_IDENT,
    TOK_MODULE, TOK_FUNCTION, TOK_IF, TOK_ELSE, TOK_FOR, TOK_LET, TOK_EACH, TOK_ASSERT,
    TOK_ECHO, TOK_TRUE, TOK_FALSE, TOK_UNDEF, TOK_INCLUDE, TOK_USE,
    TOK_LPAREN, TOK_RPAREN, TOK_LBRACKET, TOK_RBRACKET, TOK_LBRACE, TOK_RBRACE,
    TOK_COMMA, TOK_SEMI, TOK_ASSIGN, TOK_QUESTION, TOK_COLON, TOK_DOT,
    TOK_PLUS, TOK_MINUS, TOK_STAR, TOK_SLASH, TOK_PERCENT, TOK_CARET, TOK_BANG, TOK_HASH,
    TOK_LT, TOK_LE, TOK_GT, TOK_GE, TOK_EQ, TOK_NE, TOK_AND, TOK_OR,
    TOK_COUNT
} TokKind;

typedef struct Token {
    TokKind kind;
    Span span;
    const char *text;  /* TOK_STRING: decoded UTF-8; TOK_IDENT/INCLUDE/USE: name or path;
                          TOK_ERROR: the message.  Points into the lexer's arena. */
    size_t len;        /* bytes of text */
    double num;        /* TOK_NUMBER */
    Span bad;          /* TOK_STRING: the first byte that is not UTF-8 (line 0: none) */
    unsigned bad_byte;
} Token;

typedef struct Lexer {
    const char *src, *end, *cur;
    uint32_t file, line;
    const char *line_start;
    CsgArena *arena;   /* decoded strings live here */
} Lexer;

void lex_init(Lexer *lx, const char *src, size_t len, uint32_t file, CsgArena *arena);
/* Returns the next token; bad input becomes TOK_ERROR with a message, never a print. */
Token lex_next(Lexer *lx);
/* Bytes of the UTF-8 character at p (before end), its code point in *cp; 0 when p starts
 * no valid sequence (overlong forms and surrogates are not valid). */
size_t lex_utf8_len(const char *p, const char *end, unsigned long *cp);
/* "identifier", "')'", ...: static storage, for messages. */
const char *lex_tok_name(TokKind k);

#endif
