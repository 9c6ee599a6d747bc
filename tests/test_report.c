/* test_report.c — the HTML report writer (io/report): a report with every
 * element, checked as text: well-formed (every tag the writer emits is
 * closed, in order), self-contained (no URL scheme, no script, nothing
 * fetched), text escaped, table cells exactly as given, tick values the
 * nice-number rule gives for the data (worked out by hand below), heat-map
 * colours at the ends of the scale, block aggregation, replace/force
 * semantics and no temporary file left behind.
 *
 * With GMSS_REPORT_OUT=path the full report is (also) written there and
 * kept, for tests/report_render.sh to render it in a browser. */
#include "check.h"
#include "punch.h"
#include "report.h"

#include <ctype.h>
#include <math.h>
#include <dirent.h>
#include <errno.h>
#include <sys/stat.h>
#include <unistd.h>

static char tmp[256];

static char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long sz = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *p = malloc((size_t)sz + 1);
    size_t got = p ? fread(p, 1, (size_t)sz, f) : 0;
    fclose(f);
    if (!p)
        return NULL;
    p[got] = '\0';
    if (n)
        *n = got;
    return p;
}

/* Tag balance: every <name ...> is closed by </name> in order, except the
 * void <meta> and self-closed <x/>; <!DOCTYPE> skipped; <style> content is
 * raw text.  Returns 0 when balanced, else describes the first problem. */
static int check_balanced(const char *html, char *why, size_t cap)
{
    char stack[64][16];
    int depth = 0;
    const char *p = html;
    while ((p = strchr(p, '<')) != NULL) {
        if (strncmp(p, "<!DOCTYPE", 9) == 0) {
            p = strchr(p, '>');
            if (!p)
                break;
            continue;
        }
        int closing = p[1] == '/';
        const char *n = p + 1 + closing;
        size_t len = 0;
        while (isalnum((unsigned char)n[len]))
            len++;
        if (len == 0 || len >= 16) {
            snprintf(why, cap, "bad tag at offset %ld", (long)(p - html));
            return -1;
        }
        const char *end = strchr(n, '>');
        if (!end) {
            snprintf(why, cap, "unterminated tag at offset %ld",
                     (long)(p - html));
            return -1;
        }
        char name[16];
        memcpy(name, n, len);
        name[len] = '\0';
        int selfclose = end[-1] == '/';
        if (closing) {
            if (depth == 0 || strcmp(stack[depth - 1], name) != 0) {
                snprintf(why, cap, "</%s> at offset %ld closes <%s>", name,
                         (long)(p - html), depth ? stack[depth - 1] : "-");
                return -1;
            }
            depth--;
        } else if (!selfclose && strcmp(name, "meta") != 0) {
            if (depth == 64) {
                snprintf(why, cap, "nesting too deep");
                return -1;
            }
            snprintf(stack[depth++], 16, "%s", name);
            if (strcmp(name, "style") == 0) {
                const char *c = strstr(end, "</style>");
                if (!c) {
                    snprintf(why, cap, "unterminated <style>");
                    return -1;
                }
                end = c - 1;
            }
        }
        p = end + 1;
    }
    if (depth != 0) {
        snprintf(why, cap, "<%s> never closed", stack[depth - 1]);
        return -1;
    }
    return 0;
}

static size_t count(const char *h, const char *needle)
{
    size_t n = 0;
    for (const char *p = h; (p = strstr(p, needle)) != NULL; p++)
        n++;
    return n;
}

static int has_icase(const char *h, const char *needle)
{
    size_t n = strlen(needle);
    for (const char *p = h; *p; p++) {
        size_t i = 0;
        while (i < n && tolower((unsigned char)p[i]) == needle[i])
            i++;
        if (i == n)
            return 1;
    }
    return 0;
}

/* The text of the k-th (0-based) <svg>...</svg> in h, in a static buffer. */
static const char *svg_n(const char *h, int k)
{
    static char *buf = NULL;
    free(buf);
    buf = NULL;
    const char *p = h;
    for (int i = 0; i <= k; i++) {
        p = strstr(p, "<svg");
        if (!p)
            return "";
        if (i < k)
            p++;
    }
    const char *q = strstr(p, "</svg>");
    if (!q)
        return "";
    size_t n = (size_t)(q - p);
    buf = malloc(n + 1);
    memcpy(buf, p, n);
    buf[n] = '\0';
    return buf;
}

static int fmt_cell(void *user, size_t row, size_t col, char *buf,
                    size_t cap)
{
    (void)user;
    snprintf(buf, cap, "r%zu-c%zu", row, col);
    return 0;
}

static int fail_cell(void *user, size_t row, size_t col, char *buf,
                     size_t cap)
{
    (void)user;
    (void)col;
    snprintf(buf, cap, "FAILTABLECELL");
    return row == 2;
}

