/* run_summary.c — the run summary's JSON, built with libjansson (issue
 * 18: no hand-built text).  Split from run.c: the run's state and the
 * functions these files share are in run_priv.h.
 *
 * Every number keeps the precision it had in the hand-built text: a value
 * is formatted with the printf format the summary always used for it
 * ("%.9g", "%.3e", ...) and the summary holds the number that text reads
 * as (an integer when the text is one), so a script sees the same values
 * as before.  The dump prints reals with RUN_JS_DIGITS significant
 * digits, more than any of those formats keep.  A value that is not
 * finite is null (the hand-built text had "nan", which is not JSON). */
#include "run_priv.h"

/* Significant digits of the reals in the dump: the most any summary
 * format keeps (%.12g of the recovery's roots). */
#define RUN_JS_DIGITS 12

json_t *run_js_num(const char *fmt, double x)
{
    if (!isfinite(x))
        return json_null();
    char buf[64];
    snprintf(buf, sizeof buf, fmt, x);
    if (!strpbrk(buf, ".eE"))
        return json_integer((json_int_t)strtoll(buf, NULL, 10));
    return json_real(strtod(buf, NULL));
}

json_t *run_js_nums(const char *fmt, const double *x, int n)
{
    json_t *a = json_array();
    for (int k = 0; a && k < n; k++)
        if (json_array_append_new(a, run_js_num(fmt, x[k]))) {
            json_decref(a);
            return NULL;
        }
    return a;
}

json_t *run_js_str(const char *s)
{
    if (!s)
        s = "";
    json_t *v = json_string(s);
    if (v)
        return v;
    /* not UTF-8 (a path in another encoding): its bytes above 0x7f
       become '?' rather than the key going missing */
    size_t n = strlen(s);
    char *c = malloc(n + 1);
    if (!c)
        return NULL;
    for (size_t k = 0; k <= n; k++)
        c[k] = (unsigned char)s[k] > 0x7f ? '?' : s[k];
    v = json_string(c);
    free(c);
    return v;
}

/* json_object_set_new and json_array_append_new release v when they
 * fail; without a parent (an earlier failure) v is released here. */
void run_js_set(run_state *st, json_t *o, const char *key, json_t *v)
{
    if (!o)
        json_decref(v);
    if (!o || !v || json_object_set_new(o, key, v))
        st->js_fail = 1;
}

void run_js_add(run_state *st, json_t *a, json_t *v)
{
    if (!a)
        json_decref(v);
    if (!a || !v || json_array_append_new(a, v))
        st->js_fail = 1;
}

json_t *run_js_obj(run_state *st, json_t *parent, const char *key)
{
    json_t *o = json_object();
    run_js_set(st, parent, key, o);
    return st->js_fail ? NULL : o;
}

json_t *run_js_arr(run_state *st, json_t *parent, const char *key)
{
    json_t *a = json_array();
    run_js_set(st, parent, key, a);
    return st->js_fail ? NULL : a;
}

json_t *run_js_add_obj(run_state *st, json_t *arr)
{
    json_t *o = json_object();
    run_js_add(st, arr, o);
    return st->js_fail ? NULL : o;
}

char *run_js_dump(run_state *st)
{
    if (st->js_fail || !st->js)
        return NULL;
    return json_dumps(st->js, JSON_COMPACT |
                                  JSON_REAL_PRECISION(RUN_JS_DIGITS));
}
