/* report.c — self-contained HTML report (see report.h).
 *
 * The body is built in memory (a growable buffer) as elements are added;
 * report_close writes head + contents + body into the temporary file made
 * by report_open and moves it onto the final path.  Plots are inline SVG
 * drawn here from first principles: data range -> nice ticks -> pixel
 * mapping -> grid, frame, polylines, markers, legend.
 */
#include "report.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "csv.h" /* gm_numloc, gm_text_number */
#include "outfile.h"

/* ---- growable buffer -------------------------------------------------------- */

typedef struct rbuf {
    char *p;
    size_t len, cap;
    int nomem;
} rbuf;

static void rb_reserve(rbuf *b, size_t more)
{
    if (b->nomem)
        return;
    if (b->len + more + 1 <= b->cap)
        return;
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < b->len + more + 1) {
        if (cap > SIZE_MAX / 2) {
            b->nomem = 1;
            return;
        }
        cap *= 2;
    }
    char *p = realloc(b->p, cap);
    if (!p) {
        b->nomem = 1;
        return;
    }
    b->p = p;
    b->cap = cap;
}

static void rb_put(rbuf *b, const char *s, size_t n)
{
    rb_reserve(b, n);
    if (b->nomem)
        return;
    memcpy(b->p + b->len, s, n);
    b->len += n;
    b->p[b->len] = '\0';
}

static void rb_puts(rbuf *b, const char *s)
{
    rb_put(b, s, strlen(s));
}

