/* report.h — a self-contained HTML report: one file, inline CSS and inline
 * SVG plots, no JavaScript, no fonts, images or anything else fetched from
 * a network.  Generic: it knows tables, text, line plots and heat maps, not
 * what the method computes (the callers decide what to show).
 *
 * Use:
 *   gm_report *r;
 *   report_open("out/run.html", "Run title", force, &r, &e);
 *   report_section(r, "Recovered LV modes", &e);
 *   report_paragraph(r, "…", &e);  report_table(r, …);  report_lineplot(r, …);
 *   report_close(r, &e);           (or report_discard(r) to give up)
 *
 * The page: the title, a contents list of the sections, a count of the
 * warnings with links to them, then the elements in the order added.  All
 * text given is HTML-escaped (& < > " ') and invalid UTF-8 bytes become
 * U+FFFD, so any string is safe to pass.  Numbers in plots are written in
 * the C locale whatever the process locale is.  This module adds no date
 * or host name of its own (the same calls give the same page); a caller's
 * provenance text (plugin/run.c: run date, host) is its own.
 *
 * Errors: every function returns GMSS_OK or a negative status and fills e.
 * A call that fails on its arguments (GMSS_E_ARG) adds nothing and leaves
 * the report usable; after GMSS_E_NOMEM every later call fails with
 * GMSS_E_STATE and report_close writes nothing.  A handle is used by one
 * thread at a time; separate handles are independent.
 */
#ifndef GM_REPORT_H
#define GM_REPORT_H

#include <stddef.h>

#include "error.h"

typedef struct gm_report gm_report;

/* Largest heat map drawn cell by cell; bigger matrices are drawn as the
 * maximum over blocks of cells so the page stays a few MB at most (the
 * plot says so). */
#define REPORT_HEATMAP_MAX_ROWS 120
#define REPORT_HEATMAP_MAX_COLS 160
/* Markers get a text label beside them only up to this many (all of them
 * keep a hover tooltip). */
#define REPORT_MAX_LABELLED_MARKERS 12

/* Start a report that will be written to path.  title becomes the page's
 * <title> and heading.  A temporary file "<path>.tmp-XXXXXX" is created in
 * the same directory now (so an unwritable directory fails here, not after
 * the work) and renamed onto path by report_close.  force = 0: an existing
 * path is an error (now, and again at close if one appeared meanwhile);
 * force = 1: it is replaced.
 * Errors: GMSS_E_ARG (NULL arguments), GMSS_E_IO (path exists without
 * force, directory missing or not writable: the message names the path and
 * strerror), GMSS_E_NOMEM.  On success *out owns the handle (free it with
 * report_close or report_discard); on failure *out is NULL. */
int report_open(const char *path, const char *title, int force,
                gm_report **out, gm_err *e);

/* Start a new section (closing the previous one) with heading as <h2>; it
 * is listed in the contents at the top. */
int report_section(gm_report *r, const char *heading, gm_err *e);

/* A paragraph of text; a blank line ("\n\n") starts a new paragraph. */
int report_paragraph(gm_report *r, const char *text, gm_err *e);

/* A highlighted warning box; counted and linked at the top of the page. */
int report_warning(gm_report *r, const char *text, gm_err *e);

/* A table of strings: header[ncol] (NULL = no header row), cells[nrow*ncol]
 * row-major (a NULL cell is empty).  caption may be NULL.  Cells are shown
 * exactly as given; a cell that reads as a number is right-aligned.
 * Errors: GMSS_E_ARG (ncol == 0, cells NULL with nrow > 0). */
int report_table(gm_report *r, const char *caption, size_t ncol,
                 const char *const header[], size_t nrow,
                 const char *const cells[], gm_err *e);

/* Cell formatter for report_table_fn: write the text of (row, col) into
 * buf (cap bytes, NUL-terminated; truncated text is shown truncated);
 * return 0, REPORT_CELL_BAD to show the cell flagged (red: e.g. a bound /
 * exact ratio below 1, a value that is not a bound), or any other nonzero
 * to abort the table (report_table_fn then fails with GMSS_E_ARG and adds
 * nothing). */
#define REPORT_CELL_BAD 2
typedef int (*report_cell_fn)(void *user, size_t row, size_t col, char *buf,
                              size_t cap);

/* A table whose cells come from fn (called once per cell, in row order,
 * with a 256-byte buffer). */
int report_table_fn(gm_report *r, const char *caption, size_t ncol,
                    const char *const header[], size_t nrow,
                    report_cell_fn fn, void *user, gm_err *e);

/* One curve: n points (x[k], y[k]).  Points that are not finite, or not
 * positive on a log axis, are left out and break the line there. */
