/* csv_write.h — write a gm_table as CSV, and the atomic text-file output the
 * project's text writers (CSV, punch, sample) share.
 *
 * CSV written (the layout io/csv.c reads):
 *   - optional comment lines, each "# " + text;
 *   - one header line: the column names separated by ',';
 *   - one line per row: every value with "%.17g" (round-trips a double
 *     exactly), separated by ',', in the C numeric locale whatever the
 *     process locale is.
 * Non-finite values are refused (the reader rejects them too).
 *
 * Atomic output: a file is written in a private directory beside path
 * (gm_outfile, io/outfile.h) and moved onto path only when complete and
 * flushed, so a reader never sees half a file and a link planted beside
 * the output is never followed; on any error the partial file is removed
 * and path is left untouched.
 */
#ifndef GM_CSV_WRITE_H
#define GM_CSV_WRITE_H

#include <locale.h>
#include <stdio.h>

#include "modeset.h"
#include "outfile.h"

/* An output file being written.  Fields are private to the writer. */
typedef struct gm_textout {
    FILE *fp;
    gm_outfile of;
    locale_t c_loc;
    locale_t old_loc;
} gm_textout;

/* Open the temporary of path for writing (an existing regular file at
 * path is replaced on commit; a link or directory there is refused) and
 * switch this thread's numeric locale to "C".  Errors: GMSS_E_ARG (NULL or
 * over-long path), GMSS_E_IO (cannot create: the message names the file
 * and strerror; a link or directory at path), GMSS_E_NOMEM,
 * GMSS_E_CANCELLED. */
int gm_textout_open(gm_textout *w, const char *path, gm_err *e);

/* Check the stream, flush and close it and move it onto path; restores
 * the locale.  Errors: GMSS_E_IO (write, close or move failed: the
 * temporary is removed), GMSS_E_CANCELLED.  Must be called exactly once after a successful open, unless
 * gm_textout_abort is. */
int gm_textout_commit(gm_textout *w, gm_err *e);

/* Give up: close and remove the temporary, restore the locale. */
void gm_textout_abort(gm_textout *w);

/* Write table t to path (atomically).  comment may be NULL; otherwise it is
 * written as comment lines, one per '\n'-separated line.
 * Errors: GMSS_E_ARG (NULL table, no columns, an empty or comma/newline-
 * containing column name, a non-finite value — naming row and column),
 * GMSS_E_IO, GMSS_E_NOMEM. */
int csv_write_table(const gm_table *t, const char *path, const char *comment,
                    gm_err *e);

#endif