static void rb_printf(rbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void rb_printf(rbuf *b, const char *fmt, ...)
{
    char tmp[512];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    if ((size_t)n < sizeof tmp) {
        rb_put(b, tmp, (size_t)n);
        return;
    }
    rb_reserve(b, (size_t)n);
    if (b->nomem)
        return;
    va_start(ap, fmt);
    vsnprintf(b->p + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

/* ---- escaping ------------------------------------------------------------------ */

/* Length of the valid UTF-8 sequence at s (1..4), 0 if invalid. */
static size_t utf8_len(const unsigned char *s)
{
    unsigned c = s[0];
    if (c < 0x80)
        return 1;
    size_t n = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
    if (n == 0 || (n == 3 && c > 0xEF))
        return 0;
    for (size_t i = 1; i < n; i++)
        if ((s[i] & 0xC0) != 0x80)
            return 0;
    if (n == 3 && c == 0xE0 && s[1] < 0xA0)
        return 0; /* overlong */
    if (n == 3 && c == 0xED && s[1] >= 0xA0)
        return 0; /* surrogate */
    if (n == 4 && c == 0xF0 && s[1] < 0x90)
        return 0;
    if (n == 4 && c == 0xF4 && s[1] >= 0x90)
        return 0;
    return n;
}

/* Escape text into b (or, with b NULL, only count). */
static size_t escape_into(rbuf *b, const char *text)
{
    size_t total = 0;
    const unsigned char *s = (const unsigned char *)(text ? text : "");
    while (*s) {
        const char *rep = NULL;
        size_t n = 1;
        switch (*s) {
        case '&': rep = "&amp;"; break;
        case '<': rep = "&lt;"; break;
        case '>': rep = "&gt;"; break;
        case '"': rep = "&quot;"; break;
        case '\'': rep = "&#39;"; break;
        default:
            if (*s < 0x20 && *s != '\n' && *s != '\t')
                rep = "\xEF\xBF\xBD"; /* control character */
            else if ((n = utf8_len(s)) == 0) {
                rep = "\xEF\xBF\xBD";
                n = 1;
            }
        }
        if (rep) {
            if (b)
                rb_puts(b, rep);
            total += strlen(rep);
        } else {
            if (b)
                rb_put(b, (const char *)s, n);
            total += n;
        }
        s += n;
    }
    return total;
}

size_t report_escape(const char *text, char *buf, size_t cap)
{
    rbuf b = {0};
    size_t n = escape_into(&b, text);
    if (buf && cap) {
        size_t k = b.nomem ? 0 : (n < cap - 1 ? n : cap - 1);
        if (k)
            memcpy(buf, b.p, k);
        buf[k] = '\0';
    }
    free(b.p);
    return n;
}

/* ---- the handle ---------------------------------------------------------------- */

struct gm_report {
    char *path;       /* final path */
    gm_outfile of;    /* its temporary (io/outfile.h) */
    int fd;           /* of.fd */
    char *title;
    rbuf body;
    rbuf toc;         /* <li> entries of the contents */
    rbuf warns;       /* <li> entries of the warnings list */
    size_t nsections, nwarnings, nplots;
    int in_section;
    int broken;       /* an allocation failed: nothing more is accepted */
};

static int check_handle(gm_report *r, const char *fn, gm_err *e)
{
    if (!r)
        return gm_err_set(e, GMSS_E_ARG, "%s: NULL report", fn);
    if (r->broken)
        return gm_err_set(e, GMSS_E_STATE, "%s: %s: an earlier call ran out "
                          "of memory; the report cannot be completed", fn,
                          r->path);
    return GMSS_OK;
}

/* After building an element from body length `mark`: NOMEM breaks the
 * report, anything else is fine. */
static int finish_element(gm_report *r, const char *fn, gm_err *e)
{
    if (r->body.nomem || r->toc.nomem || r->warns.nomem) {
        r->broken = 1;
        return gm_err_set(e, GMSS_E_NOMEM, "%s: %s: out of memory", fn,
                          r->path);
    }
    return GMSS_OK;
}

int report_open(const char *path, const char *title, int force,
                gm_report **out, gm_err *e)
{
    if (out)
        *out = NULL;
    if (!path || !title || !out)
        return gm_err_set(e, GMSS_E_ARG, "report_open: NULL %s",
                          !path ? "path" : !title ? "title" : "out");
    struct stat st;
    if (!force && stat(path, &st) == 0)
        return gm_err_set(e, GMSS_E_IO, "%s: the report exists (force "
                          "replaces it)", path);
    gm_report *r = calloc(1, sizeof *r);
    if (!r)
        return gm_err_set(e, GMSS_E_NOMEM, "report_open: out of memory");
    r->fd = -1;
    r->of.fd = -1;
    size_t n = strlen(path);
    r->path = malloc(n + 1);
    r->title = malloc(strlen(title) + 1);
    if (!r->path || !r->title) {
        report_discard(r);
        return gm_err_set(e, GMSS_E_NOMEM, "report_open: out of memory");
    }
    memcpy(r->path, path, n + 1);
    memcpy(r->title, title, strlen(title) + 1);
    int rc = gm_outfile_begin(&r->of, path, force, e);
    if (rc) {
        report_discard(r);
        return rc;
    }
    r->fd = r->of.fd;
    *out = r;
    return GMSS_OK;
}

void report_discard(gm_report *r)
{
    if (!r)
        return;
    gm_outfile_abort(&r->of); /* closes fd */
    free(r->path);
    free(r->title);
    free(r->body.p);
    free(r->toc.p);
    free(r->warns.p);
    free(r);
}

/* ---- text elements ---------------------------------------------------------- */

int report_section(gm_report *r, const char *heading, gm_err *e)
{
    int rc = check_handle(r, "report_section", e);
    if (rc)
        return rc;
    if (!heading)
        return gm_err_set(e, GMSS_E_ARG, "report_section: NULL heading");
    if (r->in_section)
        rb_puts(&r->body, "</section>\n");
    r->nsections++;
    rb_printf(&r->body, "<section id=\"s%zu\">\n<h2>", r->nsections);
    escape_into(&r->body, heading);
    rb_puts(&r->body, "</h2>\n");
    rb_printf(&r->toc, "<li><a href=\"#s%zu\">", r->nsections);
    escape_into(&r->toc, heading);
    rb_puts(&r->toc, "</a></li>\n");
    r->in_section = 1;
    return finish_element(r, "report_section", e);
}

int report_paragraph(gm_report *r, const char *text, gm_err *e)
{
    int rc = check_handle(r, "report_paragraph", e);
    if (rc)
        return rc;
    if (!text)
        return gm_err_set(e, GMSS_E_ARG, "report_paragraph: NULL text");
    const char *p = text;
    for (;;) {
        const char *q = strstr(p, "\n\n");
        size_t n = q ? (size_t)(q - p) : strlen(p);
        char *part = malloc(n + 1);
        if (!part) {
            r->body.nomem = 1;
            break;
        }
        memcpy(part, p, n);
        part[n] = '\0';
        rb_puts(&r->body, "<p>");
        escape_into(&r->body, part);
        rb_puts(&r->body, "</p>\n");
        free(part);
        if (!q)
            break;
        p = q + 2;
        while (*p == '\n')
            p++;
        if (!*p)
            break;
    }
    return finish_element(r, "report_paragraph", e);
}

int report_warning(gm_report *r, const char *text, gm_err *e)
{
    int rc = check_handle(r, "report_warning", e);
    if (rc)
        return rc;
    if (!text)
        return gm_err_set(e, GMSS_E_ARG, "report_warning: NULL text");
    r->nwarnings++;
    rb_printf(&r->body, "<div class=\"warn\" id=\"w%zu\"><strong>Warning:"
              "</strong> ", r->nwarnings);
    escape_into(&r->body, text);
    rb_puts(&r->body, "</div>\n");
    rb_printf(&r->warns, "<li><a href=\"#w%zu\">", r->nwarnings);
    escape_into(&r->warns, text);
    rb_puts(&r->warns, "</a></li>\n");
    return finish_element(r, "report_warning", e);
}

/* ---- tables ------------------------------------------------------------------ */

static int looks_numeric(const char *s)
{
    double v;
    return s && *s && gm_text_number(s, strlen(s), 0, &v) == 0;
}

/* Both table calls: cells come from `direct` (kept whole, any length) or
 * from the formatter `cell` (a 256-byte buffer each). */
static int table_common(gm_report *r, const char *fn, const char *caption,
                        size_t ncol, const char *const header[], size_t nrow,
                        report_cell_fn cell, void *user,
                        const char *const *direct, gm_err *e)
{
    int rc = check_handle(r, fn, e);
    if (rc)
        return rc;
    if (ncol == 0)
        return gm_err_set(e, GMSS_E_ARG, "%s: a table needs at least one "
                          "column", fn);
    if (nrow > 0 && !cell && !direct)
        return gm_err_set(e, GMSS_E_ARG, "%s: NULL cells for %zu rows", fn,
                          nrow);
    if (nrow > 0 && ncol > SIZE_MAX / nrow)
        return gm_err_set(e, GMSS_E_ARG, "%s: %zu x %zu cells overflow", fn,
                          nrow, ncol);
    gm_numloc nl;
    if (gm_numloc_begin(&nl, e) != GMSS_OK)
        return e->status;
    size_t mark = r->body.len;
    rb_puts(&r->body, "<div class=\"tablewrap\"><table>\n");
    if (caption) {
        rb_puts(&r->body, "<caption>");
        escape_into(&r->body, caption);
        rb_puts(&r->body, "</caption>\n");
    }
    if (header) {
        rb_puts(&r->body, "<thead><tr>");
        for (size_t j = 0; j < ncol; j++) {
            rb_puts(&r->body, "<th>");
            escape_into(&r->body, header[j] ? header[j] : "");
            rb_puts(&r->body, "</th>");
        }
        rb_puts(&r->body, "</tr></thead>\n");
    }
    rb_puts(&r->body, "<tbody>\n");
    char buf[256];
    int failed = 0;
    for (size_t i = 0; i < nrow && !failed && !r->body.nomem; i++) {
        rb_puts(&r->body, "<tr>");
        for (size_t j = 0; j < ncol; j++) {
            const char *s;
            if (direct) {
                s = direct[i * ncol + j] ? direct[i * ncol + j] : "";
            } else {
                buf[0] = '\0';
                if (cell(user, i, j, buf, sizeof buf) != 0) {
                    failed = 1;
                    gm_err_set(e, GMSS_E_ARG, "%s: the cell formatter "
                               "failed at row %zu, column %zu", fn, i, j);
                    break;
                }
                buf[sizeof buf - 1] = '\0';
                s = buf;
            }
            rb_puts(&r->body, looks_numeric(s) ? "<td class=\"num\">"
                                               : "<td>");
            escape_into(&r->body, s);
            rb_puts(&r->body, "</td>");
        }
        rb_puts(&r->body, "</tr>\n");
    }
    rb_puts(&r->body, "</tbody></table></div>\n");
    gm_numloc_end(&nl);
    if (failed && !r->body.nomem) {
        r->body.len = mark;
        r->body.p[mark] = '\0';
        return e->status;
    }
    return finish_element(r, fn, e);
}

int report_table(gm_report *r, const char *caption, size_t ncol,
                 const char *const header[], size_t nrow,
                 const char *const cells[], gm_err *e)
{
    return table_common(r, "report_table", caption, ncol, header, nrow, NULL,
                        NULL, cells, e);
}

int report_table_fn(gm_report *r, const char *caption, size_t ncol,
                    const char *const header[], size_t nrow,
                    report_cell_fn fn, void *user, gm_err *e)
{
    return table_common(r, "report_table_fn", caption, ncol, header, nrow,
                        fn, user, NULL, e);
}

/* ---- axes and ticks ---------------------------------------------------------- */

#define MAX_TICKS 64

typedef struct axis {
    int log;
    double lo, hi;          /* data units (log: the values, not exponents) */
    double tlo, thi;        /* transformed range: lo..hi or log10 */
    double px0, px1;        /* pixel positions of tlo and thi */
    size_t nmajor, nminor;
    double major[MAX_TICKS], minor[MAX_TICKS * 8];
    int label_major[MAX_TICKS];
} axis;

/* Heckbert's nice number: 1, 2, 5 or 10 times a power of ten. */
static double nice_num(double x, int round)
{
    double ex = floor(log10(x));
    double f = x / pow(10, ex), nf;
    if (round)
        nf = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
    else
        nf = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
    return nf * pow(10, ex);
}

static void axis_linear(axis *a, double lo, double hi)
{
    if (!(hi > lo)) {
        double d = fabs(lo) > 0 ? fabs(lo) * 0.1 : 1.0;
        lo -= d;
        hi += d;
    }
    double step = nice_num(nice_num(hi - lo, 0) / 5, 1);
    double t0 = floor(lo / step) * step, t1 = ceil(hi / step) * step;
    a->log = 0;
    a->lo = a->tlo = t0;
    a->hi = a->thi = t1;
    a->nmajor = 0;
    for (double t = t0; t <= t1 + 0.5 * step && a->nmajor < MAX_TICKS;
         t += step) {
        double v = fabs(t) < 1e-9 * step ? 0.0 : t;
        a->label_major[a->nmajor] = 1;
        a->major[a->nmajor++] = v;
    }
    a->nminor = 0;
}

static void axis_log(axis *a, double lo, double hi)
{
    double d0 = floor(log10(lo)), d1 = ceil(log10(hi));
    if (d1 <= d0)
        d1 = d0 + 1;
    if (d1 - d0 > MAX_TICKS - 1)
        d0 = d1 - (MAX_TICKS - 1);
    a->log = 1;
    a->tlo = d0;
    a->thi = d1;
    a->lo = pow(10, d0);
    a->hi = pow(10, d1);
    int ndec = (int)(d1 - d0);
    int every = ndec > 10 ? (ndec + 9) / 10 : 1;
    a->nmajor = 0;
    a->nminor = 0;
    for (int k = 0; k <= ndec; k++) {
        a->label_major[a->nmajor] = k % every == 0;
        a->major[a->nmajor++] = d0 + k;
        if (k < ndec && ndec <= 6)
            for (int m = 2; m <= 9; m++)
                a->minor[a->nminor++] = d0 + k + log10((double)m);
    }
}

static double axis_px(const axis *a, double v)
{
    double t = a->log ? log10(v) : v;
    return a->px0 + (t - a->tlo) / (a->thi - a->tlo) * (a->px1 - a->px0);
}

/* Tick label into buf (SVG text content; may hold a <tspan>). */
static void tick_label(const axis *a, double t, double step, char *buf,
                       size_t cap)
{
    if (a->log) {
        int k = (int)lround(t);
        if (k >= -3 && k <= 4)
            snprintf(buf, cap, "%g", pow(10, k));
        else
            snprintf(buf, cap, "10<tspan dy=\"-6\" font-size=\"9\">%d"
                     "</tspan>", k);
        return;
    }
    /* fixed decimals from the step (1, 2, 5 x 10^k: exact), exponent form
       for very large or small axes */
    double big = fmax(fabs(a->tlo), fabs(a->thi));
    double ls = step > 0 ? floor(log10(step) + 1e-9) : 0;
    if (big < 1e6 && ls >= -5) {
        snprintf(buf, cap, "%.*f", ls < 0 ? (int)-ls : 0, t);
        return;
    }
    int prec = big > 0 ? (int)(floor(log10(big)) - ls) : 1;
    if (prec < 0)
        prec = 0;
    if (prec > 15)
        prec = 15;
    snprintf(buf, cap, "%.*e", prec, t);
}

/* ---- plots ------------------------------------------------------------------- */

static const char *const palette[10] = {
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
    "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"
};

static int point_ok(const axis *ax, const axis *ay, double x, double y)
{
    return isfinite(x) && isfinite(y) && (!ax->log || x > 0) &&
           (!ay->log || y > 0);
}

static void svg_text(rbuf *b, double x, double y, const char *anchor,
                     const char *cls, const char *text)
{
    rb_printf(b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\"%s%s%s>", x,
              y, anchor, cls ? " class=\"" : "", cls ? cls : "",
              cls ? "\"" : "");
    escape_into(b, text);
    rb_puts(b, "</text>\n");
}

/* Frame, grid, ticks, labels of a plot area [x0,x1] x [y0,y1] (pixels,
 * y0 top). */
static void draw_axes(rbuf *b, const axis *ax, const axis *ay, double x0,
                      double y0, double x1, double y1, const char *xlabel,
                      const char *ylabel)
{
    char lab[96];
    double xstep = ax->nmajor > 1 ? ax->major[1] - ax->major[0] : 1;
    double ystep = ay->nmajor > 1 ? ay->major[1] - ay->major[0] : 1;
    rb_puts(b, "<g class=\"grid\">\n");
    for (size_t i = 0; i < ax->nminor; i++) {
        double px = ax->px0 + (ax->minor[i] - ax->tlo) /
                    (ax->thi - ax->tlo) * (ax->px1 - ax->px0);
        rb_printf(b, "<line class=\"minor\" x1=\"%.1f\" y1=\"%.1f\" "
                  "x2=\"%.1f\" y2=\"%.1f\"/>\n", px, y0, px, y1);
    }
    for (size_t i = 0; i < ay->nminor; i++) {
        double py = ay->px0 + (ay->minor[i] - ay->tlo) /
                    (ay->thi - ay->tlo) * (ay->px1 - ay->px0);
        rb_printf(b, "<line class=\"minor\" x1=\"%.1f\" y1=\"%.1f\" "
                  "x2=\"%.1f\" y2=\"%.1f\"/>\n", x0, py, x1, py);
    }
    for (size_t i = 0; i < ax->nmajor; i++) {
        double px = ax->px0 + (ax->major[i] - ax->tlo) /
                    (ax->thi - ax->tlo) * (ax->px1 - ax->px0);
        rb_printf(b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>"
                  "\n", px, y0, px, y1);
    }
    for (size_t i = 0; i < ay->nmajor; i++) {
        double py = ay->px0 + (ay->major[i] - ay->tlo) /
                    (ay->thi - ay->tlo) * (ay->px1 - ay->px0);
        rb_printf(b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>"
                  "\n", x0, py, x1, py);
    }
    rb_puts(b, "</g>\n");
    rb_printf(b, "<rect class=\"frame\" x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
              "height=\"%.1f\"/>\n", x0, y0, x1 - x0, y1 - y0);
    rb_puts(b, "<g class=\"ticks\">\n");
    for (size_t i = 0; i < ax->nmajor; i++) {
        double px = ax->px0 + (ax->major[i] - ax->tlo) /
                    (ax->thi - ax->tlo) * (ax->px1 - ax->px0);
        rb_printf(b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>"
                  "\n", px, y1, px, y1 + 5);
        if (!ax->label_major[i])
            continue;
        tick_label(ax, ax->major[i], xstep, lab, sizeof lab);
        rb_printf(b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s"
                  "</text>\n", px, y1 + 18, lab);
    }
    for (size_t i = 0; i < ay->nmajor; i++) {
        double py = ay->px0 + (ay->major[i] - ay->tlo) /
                    (ay->thi - ay->tlo) * (ay->px1 - ay->px0);
        rb_printf(b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>"
                  "\n", x0 - 5, py, x0, py);
        if (!ay->label_major[i])
            continue;
        tick_label(ay, ay->major[i], ystep, lab, sizeof lab);
        rb_printf(b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%s"
                  "</text>\n", x0 - 8, py + 4, lab);
    }
    rb_puts(b, "</g>\n");
    if (xlabel)
        svg_text(b, 0.5 * (x0 + x1), y1 + 40, "middle", "axlabel", xlabel);
    if (ylabel) {
        rb_printf(b, "<text x=\"0\" y=\"0\" text-anchor=\"middle\" "
                  "class=\"axlabel\" transform=\"translate(%.1f %.1f) "
                  "rotate(-90)\">", x0 - 62, 0.5 * (y0 + y1));
        escape_into(b, ylabel);
        rb_puts(b, "</text>\n");
    }
}

static void plot_title(rbuf *b, double x, const char *title)
{
    if (title)
        svg_text(b, x, 22, "middle", "ptitle", title);
}

int report_lineplot(gm_report *r, const report_plot *p, gm_err *e)
{
    int rc = check_handle(r, "report_lineplot", e);
    if (rc)
        return rc;
    if (!p)
        return gm_err_set(e, GMSS_E_ARG, "report_lineplot: NULL plot");
    if (p->nseries > 0 && !p->series)
        return gm_err_set(e, GMSS_E_ARG, "report_lineplot: NULL series");
    for (size_t s = 0; s < p->nseries; s++)
        if (p->series[s].n > 0 && (!p->series[s].x || !p->series[s].y))
            return gm_err_set(e, GMSS_E_ARG, "report_lineplot: series %zu "
                              "has %zu points and NULL x or y", s,
                              p->series[s].n);
    if (p->nmarkers > 0 && !p->markers)
        return gm_err_set(e, GMSS_E_ARG, "report_lineplot: NULL markers");

    /* data range over what will be shown */
    axis ax = {0}, ay = {0};
    ax.log = p->log_x != 0;
    ay.log = p->log_y != 0;
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    size_t shown = 0, hidden = 0;
    for (size_t s = 0; s < p->nseries; s++)
        for (size_t k = 0; k < p->series[s].n; k++) {
            double x = p->series[s].x[k], y = p->series[s].y[k];
            if (!point_ok(&ax, &ay, x, y)) {
                hidden++;
                continue;
            }
            shown++;
            xlo = fmin(xlo, x);
            xhi = fmax(xhi, x);
            ylo = fmin(ylo, y);
            yhi = fmax(yhi, y);
        }
    for (size_t m = 0; m < p->nmarkers; m++) {
        double x = p->markers[m].x, y = p->markers[m].y;
        if (!point_ok(&ax, &ay, x, y))
            continue;
        shown++;
        xlo = fmin(xlo, x);
        xhi = fmax(xhi, x);
        ylo = fmin(ylo, y);
        yhi = fmax(yhi, y);
    }

    gm_numloc nl;
    if (gm_numloc_begin(&nl, e) != GMSS_OK)
        return e->status;
    const double W = 900, x0 = 90, x1 = 880, y0 = 40, y1 = 380;
    size_t nleg = p->nseries + (p->nmarkers > 0);
    size_t per_row = 4;
    size_t legrows = (nleg + per_row - 1) / per_row;
    double H = y1 + 60 + 20.0 * (double)legrows;
    r->nplots++;
    rbuf *b = &r->body;
    rb_printf(b, "<figure class=\"plot\">\n<svg viewBox=\"0 0 %.0f %.0f\" "
              "width=\"%.0f\" height=\"%.0f\" role=\"img\">\n", W, H, W, H);
    plot_title(b, 0.5 * (x0 + x1), p->title);

    if (shown == 0) {
        rb_printf(b, "<rect class=\"frame\" x=\"%.1f\" y=\"%.1f\" "
                  "width=\"%.1f\" height=\"%.1f\"/>\n", x0, y0, x1 - x0,
                  y1 - y0);
        svg_text(b, 0.5 * (x0 + x1), 0.5 * (y0 + y1), "middle", "nodata",
                 (ax.log || ay.log) && hidden ? "no positive finite data to "
                 "show on the log axis" : "no data");
    } else {
        if (ax.log)
            axis_log(&ax, xlo, xhi);
        else
            axis_linear(&ax, xlo, xhi);
        if (ay.log)
            axis_log(&ay, ylo, yhi);
        else
            axis_linear(&ay, ylo, yhi);
        ax.px0 = x0;
        ax.px1 = x1;
        ay.px0 = y1;
        ay.px1 = y0;
        draw_axes(b, &ax, &ay, x0, y0, x1, y1, p->xlabel, p->ylabel);

        for (size_t s = 0; s < p->nseries; s++) {
            const report_series *sr = &p->series[s];
            const char *col = palette[s % 10];
            const char *dash = s >= 10 ? " stroke-dasharray=\"6 3\"" : "";
            int open = 0;
            size_t npts = 0;
            for (size_t k = 0; k < sr->n; k++) {
                double x = sr->x[k], y = sr->y[k];
                if (!point_ok(&ax, &ay, x, y)) {
                    if (open)
                        rb_puts(b, "\"/>\n");
                    open = 0;
                    continue;
                }
                if (!open) {
                    rb_printf(b, "<polyline class=\"series\" stroke=\"%s\"%s "
                              "points=\"", col, dash);
                    open = 1;
                }
                rb_printf(b, "%.1f,%.1f ", axis_px(&ax, x), axis_px(&ay, y));
                npts++;
            }
            if (open)
                rb_puts(b, "\"/>\n");
            if (npts == 1) /* a single point: show it */
                for (size_t k = 0; k < sr->n; k++)
                    if (point_ok(&ax, &ay, sr->x[k], sr->y[k]))
                        rb_printf(b, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" "
                                  "fill=\"%s\"/>\n", axis_px(&ax, sr->x[k]),
                                  axis_px(&ay, sr->y[k]), col);
        }
        for (size_t m = 0; m < p->nmarkers; m++) {
            const report_marker *mk = &p->markers[m];
            if (!point_ok(&ax, &ay, mk->x, mk->y))
                continue;
            double px = axis_px(&ax, mk->x), py = axis_px(&ay, mk->y);
            rb_printf(b, "<circle class=\"marker\" cx=\"%.1f\" cy=\"%.1f\" "
                      "r=\"5\"><title>", px, py);
            if (mk->label) {
                escape_into(b, mk->label);
                rb_puts(b, " ");
            }
            rb_printf(b, "(%.6g, %.6g)</title></circle>\n", mk->x, mk->y);
            if (mk->label && p->nmarkers <= REPORT_MAX_LABELLED_MARKERS)
                svg_text(b, px + 7, py - 7, "start", "mlabel", mk->label);
        }
    }

    /* legend */
    for (size_t i = 0; i < nleg; i++) {
        double lx = x0 + (double)(i % per_row) * 200;
        double ly = y1 + 62 + 20.0 * (double)(i / per_row);
        char name[64];
        const char *text;
        if (i < p->nseries) {
            const char *dash = i >= 10 ? " stroke-dasharray=\"6 3\"" : "";
            rb_printf(b, "<line class=\"series\" stroke=\"%s\"%s x1=\"%.1f\" "
                      "y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>\n",
                      palette[i % 10], dash, lx, ly - 4, lx + 24, ly - 4);
            text = p->series[i].name;
            if (!text) {
                snprintf(name, sizeof name, "series %zu", i + 1);
                text = name;
            }
        } else {
            rb_printf(b, "<circle class=\"marker\" cx=\"%.1f\" cy=\"%.1f\" "
                      "r=\"5\"/>\n", lx + 12, ly - 4);
            text = p->markers_name ? p->markers_name : "marked points";
        }
        svg_text(b, lx + 30, ly, "start", "legend", text);
    }
    rb_puts(b, "</svg>\n");
    if (hidden)
        rb_printf(b, "<figcaption>%zu point%s not shown (not finite%s)."
                  "</figcaption>\n", hidden, hidden == 1 ? "" : "s",
                  ax.log || ay.log ? ", or not positive on a log axis" : "");
    rb_puts(b, "</figure>\n");
    gm_numloc_end(&nl);
    return finish_element(r, "report_lineplot", e);
}

/* ---- heat map --------------------------------------------------------------- */

/* Viridis, sampled at 9 stops (the published matplotlib colour map). */
static const unsigned char viridis[9][3] = {
    {68, 1, 84}, {71, 44, 122}, {59, 81, 139}, {44, 113, 142},
    {33, 144, 141}, {39, 173, 129}, {92, 200, 99}, {170, 220, 50},
    {253, 231, 37}
};

static void colour_at(double t, char *buf, size_t cap)
{
    if (!(t >= 0))
        t = 0;
    if (t > 1)
        t = 1;
    double f = t * 8;
    int i = (int)floor(f);
    if (i >= 8)
        i = 7;
    double u = f - i;
    int c[3];
    for (int k = 0; k < 3; k++)
        c[k] = (int)lround(viridis[i][k] + u * (viridis[i + 1][k] -
                                                viridis[i][k]));
    snprintf(buf, cap, "#%02x%02x%02x", c[0], c[1], c[2]);
}

int report_heatmap(gm_report *r, const char *title, size_t nrow, size_t ncol,
                   const char *const row_labels[],
                   const char *const col_labels[], const double *values,
                   int log_scale, const char *row_title,
                   const char *col_title, gm_err *e)
{
    int rc = check_handle(r, "report_heatmap", e);
    if (rc)
        return rc;
    if (nrow == 0 || ncol == 0 || !values)
        return gm_err_set(e, GMSS_E_ARG, "report_heatmap: %s",
                          !values ? "NULL values" : "no rows or columns");
    if (ncol > SIZE_MAX / nrow)
        return gm_err_set(e, GMSS_E_ARG, "report_heatmap: %zu x %zu cells "
                          "overflow", nrow, ncol);

    /* blocks: br x bc original cells per drawn cell */
    size_t br = (nrow + REPORT_HEATMAP_MAX_ROWS - 1) / REPORT_HEATMAP_MAX_ROWS;
    size_t bc = (ncol + REPORT_HEATMAP_MAX_COLS - 1) / REPORT_HEATMAP_MAX_COLS;
    size_t nr = (nrow + br - 1) / br, nc = (ncol + bc - 1) / bc;
    double *cell = malloc(nr * nc * sizeof *cell);
    if (!cell) {
        r->broken = 1;
        return gm_err_set(e, GMSS_E_NOMEM, "report_heatmap: out of memory");
    }
    double vlo = INFINITY, vhi = -INFINITY;
    size_t bad = 0;
    for (size_t i = 0; i < nr; i++)
        for (size_t j = 0; j < nc; j++) {
            double m = NAN;
            for (size_t a = i * br; a < nrow && a < (i + 1) * br; a++)
                for (size_t c = j * bc; c < ncol && c < (j + 1) * bc; c++) {
                    double v = values[a * ncol + c];
                    if (!isfinite(v) || (log_scale && v <= 0)) {
                        bad++;
                        continue;
                    }
                    if (!(m >= v))
                        m = v;
                }
            cell[i * nc + j] = m;
            if (isfinite(m)) {
                vlo = fmin(vlo, m);
                vhi = fmax(vhi, m);
            }
        }

    gm_numloc nl;
    if (gm_numloc_begin(&nl, e) != GMSS_OK) {
        free(cell);
        return e->status;
    }
    axis cb = {0};
    int any = isfinite(vlo);
    if (any) {
        if (log_scale)
            axis_log(&cb, vlo, vhi);
        else
            axis_linear(&cb, vlo, vhi);
    }
    double cw = fmin(40, fmax(3, 700.0 / (double)nc));
    double ch = fmin(20, fmax(3, 480.0 / (double)nr));
    const double x0 = 110, y0 = 40;
    double x1 = x0 + cw * (double)nc, y1 = y0 + ch * (double)nr;
    double barx = x1 + 30;
    double W = barx + 110, H = y1 + 90;
    r->nplots++;
    rbuf *b = &r->body;
    rb_printf(b, "<figure class=\"plot\">\n<svg viewBox=\"0 0 %.0f %.0f\" "
              "width=\"%.0f\" height=\"%.0f\" role=\"img\">\n", W, H, W, H);
    plot_title(b, 0.5 * (x0 + x1), title);
    int tips = nr * nc <= 5000; /* tooltips add ~50 bytes a cell */
    char col[16], lab[96];
    rb_puts(b, "<g shape-rendering=\"crispEdges\">\n"); /* no seams */
    for (size_t i = 0; i < nr; i++)
        for (size_t j = 0; j < nc; j++) {
            double v = cell[i * nc + j];
            double t = 0;
            if (isfinite(v)) {
                double tv = log_scale ? log10(v) : v;
                t = (tv - cb.tlo) / (cb.thi - cb.tlo);
                colour_at(t, col, sizeof col);
            } else
                snprintf(col, sizeof col, "#cccccc");
            rb_printf(b, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" "
                      "height=\"%.2f\" fill=\"%s\">", x0 + cw * (double)j,
                      y0 + ch * (double)i, cw + 0.05, ch + 0.05, col);
            if (tips) {
                rb_puts(b, "<title>");
                if (br == 1 && row_labels && row_labels[i])
                    escape_into(b, row_labels[i]);
                else
                    rb_printf(b, "row %zu", i * br + 1);
                rb_puts(b, ", ");
                if (bc == 1 && col_labels && col_labels[j])
                    escape_into(b, col_labels[j]);
                else
                    rb_printf(b, "column %zu", j * bc + 1);
                if (isfinite(v))
                    rb_printf(b, ": %.6g", v);
                else
                    rb_puts(b, ": no value");
                rb_puts(b, "</title>");
            }
            rb_puts(b, "</rect>\n");
        }
    rb_puts(b, "</g>\n");
    rb_printf(b, "<rect class=\"frame\" x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
              "height=\"%.1f\"/>\n", x0, y0, x1 - x0, y1 - y0);

    /* labels, thinned to >= 12 px apart */
    size_t rstep = (size_t)ceil(12.0 / ch), cstep = (size_t)ceil(12.0 / cw);
    for (size_t i = 0; i < nr; i += rstep) {
        if (br == 1 && row_labels && row_labels[i])
            snprintf(lab, sizeof lab, "%s", row_labels[i]);
        else
            snprintf(lab, sizeof lab, "%zu", i * br + 1);
        svg_text(b, x0 - 6, y0 + ch * ((double)i + 0.5) + 4, "end", "hlabel",
                 lab);
    }
    for (size_t j = 0; j < nc; j += cstep) {
        if (bc == 1 && col_labels && col_labels[j])
            snprintf(lab, sizeof lab, "%s", col_labels[j]);
        else
            snprintf(lab, sizeof lab, "%zu", j * bc + 1);
        double px = x0 + cw * ((double)j + 0.5);
        rb_printf(b, "<text x=\"0\" y=\"0\" text-anchor=\"end\" "
                  "class=\"hlabel\" transform=\"translate(%.1f %.1f) "
                  "rotate(-90)\">", px + 4, y1 + 6);
        escape_into(b, lab);
        rb_puts(b, "</text>\n");
    }
    if (row_title) {
        rb_printf(b, "<text x=\"0\" y=\"0\" text-anchor=\"middle\" "
                  "class=\"axlabel\" transform=\"translate(%.1f %.1f) "
                  "rotate(-90)\">", 18.0, 0.5 * (y0 + y1));
        escape_into(b, row_title);
        rb_puts(b, "</text>\n");
    }
    if (col_title)
        svg_text(b, 0.5 * (x0 + x1), y1 + 70, "middle", "axlabel", col_title);

    /* colour bar */
    if (any) {
        const int nstrip = 64;
        double bh = y1 - y0;
        for (int k = 0; k < nstrip; k++) {
            colour_at((k + 0.5) / nstrip, col, sizeof col);
            rb_printf(b, "<rect x=\"%.1f\" y=\"%.2f\" width=\"18\" "
                      "height=\"%.2f\" fill=\"%s\"/>\n", barx,
                      y1 - bh * (k + 1) / nstrip, bh / nstrip + 0.05, col);
        }
        rb_printf(b, "<rect class=\"frame\" x=\"%.1f\" y=\"%.1f\" "
                  "width=\"18\" height=\"%.1f\"/>\n", barx, y0, bh);
        cb.px0 = y1;
        cb.px1 = y0;
        double step = cb.nmajor > 1 ? cb.major[1] - cb.major[0] : 1;
        for (size_t i = 0; i < cb.nmajor; i++) {
            double py = cb.px0 + (cb.major[i] - cb.tlo) / (cb.thi - cb.tlo) *
                        (cb.px1 - cb.px0);
            rb_printf(b, "<line class=\"tick\" x1=\"%.1f\" y1=\"%.1f\" "
                      "x2=\"%.1f\" y2=\"%.1f\"/>\n", barx + 18, py,
                      barx + 23, py);
            if (!cb.label_major[i])
                continue;
            tick_label(&cb, cb.major[i], step, lab, sizeof lab);
            rb_printf(b, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"start\">"
                      "%s</text>\n", barx + 26, py + 4, lab);
        }
    }
    rb_puts(b, "</svg>\n<figcaption>");
    rb_printf(b, "%zu &#215; %zu values, %s colour scale", nrow, ncol,
              log_scale ? "logarithmic" : "linear");
    if (br > 1 || bc > 1)
        rb_printf(b, "; each cell is the maximum over a block of %zu &#215; "
                  "%zu values", br, bc);
    if (bad)
        rb_printf(b, "; %zu value%s not finite%s left out (a cell with no "
                  "value left is grey)", bad, bad == 1 ? "" : "s",
                  log_scale ? " or not positive" : "");
    rb_puts(b, ".</figcaption>\n</figure>\n");
    gm_numloc_end(&nl);
    free(cell);
    return finish_element(r, "report_heatmap", e);
}

/* ---- writing ----------------------------------------------------------------- */

static const char css[] =
    "body{font-family:-apple-system,'Segoe UI',Helvetica,Arial,sans-serif;"
    "margin:0 auto;max-width:1000px;padding:0 1.5em 3em;color:#1b1b1b;"
    "line-height:1.45}\n"
    "h1{font-size:1.6em;border-bottom:2px solid #1f77b4;padding:.6em 0 .3em}\n"
    "h2{font-size:1.25em;margin-top:2em;border-bottom:1px solid #ccc}\n"
    "nav{background:#f5f7fa;border:1px solid #dde3ea;padding:.3em 1.2em;"
    "margin:1em 0}\n"
    "nav h2{font-size:1em;border:0;margin:.6em 0 .2em}\n"
    ".warn{background:#fff4e5;border-left:5px solid #ff7f0e;padding:.5em .8em;"
    "margin:.8em 0}\n"
    ".tablewrap{overflow-x:auto;margin:1em 0}\n"
    "table{border-collapse:collapse;font-size:.9em}\n"
    "caption{text-align:left;font-weight:600;padding:.3em 0}\n"
    "th,td{border:1px solid #d0d7de;padding:.25em .6em}\n"
    "th{background:#eef2f6;text-align:left}\n"
    "td.num{text-align:right;font-variant-numeric:tabular-nums;"
    "white-space:nowrap}\n"
    "tbody tr:nth-child(even){background:#fafbfc}\n"
    "figure.plot{margin:1.2em 0}\n"
    "figure.plot svg{max-width:100%;height:auto;font-size:12px;"
    "font-family:inherit}\n"
    "figcaption{font-size:.85em;color:#555}\n"
    "svg .grid line{stroke:#e3e3e3;stroke-width:1}\n"
    "svg .grid line.minor{stroke:#f1f1f1}\n"
    "svg .frame{fill:none;stroke:#333;stroke-width:1}\n"
    "svg .ticks line,svg line.tick{stroke:#333}\n"
    "svg .series{fill:none;stroke-width:1.6;stroke-linejoin:round}\n"
    "svg .marker{fill:#fff;stroke:#000;stroke-width:1.5}\n"
    "svg .ptitle{font-size:15px;font-weight:600}\n"
    "svg .axlabel{font-size:13px}\n"
    "svg .mlabel,svg .hlabel{font-size:10px}\n"
    "svg .nodata{fill:#888;font-size:14px}\n"
    "footer{margin-top:3em;font-size:.8em;color:#777}\n";

static int write_all(int fd, const char *p, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR)
                continue;
            return -1;
        }
        p += w;
        n -= (size_t)w;
    }
    return 0;
}

