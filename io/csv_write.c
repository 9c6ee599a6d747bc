/* csv_write.c — CSV writer and atomic text output; see csv_write.h. */
#include "csv_write.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

int gm_textout_open(gm_textout *w, const char *path, gm_err *e)
{
    memset(w, 0, sizeof *w);
    w->of.fd = -1;
    if (!path || !*path)
        return gm_err_set(e, GMSS_E_ARG, "write: empty path");
    if (strlen(path) >= sizeof w->of.path)
        return gm_err_set(e, GMSS_E_ARG, "write: path too long (%zu "
                          "characters)", strlen(path));
    w->c_loc = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    if (w->c_loc == (locale_t)0)
        return gm_err_set(e, GMSS_E_NOMEM, "write %s: cannot create the C "
                          "locale", path);
    /* text outputs replace an existing file: their callers check first */
    int rc = gm_outfile_begin(&w->of, path, 1, e);
    if (!rc) {
        w->fp = fdopen(w->of.fd, "w");
        if (!w->fp) {
            int err = errno;
            gm_outfile_abort(&w->of);
            rc = gm_err_set(e, GMSS_E_IO, "write %s: cannot create %s: %s",
                            path, w->of.tmp, strerror(err));
        } else
            w->of.fd = -1; /* the stream owns it now */
    }
    if (rc) {
        freelocale(w->c_loc);
        w->c_loc = (locale_t)0;
        return rc;
    }
    w->old_loc = uselocale(w->c_loc);
    return GMSS_OK;
}

static void textout_restore(gm_textout *w)
{
    if (w->c_loc != (locale_t)0) {
        uselocale(w->old_loc);
        freelocale(w->c_loc);
        w->c_loc = (locale_t)0;
    }
}

void gm_textout_abort(gm_textout *w)
{
    if (w->fp) {
        fclose(w->fp);
        w->fp = NULL;
    }
    gm_outfile_abort(&w->of);
    textout_restore(w);
}

int gm_textout_commit(gm_textout *w, gm_err *e)
{
    int bad = ferror(w->fp) != 0 || fflush(w->fp) != 0;
    int err = errno;
    if (!bad && fsync(fileno(w->fp)) != 0 && errno != EINVAL &&
        errno != EROFS) {
        bad = 1;
        err = errno;
    }
    if (fclose(w->fp) != 0 && !bad) {
        bad = 1;
        err = errno;
    }
    w->fp = NULL;
    textout_restore(w);
    if (bad) {
        gm_outfile_abort(&w->of);
        return gm_err_set(e, GMSS_E_IO, "write %s failed: %s", w->of.path,
                          strerror(err));
    }
    return gm_outfile_commit(&w->of, e);
}

int csv_write_table(const gm_table *t, const char *path, const char *comment,
                    gm_err *e)
{
    if (!t || t->ncol < 1 || t->nrow < 0 || !t->colname ||
        (t->nrow > 0 && !t->data))
        return gm_err_set(e, GMSS_E_ARG, "csv write %s: no table or no "
                          "columns", path ? path : "(null)");
    for (int32_t c = 0; c < t->ncol; c++) {
        const char *n = t->colname[c];
        size_t len = strnlen(n, GM_NAME_MAX);
        if (len == 0 || len == GM_NAME_MAX || strpbrk(n, ",\n\r\""))
            return gm_err_set(e, GMSS_E_ARG, "csv write %s: column %d name "
                              "is empty, unterminated or contains ',', '\"' "
                              "or a newline", path, (int)c + 1);
    }
    size_t nv = (size_t)t->nrow * (size_t)t->ncol;
    for (size_t k = 0; k < nv; k++)
        if (!isfinite(t->data[k]))
            return gm_err_set(e, GMSS_E_ARG, "csv write %s: row %zu column "
                              "%s is not finite", path, k / t->ncol + 1,
                              t->colname[k % t->ncol]);
    gm_textout w;
    int rc = gm_textout_open(&w, path, e);
    if (rc)
        return rc;
    FILE *fp = w.fp;
    if (comment) {
        const char *p = comment;
        while (*p) {
            const char *nl = strchr(p, '\n');
            size_t len = nl ? (size_t)(nl - p) : strlen(p);
            fprintf(fp, "# %.*s\n", (int)len, p);
            p += len + (nl ? 1 : 0);
        }
    }
    for (int32_t c = 0; c < t->ncol; c++)
        fprintf(fp, "%s%s", c ? "," : "", t->colname[c]);
    fputc('\n', fp);
    for (int32_t r = 0; r < t->nrow; r++) {
        const double *row = t->data + (size_t)r * t->ncol;
        for (int32_t c = 0; c < t->ncol; c++)
            fprintf(fp, c ? ",%.17g" : "%.17g", row[c]);
        fputc('\n', fp);
    }
    return gm_textout_commit(&w, e);
}