/* ratios: column 1 flagged when below 1 (issue 19) */
static const double ratio_v[4] = {1.5, 0.75, 1.0, 0.999};
static int ratio_cell(void *user, size_t row, size_t col, char *buf,
                      size_t cap)
{
    (void)user;
    if (col == 0) {
        snprintf(buf, cap, "item %zu", row + 1);
        return 0;
    }
    snprintf(buf, cap, "%.4g", ratio_v[row]);
    return ratio_v[row] < 1 ? REPORT_CELL_BAD : 0;
}

/* Issue 19 additions: flagged cells, clipped heat map, links, SHA-256 */
static void test_issue19(void)
{
    char path[300];
    snprintf(path, sizeof path, "%s/i19.html", tmp);
    gm_report *r = NULL;
    gm_err e;
    int rc = report_open(path, "issue 19", 0, &r, &e);
    static const char *const head[2] = {"item", "ratio (1)"};
    if (!rc)
        rc = report_table_fn(r, "ratios", 2, head, 4, ratio_cell, NULL, &e);
    size_t nbad = report_nbad(r);
    /* 6 decades of values, clipped to 3: 1e-6 .. 1 in a 2 x 3 map */
    static const double v[6] = {1, 1e-1, 1e-2, 1e-4, 1e-5, 1e-6};
    static const char *const rl[2] = {"1.5 Hz", "2.5 Hz"};
    static const char *const cl[3] = {"10 Hz", "20 Hz", "30 Hz"};
    if (!rc)
        rc = report_heatmap_clip(r, "clipped", 2, 3, rl, cl, v, 1, 3.0,
                                 "s (Hz)", "l (Hz)", &e);
    static const char *const lt[2] = {"a.csv", "b <&>.csv"};
    if (!rc)
        rc = report_links(r, "Tables:", 2, lt, lt, &e);
    int rc_bad = r ? report_links(r, "x", 1, NULL, lt, &e) : -1;
    if (!rc)
        rc = report_close(r, &e);
    else
        report_discard(r);
    CHECK(rc == GMSS_OK && rc_bad == GMSS_E_ARG, "issue 19 report written "
          "(%s); NULL link arrays refused", rc ? e.msg : "ok");
    char *h = slurp(path, NULL);
    if (!h) {
        CHECK(0, "read %s", path);
        return;
    }
    CHECK(nbad == 2 && strstr(h, "<td class=\"num bad\">0.75</td>")
              && strstr(h, "<td class=\"num bad\">0.999</td>")
              && strstr(h, "<td class=\"num\">1</td>")
              && strstr(h, "<td class=\"num\">1.5</td>")
              && strstr(h, "td.bad{color:#b00020"),
          "ratios 0.75 and 0.999 flagged red (%zu), 1 and 1.5 not", nbad);
    /* colours: 1 -> viridis end, 1e-3 and below -> viridis start: the
     * three values 1e-4, 1e-5, 1e-6 all at the bottom colour */
    CHECK(count(h, "fill=\"#440154\">") == 3 + 0
              && count(h, "fill=\"#fde725\">") == 1,
          "clipped at 3 decades: 3 cells (1e-4..1e-6) in the lowest colour, "
          "1 in the top (%zu, %zu)", count(h, "fill=\"#440154\">"),
          count(h, "fill=\"#fde725\">"));
    CHECK(strstr(h, "colours span 3 decades below the largest value 1: 3 "
                    "cells below 0.001 (smallest 1e-06) are drawn in the "
                    "lowest colour") != NULL,
          "the caption states the clip");
    CHECK(strstr(h, "<title>2.5 Hz, 30 Hz: 1e-06</title>") != NULL,
          "hover: the cell's labels and its (unclipped) value");
    CHECK(strstr(h, "<p class=\"links\">Tables: <a href=\"a.csv\">a.csv"
                    "</a><a href=\"b &lt;&amp;&gt;.csv\">b &lt;&amp;&gt;.csv"
                    "</a></p>") != NULL,
          "links escaped in text and href");
    char why[200] = "";
    CHECK(check_balanced(h, why, sizeof why) == 0, "balanced: %s", why);
    free(h);

    /* SHA-256: FIPS 180-2 test vectors (independent of nettle) */
    char f1[300];
    snprintf(f1, sizeof f1, "%s/abc.bin", tmp);
    FILE *fp = fopen(f1, "wb");
    if (fp) {
        fputs("abc", fp);
        fclose(fp);
    }
    char hex[65];
    long long n = -1;
    rc = report_sha256_file(f1, hex, &n, &e);
    CHECK(rc == GMSS_OK && n == 3
              && strcmp(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a"
                             "9cb410ff61f20015ad") == 0,
          "SHA-256('abc') = FIPS 180-2 vector (%s)", rc ? e.msg : hex);
    /* one million 'a': more than one 64 KiB read */
    fp = fopen(f1, "wb");
    for (int k = 0; fp && k < 1000000; k++)
        fputc('a', fp);
    if (fp)
        fclose(fp);
    rc = report_sha256_file(f1, hex, &n, &e);
    CHECK(rc == GMSS_OK && n == 1000000
              && strcmp(hex, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a49720"
                             "0e046d39ccc7112cd0") == 0,
          "SHA-256 of 10^6 'a' (16 reads) = FIPS 180-2 vector");
    unlink(f1);
    rc = report_sha256_file(f1, hex, &n, &e);
    CHECK(rc == GMSS_E_IO && strstr(e.msg, "abc.bin"),
          "missing file: %s", e.msg);
    unlink(path);
}