int report_close(gm_report *r, gm_err *e)
{
    if (!r)
        return gm_err_set(e, GMSS_E_ARG, "report_close: NULL report");
    int rc = check_handle(r, "report_close", e);
    if (rc) {
        report_discard(r);
        return rc;
    }
    rbuf head = {0};
    rb_puts(&head, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n"
            "<meta charset=\"utf-8\">\n<title>");
    escape_into(&head, r->title);
    rb_printf(&head, "</title>\n<style>\n%s</style>\n</head>\n<body>\n"
              "<header><h1>", css);
    escape_into(&head, r->title);
    rb_puts(&head, "</h1></header>\n");
    if (r->nsections || r->nwarnings) {
        rb_puts(&head, "<nav>\n");
        if (r->nsections)
            rb_printf(&head, "<h2>Contents</h2>\n<ol>\n%s</ol>\n",
                      r->toc.p ? r->toc.p : "");
        if (r->nwarnings)
            rb_printf(&head, "<h2>%zu warning%s</h2>\n<ul>\n%s</ul>\n",
                      r->nwarnings, r->nwarnings == 1 ? "" : "s",
                      r->warns.p ? r->warns.p : "");
        rb_puts(&head, "</nav>\n");
    }
    rb_puts(&head, "<main>\n");
    rbuf tail = {0};
    if (r->in_section)
        rb_puts(&tail, "</section>\n");
    rb_puts(&tail, "</main>\n<footer>Written by gmss.</footer>\n"
            "</body>\n</html>\n");
    if (head.nomem || tail.nomem) {
        free(head.p);
        free(tail.p);
        report_discard(r);
        return gm_err_set(e, GMSS_E_NOMEM, "report_close: out of memory");
    }
    int werr = 0;
    if (write_all(r->fd, head.p, head.len) != 0 ||
        (r->body.len && write_all(r->fd, r->body.p, r->body.len) != 0) ||
        write_all(r->fd, tail.p, tail.len) != 0)
        werr = errno;
    free(head.p);
    free(tail.p);
    if (werr) {
        rc = gm_err_set(e, GMSS_E_IO, "%s: writing the report: %s",
                        r->of.tmp, strerror(werr));
        report_discard(r);
        return rc;
    }
    /* flushed, closed and moved onto its name (no replace without force) */
    r->fd = -1;
    rc = gm_outfile_commit(&r->of, e);
    report_discard(r);
    return rc;
}