typedef struct report_series {
    const char *name;      /* legend text (NULL = "series k") */
    size_t n;
    const double *x, *y;
} report_series;

/* A marked point (e.g. the SRS peak used for v0), drawn as a ring with a
 * hover tooltip "label (x, y)". */
typedef struct report_marker {
    double x, y;
    const char *label;     /* may be NULL */
} report_marker;

typedef struct report_plot {
    const char *title;     /* above the plot; may be NULL */
    const char *xlabel, *ylabel;   /* may be NULL */
    int log_x, log_y;      /* nonzero: logarithmic axis */
    size_t nseries;
    const report_series *series;
    size_t nmarkers;
    const report_marker *markers;  /* may be NULL when nmarkers == 0 */
    const char *markers_name;      /* legend text (NULL = "marked points") */
} report_plot;

/* A line plot as inline SVG: frame, grid, ticks at nice numbers (1, 2, 5
 * x 10^k on linear axes; decades, with 2..9 minor ticks when few, on log
 * axes), axis labels, a legend (up to 10 distinct colours, then dashed
 * variants).  Axis ranges cover every shown point and marker.  A plot with
 * no point to show says so.  Errors: GMSS_E_ARG (NULL plot, a series with
 * n > 0 and NULL x or y, markers NULL with nmarkers > 0). */
int report_lineplot(gm_report *r, const report_plot *p, gm_err *e);

/* A heat map of values[nrow*ncol] (row-major), e.g. Q_sl with spacecraft
 * modes as rows and LV modes as columns: one cell per value coloured on a
 * perceptual scale (linear, or logarithmic when log_scale is nonzero), a
 * colour bar with ticks, row and column labels (thinned so they do not
 * overlap; NULL label arrays number rows and columns from 1), axis titles
 * row_title / col_title (may be NULL), a tooltip per cell.  Values that
 * are not finite, or <= 0 on a log scale, are grey.  Matrices larger than
 * REPORT_HEATMAP_MAX_ROWS x REPORT_HEATMAP_MAX_COLS are drawn as block
 * maxima.  Errors: GMSS_E_ARG (nrow or ncol 0, values NULL). */
int report_heatmap(gm_report *r, const char *title, size_t nrow, size_t ncol,
                   const char *const row_labels[],
                   const char *const col_labels[], const double *values,
                   int log_scale, const char *row_title,
                   const char *col_title, gm_err *e);

/* The same as report_heatmap, with the colour range of a log scale
 * clipped to clip_decades below the largest value (0 = not clipped): the
 * cells below take the lowest colour and the caption counts them and
 * gives the smallest value.  Every cell (up to REPORT_HEATMAP_MAX_ROWS x
 * _COLS drawn) has its labels and value as a hover tooltip. */
int report_heatmap_clip(gm_report *r, const char *title, size_t nrow,
                        size_t ncol, const char *const row_labels[],
                        const char *const col_labels[], const double *values,
                        int log_scale, double clip_decades,
                        const char *row_title, const char *col_title,
                        gm_err *e);

/* A paragraph "lead link1 link2 ...": n links, text[k] shown, href[k] the
 * target (relative paths for files beside the report), both escaped.
 * Errors: GMSS_E_ARG (NULL arrays with n > 0, a NULL entry). */
int report_links(gm_report *r, const char *lead, size_t n,
                 const char *const text[], const char *const href[],
                 gm_err *e);

/* Table cells flagged REPORT_CELL_BAD so far (0 for NULL). */
size_t report_nbad(const gm_report *r);

/* SHA-256 of the file at path as 64 lower-case hex digits into hex[65],
 * and its size in bytes (GnuTLS nettle's sha256, streamed in 64 KiB
 * reads).  Errors: GMSS_E_ARG (NULL), GMSS_E_IO (open / read failed:
 * the message names the path and strerror). */
int report_sha256_file(const char *path, char hex[65], long long *size,
                       gm_err *e);

/* Finish: close the last section, write the page into the temporary file,
 * then rename it onto the path (force) or link it there (no force: fails
 * if the path appeared meanwhile), and free the handle (always, also on
 * failure; r may be NULL).  Errors: GMSS_E_IO (write, rename or link
 * failed; the temporary file is removed and an existing report is left as
 * it was), GMSS_E_STATE (an earlier call ran out of memory). */
int report_close(gm_report *r, gm_err *e);

/* Give up: remove the temporary file, free the handle (NULL is fine). */
void report_discard(gm_report *r);

/* The HTML-escaped form of the NUL-terminated text, as the report writes
 * it, into buf (for callers and tests).  Like snprintf: writes at most cap
 * bytes including the NUL (buf may be NULL when cap is 0) and returns the
 * full escaped length. */
size_t report_escape(const char *text, char *buf, size_t cap);

#endif