static int tmp_files_left(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    int n = 0;
    struct dirent *de;
    while ((de = readdir(d)) != NULL)
        if (strstr(de->d_name, ".tmp-") ||
            strncmp(de->d_name, ".gmss-", 6) == 0) /* io/outfile.h */
            n++;
    closedir(d);
    return n;
}

static void test_escape(void)
{
    char buf[128];
    size_t n = report_escape("<a&b>\"'", buf, sizeof buf);
    CHECK(strcmp(buf, "&lt;a&amp;b&gt;&quot;&#39;") == 0 && n == strlen(buf),
          "escape of < & > \" ' (%s)", buf);
    report_escape("x\xff" "y", buf, sizeof buf);
    CHECK(strcmp(buf, "x\xEF\xBF\xBDy") == 0, "invalid UTF-8 -> U+FFFD");
    report_escape("\xCE\xBE_s \xE2\x89\xA4 1", buf, sizeof buf);
    CHECK(strcmp(buf, "\xCE\xBE_s \xE2\x89\xA4 1") == 0,
          "valid UTF-8 (xi, <=) kept");
    report_escape("\xC0\xAF", buf, sizeof buf);
    CHECK(strcmp(buf, "\xEF\xBF\xBD\xEF\xBF\xBD") == 0,
          "overlong encoding rejected");
    char small[6];
    n = report_escape("<<<<", small, sizeof small);
    CHECK(n == 16 && strlen(small) == 5, "truncated escape, full length %zu",
          n);
}

/* SDOF transmissibility |H(r)| = 1/sqrt((1-r^2)^2 + (2 zeta r)^2): a curve
 * with a known peak near r = 1 for the log-log plot. */
static double transmissibility(double r, double zeta)
{
    return 1.0 / sqrt((1 - r * r) * (1 - r * r) + 4 * zeta * zeta * r * r);
}

