/* run_summary.c — the run summary's JSON text.  Split from run.c: the run's
 * state and the functions these files share are in run_priv.h. */
#include "run_priv.h"

/* ---- a growing JSON text ------------------------------------------------- */

void run_jb_printf(jbuf *b, const char *fmt, ...)
{
    if (b->fail)
        return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        size_t room = b->cap - b->n;
        int k = b->cap ? vsnprintf(b->s + b->n, room, fmt, ap) : -2;
        va_end(ap);
        if (k >= 0 && (size_t)k < room) {
            b->n += (size_t)k;
            return;
        }
        size_t need = b->cap * 2 + (k > 0 ? (size_t)k : 0) + 256;
        char *p = realloc(b->s, need);
        if (!p) {
            b->fail = 1;
            return;
        }
        b->s = p;
        b->cap = need;
        if (b->n == 0)
            b->s[0] = '\0';
    }
}

/* A JSON string value alone (no key, no comma): quotes, backslashes and
 * control characters escaped. */
void run_jb_strval(jbuf *b, const char *v)
{
    run_jb_printf(b, "\"");
    for (const char *p = v; *p; p++) {
        if (*p == '"' || *p == '\\')
            run_jb_printf(b, "\\%c", *p);
        else if ((unsigned char)*p < 0x20)
            run_jb_printf(b, "\\u%04x", (unsigned char)*p);
        else
            run_jb_printf(b, "%c", *p);
    }
    run_jb_printf(b, "\"");
}

/* "key":"value", with the value escaped as jb_strval does. */
void run_jb_str(jbuf *b, const char *key, const char *v)
{
    run_jb_printf(b, "\"%s\":", key);
    run_jb_strval(b, v);
    run_jb_printf(b, ",");
}