static void build_full(const char *path, int force, gm_err *e, int *ok)
{
    gm_report *r = NULL;
    *ok = 0;
    int rc = report_open(path, "Run <script>alert(1)</script> & co", force,
                         &r, e);
    CHECK(rc == GMSS_OK, "report_open: %s", rc ? e->msg : "ok");
    if (rc)
        return;
    rc |= report_paragraph(r, "Before any section.", e);
    rc |= report_section(r, "Inputs & <checks>", e);
    rc |= report_paragraph(r, "a < b && c > d\n\nsecond \"paragraph\"", e);
    rc |= report_warning(r, "mass ratio 0.12 > 0.1 <b>", e);
    const char *hdr[] = {"mode", "freq_hz", "note"};
    const char *cells[] = {"1", "6.17639", "rigid?",
                           "2", "1.2345e-07", NULL,
                           "3", "-0.000", "x<y"};
    rc |= report_table(r, "Recovered <modes>", 3, hdr, 3, cells, e);
    rc |= report_table_fn(r, "formatted", 2, NULL, 2, fmt_cell, NULL, e);
    CHECK(rc == GMSS_OK, "text elements: %s", rc ? e->msg : "ok");

    /* argument errors leave the report usable and add nothing */
    CHECK(report_table(r, "zero columns", 0, NULL, 0, NULL, e) == GMSS_E_ARG,
          "table with no columns: GMSS_E_ARG");
    CHECK(report_table_fn(r, "failing", 1, NULL, 5, fail_cell, NULL, e)
              == GMSS_E_ARG && strstr(e->msg, "row 2"),
          "failing formatter: %s", e->msg);
    report_plot bad = {0};
    report_series bs = {"b", 3, NULL, NULL};
    bad.nseries = 1;
    bad.series = &bs;
    CHECK(report_lineplot(r, &bad, e) == GMSS_E_ARG, "series without data");
    CHECK(report_heatmap(r, "h", 0, 3, NULL, NULL, NULL, 0, NULL, NULL, e)
              == GMSS_E_ARG, "empty heat map");

    rc = report_section(r, "Plots", e);
    /* plot 0: log-log, x in [0.1, 10] (2 decades), y peaking at 1/(2 zeta) */
    enum { N = 200 };
    static double x[N], y1[N], y2[N];
    for (int k = 0; k < N; k++) {
        x[k] = 0.1 * pow(100.0, k / (N - 1.0));
        y1[k] = transmissibility(x[k], 0.02);
        y2[k] = transmissibility(x[k], 0.05);
    }
    report_series s2[2] = {{"zeta = 0.02", N, x, y1},
                           {"zeta = 0.05", N, x, y2}};
    report_marker pk[2] = {{1.0, 1 / 0.04, "peak 2%"},
                           {1.0, 1 / 0.10, "peak 5%"}};
    report_plot p0 = {"SRS <peaks>", "f / f_n", "A / A_0", 1, 1, 2, s2, 2, pk,
                      "v0 peaks"};
    rc |= report_lineplot(r, &p0, e);

    /* plot 1: linear, y = 0.3 k for k = 0..31 -> [0, 9.3]: nice range 10
     * (range 9.3 -> 10), step 10/5 = 2: ticks 0 2 4 6 8 10; x = k:
     * [0, 31] -> range nice 50, step 10: ticks 0 10 20 30 40 */
    static double lx[32], ly[32];
    for (int k = 0; k < 32; k++) {
        lx[k] = k;
        ly[k] = 0.3 * k;
    }
    ly[5] = NAN; /* breaks the line, is reported */
    report_series s1 = {"ramp", 32, lx, ly};
    report_plot p1 = {"linear", "k", "0.3 k", 0, 0, 1, &s1, 0, NULL, NULL};
    rc |= report_lineplot(r, &p1, e);

    /* plot 2: nothing positive on a log axis */
    static double zx[3] = {1, 2, 3}, zy[3] = {0, -1, 0};
    report_series s0 = {"zeros", 3, zx, zy};
    report_plot p2 = {"empty", "x", "y", 0, 1, 1, &s0, 0, NULL, NULL};
    rc |= report_lineplot(r, &p2, e);

    /* plot 3: 12 series (dashed beyond 10), 20 markers (no text labels) */
    static double mx[12][10], my[12][10];
    report_series many[12];
    report_marker mk[20];
    char names[12][16];
    for (int s = 0; s < 12; s++) {
        for (int k = 0; k < 10; k++) {
            mx[s][k] = k;
            my[s][k] = s + 0.1 * k;
        }
        snprintf(names[s], sizeof names[s], "s%d", s);
        many[s] = (report_series){names[s], 10, mx[s], my[s]};
    }
    for (int m = 0; m < 20; m++)
        mk[m] = (report_marker){m * 0.4, 5, "m"};
    report_plot p3 = {"many", NULL, NULL, 0, 0, 12, many, 20, mk, NULL};
    rc |= report_lineplot(r, &p3, e);
    CHECK(rc == GMSS_OK, "plots: %s", rc ? e->msg : "ok");

    /* heat map 4: 4 x 5 linear 0..100 -> colour axis ticks 0..100 step 20 */
    rc = report_section(r, "Pair bounds Q_sl", e);
    double v[20];
    for (int i = 0; i < 20; i++)
        v[i] = 100.0 * i / 19;
    v[7] = NAN;
    const char *rl[] = {"s1", "s2", "s3", "s<4>"};
    const char *cl[] = {"l1", "l2", "l3", "l4", "l5"};
    rc |= report_heatmap(r, "Q_sl linear", 4, 5, rl, cl, v, 0,
                         "spacecraft mode", "LV mode", e);
    /* heat map 5: 300 x 500 log scale -> blocks of 3 x 4 */
    size_t nr = 300, nc = 500;
    double *big = malloc(nr * nc * sizeof *big);
    for (size_t i = 0; i < nr; i++)
        for (size_t j = 0; j < nc; j++)
            big[i * nc + j] = exp(-0.01 * (double)(i + j)) *
                              (1 + (double)((i * 7 + j) % 5));
    big[0] = 0; /* not positive: grey unless its block has others */
    rc |= report_heatmap(r, "Q_sl big", nr, nc, NULL, NULL, big, 1, NULL,
                         NULL, e);
    free(big);
    CHECK(rc == GMSS_OK, "heat maps: %s", rc ? e->msg : "ok");

    rc = report_close(r, e);
    CHECK(rc == GMSS_OK, "report_close: %s", rc ? e->msg : "ok");
    *ok = rc == GMSS_OK;
}

static void test_full(void)
{
    char path[512];
    snprintf(path, sizeof path, "%s/full.html", tmp);
    gm_err e;
    int ok;
    build_full(path, 0, &e, &ok);
    if (!ok)
        return;
    size_t n;
    char *h = slurp(path, &n);
    CHECK(h && n > 1000, "report written (%zu bytes)", h ? n : 0);
    if (!h)
        return;
    char why[160] = "";
    CHECK(strncmp(h, "<!DOCTYPE html>\n<html", 21) == 0, "HTML5 doctype");
    CHECK(check_balanced(h, why, sizeof why) == 0, "tags balanced %s", why);
    CHECK(!has_icase(h, "http"), "no http in the file");
    CHECK(!has_icase(h, "<script"), "no <script> element");
    CHECK(!has_icase(h, "url(") && !has_icase(h, "@import") &&
          !has_icase(h, " src="), "nothing fetched (url(), @import, src=)");
    CHECK(strstr(h, "<title>Run &lt;script&gt;alert(1)&lt;/script&gt; "
                    "&amp; co</title>") != NULL, "title escaped");
    CHECK(strstr(h, "<h2>Inputs &amp; &lt;checks&gt;</h2>") != NULL,
          "heading escaped");
    CHECK(strstr(h, "<p>a &lt; b &amp;&amp; c &gt; d</p>\n<p>second "
                    "&quot;paragraph&quot;</p>") != NULL,
          "paragraph escaped and split at the blank line");
    CHECK(strstr(h, "<td class=\"num\">6.17639</td>") &&
          strstr(h, "<td class=\"num\">1.2345e-07</td>") &&
          strstr(h, "<td class=\"num\">-0.000</td>"),
          "table numbers exactly as given, right-aligned");
    CHECK(strstr(h, "<td>x&lt;y</td>") && strstr(h, "<td></td>"),
          "text and NULL cells");
    CHECK(strstr(h, "<caption>Recovered &lt;modes&gt;</caption>") != NULL,
          "caption escaped");
    CHECK(strstr(h, "<td>r1-c1</td>") != NULL, "formatter cells");
    CHECK(!strstr(h, "FAILTABLECELL") && !strstr(h, "zero columns") &&
          !strstr(h, "failing"), "failed tables added nothing");
    CHECK(strstr(h, "<h2>1 warning</h2>") &&
          strstr(h, "<a href=\"#w1\">mass ratio 0.12 &gt; 0.1 &lt;b&gt;</a>"),
          "warning counted and linked at the top");
    CHECK(strstr(h, "<a href=\"#s3\">Pair bounds Q_sl</a>") != NULL,
          "contents list");
    CHECK(count(h, "<svg") == 6 && count(h, "</svg>") == 6, "six plots");
    CHECK(count(h, "<section") == 3, "three sections");

    /* plot 0: log-log.  x decades 10^-1 .. 10^1, labels 0.1 1 10, minor
     * ticks 2..9 in each of the 2 decades; y from ~0.01 (r = 10:
     * 1/99) to 25: decades 10^-2 .. 10^2 */
    const char *s = svg_n(h, 0);
    CHECK(strstr(s, ">0.1</text>") && strstr(s, ">1</text>") &&
          strstr(s, ">10</text>"), "log x labels 0.1 1 10");
    CHECK(strstr(s, ">0.01</text>") && strstr(s, ">100</text>") &&
          !strstr(s, ">1000</text>"), "log y labels 0.01 .. 100");
    CHECK(count(s, "class=\"minor\"") == 2 * 8 + 4 * 8,
          "minor ticks 2..9 per decade (%zu)", count(s, "class=\"minor\""));
    CHECK(count(s, "<polyline") == 2, "two curves");
    CHECK(strstr(s, "<title>peak 2% (1, 25)</title>") != NULL,
          "marker tooltip with its coordinates");
    CHECK(strstr(s, ">peak 5%</text>") != NULL, "marker text label");
    CHECK(strstr(s, ">v0 peaks</text>") && strstr(s, ">zeta = 0.05</text>"),
          "legend entries");
    CHECK(strstr(s, "SRS &lt;peaks&gt;") != NULL, "plot title escaped");

    s = svg_n(h, 1);
    CHECK(strstr(s, ">0</text>") && strstr(s, ">2</text>") &&
          strstr(s, ">8</text>") && strstr(s, ">10</text>") &&
          !strstr(s, ">12</text>") && !strstr(s, ">1</text>"),
          "linear y ticks 0 2 4 6 8 10");
    CHECK(strstr(s, ">30</text>") && strstr(s, ">40</text>") &&
          !strstr(s, ">50</text>") && !strstr(s, ">5</text>"),
          "linear x ticks 0 10 20 30 40");
    CHECK(count(s, "<polyline") == 2, "NaN breaks the line in two");
    CHECK(strstr(h, "1 point not shown (not finite).") != NULL,
          "hidden point reported");

    s = svg_n(h, 2);
    CHECK(strstr(s, "no positive finite data") != NULL,
          "empty log plot says so");

    s = svg_n(h, 3);
    CHECK(count(s, "stroke-dasharray") == 2 * 2, "series 11-12 dashed "
          "(lines and legend)");
    CHECK(count(s, "class=\"mlabel\"") == 0 && count(s, "<title>m (") == 20,
          "20 markers: tooltips only");

    s = svg_n(h, 4);
    CHECK(strstr(s, "fill=\"#440154\"") && strstr(s, "fill=\"#fde725\""),
          "colour scale ends: 0 -> viridis start, 100 -> viridis end");
    CHECK(count(s, "fill=\"#cccccc\"") == 1, "NaN cell grey");
    CHECK(strstr(s, "<title>s&lt;4&gt;, l5: 100</title>") != NULL,
          "cell tooltip with labels and value");
    CHECK(strstr(s, ">100</text>") && strstr(s, ">0</text>"),
          "colour bar ticks 0 .. 100");
    CHECK(strstr(h, "4 &#215; 5 values, linear colour scale; 1 value not "
                    "finite left out") != NULL, "caption of the small map");

    s = svg_n(h, 5);
    CHECK(strstr(h, "300 &#215; 500 values, logarithmic colour scale; each "
                    "cell is the maximum over a block of 3 &#215; 4 values")
              != NULL, "big map aggregated in 3 x 4 blocks");
    CHECK(count(s, "<rect") == 100 * 125 + 1 + 64 + 1,
          "100 x 125 cells + frame + colour bar (%zu rects)",
          count(s, "<rect"));
    CHECK(count(s, "fill=\"#cccccc\"") == 0,
          "the zero is hidden by its block's maximum");
    CHECK(count(s, "<title>row ") == 100 * 125 &&
              strstr(s, "<title>row 1, column 1: ") != NULL,
          "every drawn cell of a big map has its value on hover (%zu)",
          count(s, "<title>row "));
    free(h);
    CHECK(tmp_files_left(tmp) == 0, "no temporary file left");

    /* existing report: refused without force, replaced with it */
    gm_report *r = NULL;
    int rc = report_open(path, "again", 0, &r, &e);
    CHECK(rc == GMSS_E_IO && r == NULL && strstr(e.msg, "force"),
          "existing report without force: %s", e.msg);
    rc = report_open(path, "again", 1, &r, &e);
    CHECK(rc == GMSS_OK, "with force: %s", rc ? e.msg : "ok");
    if (rc == GMSS_OK) {
        report_paragraph(r, "replacement", &e);
        CHECK(tmp_files_left(tmp) == 1, "temporary file exists while open");
        rc = report_close(r, &e);
        h = slurp(path, NULL);
        CHECK(rc == GMSS_OK && h && strstr(h, "<p>replacement</p>") &&
              !strstr(h, "<svg"), "replaced");
        free(h);
    }
    /* a report that appeared meanwhile is not overwritten */
    char p2[600];
    snprintf(p2, sizeof p2, "%s/race.html", tmp);
    rc = report_open(p2, "race", 0, &r, &e);
    CHECK(rc == GMSS_OK, "open race.html");
    if (rc == GMSS_OK) {
        FILE *f = fopen(p2, "w");
        if (f) {
            fputs("theirs", f);
            fclose(f);
        }
        rc = report_close(r, &e);
        h = slurp(p2, NULL);
        CHECK(rc == GMSS_E_IO && h && strcmp(h, "theirs") == 0,
              "report that appeared meanwhile kept: %s", e.msg);
        free(h);
    }
    /* discard */
    snprintf(p2, sizeof p2, "%s/discarded.html", tmp);
    rc = report_open(p2, "d", 0, &r, &e);
    report_discard(r);
    struct stat st;
    CHECK(rc == GMSS_OK && stat(p2, &st) != 0, "discard writes nothing");
    CHECK(tmp_files_left(tmp) == 0, "no temporary file left at the end");

    rc = report_open("/nonexistent-dir/x.html", "t", 0, &r, &e);
    CHECK(rc == GMSS_E_IO && r == NULL && strstr(e.msg, "/nonexistent-dir"),
          "missing directory fails at open: %s", e.msg);
    CHECK(report_open(NULL, "t", 0, &r, &e) == GMSS_E_ARG, "NULL path");
    CHECK(report_close(NULL, &e) == GMSS_E_ARG, "close NULL");
    report_discard(NULL);
}


/* ---- the run report's dominance share under CQC / DSC (session 11) ----
 * plugin/run_report_tables.c gives each ranked member bound the spacecraft
 * mode with the largest share of the combined terms r_s = |T_s| Q_s.
 * Until session 11 a CQC or DSC row got the ABS share r_s / sum r (only
 * RSS squared the terms).  The share now is mode s's row of the double
 * sum, r_s sum_p rho_sp r_p / sum_s sum_p rho_sp r_s r_p.  Checked here
 * against the sample run (gmss demo, then gmss run with combine_sc = abs,
 * rss, cqc, dsc): the report's CSV rows against shares computed here from
 * the spacecraft's own files (newsc_modes.pch member forces T_s,
 * newsc_modes.csv frequencies and damping), the run summary's Q_s per case
 * and rho written out below from the published formulas (Der Kiureghian
 * 1981; Rosenblueth & Elorduy 1969), not from core/bound.c. */

/* Der Kiureghian's CQC correlation of modes i, j (circular frequencies,
 * damping ratios) */
static double ref_rho_cqc(double wi, double zi, double wj, double zj)
{
    double r = wj / wi;
    double num = 8 * sqrt(zi * zj) * (zi + r * zj) * pow(r, 1.5);
    double den = (1 - r * r) * (1 - r * r) +
                 4 * zi * zj * r * (1 + r * r) +
                 4 * (zi * zi + zj * zj) * r * r;
    return num / den;
}

/* Rosenblueth's double-sum correlation for a motion of duration sd */
static double ref_rho_dsc(double wi, double zi, double wj, double zj,
                          double sd)
{
    double zpi = zi + 2 / (wi * sd), zpj = zj + 2 / (wj * sd);
    double eps = (wi * sqrt(1 - zi * zi) - wj * sqrt(1 - zj * zj)) /
                 (zpi * wi + zpj * wj);
    return 1 / (1 + eps * eps);
}

#define DOM_MAX_S 200

/* *nq Q_s values of case `icase` (0-based) of the run summary text js */
static int summary_qs(const char *js, int icase, double *q, int cap)
{
    const char *p = js;
    for (int k = 0; k <= icase && p; k++) {
        p = strstr(p, "\"Q_s\":[");
        if (p && k < icase)
            p++;
    }
    if (!p)
        return -1;
    p += strlen("\"Q_s\":[");
    int n = 0;
    while (*p && *p != ']' && n < cap) {
        char *end;
        q[n++] = strtod(p, &end);
        if (end == p)
            return -1;
        p = end;
        if (*p == ',')
            p++;
    }
    return n;
}

static void test_dominance_share(void)
{
    const char *exe = getenv("GMSS_EXE");
    if (!exe || !*exe || check_under_valgrind()) {
        CHECK(1, "# SKIP dominance share: %s",
              exe ? "under valgrind (the gmss child is not traced)"
                  : "GMSS_EXE not set");
        return;
    }
    char dir[300], args[900], out[256], err[4096];
    snprintf(dir, sizeof dir, "%s/dominance", tmp);
    snprintf(args, sizeof args, "demo '%s' --quiet", dir);
    int rc = check_run_cmd(exe, args, "report_dom", out, sizeof out, err,
                           sizeof err);
    CHECK(rc == 0, "gmss demo writes the sample (%d: %s)", rc, err);
    if (rc)
        return;
    /* the job: one form, LV RSS, every SC rule (same Q_s in each case) */
    char path[400];
    /* the seed job names form / combine_lv / combine_sc (the sample job
       runs the defaults and names none): its rules rewritten, as sample.ini */
    snprintf(path, sizeof path, "%s/sample_seed.ini", dir);
    char *ini = slurp(path, NULL);
    CHECK(ini != NULL, "read %s", path);
    if (!ini)
        return;
    snprintf(path, sizeof path, "%s/sample.ini", dir);
    FILE *f = fopen(path, "w");
    for (char *line = strtok(ini, "\n"); f && line;
         line = strtok(NULL, "\n")) {
        if (strncmp(line, "combine_sc", 10) == 0)
            fputs("combine_sc = abs,rss,cqc,dsc\n", f);
        else if (strncmp(line, "combine_lv", 10) == 0)
            fputs("combine_lv = rss\n", f);
        else if (strncmp(line, "form ", 5) == 0)
            fputs("form = paper\n", f);
        else
            fprintf(f, "%s\n", line);
    }
    free(ini);
    CHECK(f && fclose(f) == 0, "job rewritten");
    static char js[1 << 17];
    snprintf(args, sizeof args, "run '%s' --json --quiet --force", path);
    rc = check_run_cmd(exe, args, "report_dom", js, sizeof js, err,
                       sizeof err);
    CHECK(rc == 0, "gmss run with combine_sc = abs,rss,cqc,dsc (%d: %s)", rc,
          err);
    if (rc)
        return;
    static const char *const rules[4] = {"ABS", "RSS", "CQC", "DSC"};
    double Q[4][DOM_MAX_S];
    int S = -1;
    for (int k = 0; k < 4; k++) {
        int n = summary_qs(js, k, Q[k], DOM_MAX_S);
        CHECK(n > 0 && (S < 0 || n == S), "summary case %d: %d Q_s", k + 1,
              n);
        S = n;
    }
    /* the spacecraft's table: freq_hz (col 2), zeta (col 4) */
    double w[DOM_MAX_S], z[DOM_MAX_S];
    int ns = 0;
    snprintf(path, sizeof path, "%s/newsc_modes.csv", dir);
    FILE *t = fopen(path, "r");
    char line[1024];
    while (t && fgets(line, sizeof line, t) && ns < DOM_MAX_S) {
        int mode;
        double fhz, eig, zeta;
        if (sscanf(line, "%d,%lf,%lf,%lf", &mode, &fhz, &eig, &zeta) == 4) {
            w[ns] = 6.283185307179586477 * fhz;
            z[ns++] = zeta;
        }
    }
    if (t)
        fclose(t);
    CHECK(ns == S, "newsc_modes.csv: %d modes, summary %d", ns, S);
    /* the DSC duration the bound takes by default: the event record,
       (nt - 1) dt of event_qddot.csv */
    snprintf(path, sizeof path, "%s/event_qddot.csv", dir);
    t = fopen(path, "r");
    double t0 = NAN, t1 = NAN;
    static char big[1 << 14];
    while (t && fgets(big, sizeof big, t)) {
        char *end;
        double v = strtod(big, &end);
        if (end != big && *end == ',') {
            if (isnan(t0))
                t0 = v;
            t1 = v;
        }
    }
    if (t)
        fclose(t);
    double sd = t1 - t0;
    CHECK(sd > 0, "event record %.6g s", sd);
    /* the member forces per mode */
    gm_file pf;
    gm_err e;
    gm_err_clear(&e);
    snprintf(path, sizeof path, "%s/newsc_modes.pch", dir);
    rc = gm_punch_read(path, NULL, &pf, &e);
    CHECK(rc == 0 && pf.nset >= 1 && pf.set[0].nmode == S &&
              pf.set[0].nelemres >= 1,
          "newsc_modes.pch read (%s)", e.msg);
    if (rc || S <= 0 || ns != S || !(sd > 0) || pf.set[0].nmode != S) {
        if (!rc)
            gm_file_free(&pf);
        return;
    }
    const gm_elemres *er = &pf.set[0].elemres[0];
    /* the report's ranked member loads */
    snprintf(path, sizeof path, "%s/gmss_sample_top_member_loads.csv", dir);
    t = fopen(path, "r");
    CHECK(t != NULL, "%s", path);
    int nrow = 0, seen[4] = {0};
    while (t && fgets(line, sizeof line, t)) {
        char rule[8], et[16], comp[16];
        int eid, mode, pct;
        double bound, fhz;
        const char *sc = strstr(line, "/ SC ");
        if (!sc || sscanf(sc, "/ SC %7s", rule) != 1)
            continue;
        const char *q2 = strstr(line, "\",\"");
        if (!q2 || sscanf(q2 + 3, "%15s %d %15[^\"]\",\"%lf\",\"%d (%lf Hz), "
                          "%d %%", et, &eid, comp, &bound, &mode, &fhz,
                          &pct) != 7)
            continue;
        int k = 0;
        while (k < 4 && strcmp(rules[k], rule))
            k++;
        int it = -1, c = -1;
        for (int64_t i = 0; i < er->nitem; i++)
            if (er->eid[i] == eid)
                it = (int)i;
        for (int j = 0; j < er->ncomp; j++)
            if (strcmp(er->comp[j], comp) == 0)
                c = j;
        CHECK(k < 4 && it >= 0 && c >= 0, "row %s %d %s (rule %s) found in "
              "newsc_modes.pch", et, eid, comp, rule);
        if (k == 4 || it < 0 || c < 0)
            continue;
        double r[DOM_MAX_S], part[DOM_MAX_S], sum = 0;
        size_t nrw = (size_t)er->nitem * (size_t)er->ncomp;
        for (int s = 0; s < S; s++)
            r[s] = fabs(gm_elemres_at(er, (size_t)s * nrw +
                                              (size_t)it * er->ncomp + c)) *
                   Q[k][s];
        for (int s = 0; s < S; s++) {
            if (k == 0)
                part[s] = r[s];
            else if (k == 1)
                part[s] = r[s] * r[s];
            else {
                double row = 0;
                for (int p = 0; p < S; p++)
                    row += (p == s ? 1
                            : k == 2 ? ref_rho_cqc(w[s], z[s], w[p], z[p])
                                     : ref_rho_dsc(w[s], z[s], w[p], z[p],
                                                   sd)) * r[p];
                part[s] = r[s] * row;
            }
            sum += part[s];
        }
        int best = 0;
        for (int s = 1; s < S; s++)
            if (part[s] > part[best])
                best = s;
        double want = 100 * part[best] / sum;
        /* the CSV shows the share to 1 % ("%.0f"); the summary's Q_s
           carry 9 digits: 0.6 of a percent point covers the rounding */
        CHECK(mode == best + 1 && fabs(pct - want) <= 0.6,
              "%s %d %s, SC %s: dominant mode %d, %d %% in the report; "
              "mode %d, %.2f %% from the files", et, eid, comp, rule, mode,
              pct, best + 1, want);
        seen[k]++;
        nrow++;
    }
    if (t)
        fclose(t);
    CHECK(seen[2] > 0 && seen[3] > 0, "CQC rows %d, DSC rows %d checked "
          "(of %d)", seen[2], seen[3], nrow);
    gm_file_free(&pf);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "/tmp/gmss_test_report_XXXXXX");
    if (!mkdtemp(tmp)) {
        printf("Bail out! mkdtemp: %s\n", strerror(errno));
        return 1;
    }
    test_escape();
    test_full();
    test_issue19();
    test_dominance_share();
    const char *keep = getenv("GMSS_REPORT_OUT");
    if (keep && *keep) {
        gm_err e;
        int ok;
        build_full(keep, 1, &e, &ok);
        printf("# report kept at %s\n", keep);
    }
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd) != 0)
        printf("# could not remove %s\n", tmp);
    return check_done();
}
