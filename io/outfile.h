/* outfile.h — how every gmss writer creates and commits an output file
 * (issue #21: planted symlinks, signals, SIGKILL, stale temporaries).
 *
 * Private directory.  Nothing is ever written under a name beside the
 * output that someone else could have planted (a symlink at "out.pch.part"
 * once made gmss overwrite the link's target).  A writer first creates a
 * private directory in the output's folder, mkdir(2) mode 0700 under an
 * unpredictable name
 *
 *     DIR/.gmss-PID-XXXXXXXXXXXX        (PID decimal, 12 random hex digits)
 *
 * — mkdir fails on any existing name, link or not — holds an flock(2) on
 * the file "lock" inside it for as long as it works, and writes the output
 * inside it (O_CREAT|O_EXCL|O_NOFOLLOW).  Only the owner's user can enter
 * the directory, so no name inside it can be swapped for a link.  The
 * output is moved onto its final name by rename(2) (or link(2) when an
 * existing file must not be replaced), which replaces a name and never
 * follows a link; a symbolic link at the final name is refused up front.
 *
 * Interrupts.  Each library call that writes files runs with the calling
 * session's registry (gm_outreg) as this thread's current registry; every
 * private directory made during the call is registered there.
 * gm_outreg_interrupt (from another thread: the CLI's signal thread through
 * gmss_session_interrupt) removes every registered directory with its
 * contents and makes the call's later writes fail; a commit in progress
 * holds the registry's lock, so it finishes first: outputs appear whole or
 * not at all.
 *
 * Stale directories.  A process killed outright (SIGKILL, power loss)
 * leaves its private directory.  gm_out_tidy(DIR) — run before any output
 * is made in DIR — removes the ones whose owner is gone (nobody holds the
 * lock, which names this host; a directory without a lock file only when
 * the PID is not running and the directory is empty or older than
 * GM_OUT_LOCK_GRACE_S), and never a directory of a live process.  The
 * owner removes its lock file last.
 *
 * Output sets (gm_outset: all outputs of a `gmss run`, doc/job-file.md "All
 * outputs or none").  The outputs are written into PRIV/new/; the commit
 * keeps every file it replaces in PRIV/old/ (a hard link), writes the
 * journal PRIV/journal (atomically: written, flushed, renamed), then moves
 * the new files onto their names.  A failure before the journal exists
 * rolls back; a process killed after it is rolled forward by the next
 * gm_out_tidy of the folder (every new file is complete when the journal is
 * written), or rolled back when a name it needs was taken meanwhile.
 */
#ifndef GM_OUTFILE_H
#define GM_OUTFILE_H

#include <pthread.h>
#include <stddef.h>

#include "error.h"

/* A non-empty directory without its lock file is left alone for this long:
 * the owner makes the lock file microseconds after the directory, so one
 * this old without it was left by a process killed in between (this
 * covers a PID that means nothing here: another PID namespace). */
#define GM_OUT_LOCK_GRACE_S 60

/* Longest output path accepted (the temporaries add at most 64 bytes). */
#define GM_OUT_PATH_MAX 1024

/* ---- the registry of a session's private directories -------------------- */

typedef struct gm_outreg {
    pthread_mutex_t mu;
    int interrupted;
    size_t n, cap;
    char **dirs;
} gm_outreg;

void gm_outreg_init(gm_outreg *r);
void gm_outreg_destroy(gm_outreg *r);

/* Remove every registered directory (its files and subdirectories, links
 * never followed) and mark r interrupted: later private directories under r
 * are refused (GMSS_E_CANCELLED) until gm_outreg_reset.  Waits for a commit
 * in progress.  Thread-safe; not async-signal-safe. */
void gm_outreg_interrupt(gm_outreg *r);

/* Clear the interrupted mark (the start of the session's next call). */
void gm_outreg_reset(gm_outreg *r);

/* Make r this thread's current registry (NULL: none) and return the one it
 * replaces, for gm_outreg_leave. */
gm_outreg *gm_outreg_enter(gm_outreg *r);
void gm_outreg_leave(gm_outreg *previous);

/* ---- private directories -------------------------------------------------- */

typedef struct gm_privdir {
    char path[GM_OUT_PATH_MAX + 40];
    int lock_fd; /* flock held on path/lock; -1 none */
    gm_outreg *reg;
} gm_privdir;

/* Create dir/.gmss-PID-XXXXXXXXXXXX (0700) with its lock held, registered
 * with this thread's current registry.  Errors: GMSS_E_IO (naming dir and
 * strerror), GMSS_E_CANCELLED (the registry was interrupted),
 * GMSS_E_LIMIT (path too long). */
int gm_privdir_make(gm_privdir *d, const char *dir, gm_err *e);

/* Remove the directory with everything in it, unregister it. */
void gm_privdir_remove(gm_privdir *d);

/* ---- one output file ------------------------------------------------------- */

typedef struct gm_outfile {
    char path[GM_OUT_PATH_MAX];
    char tmp[GM_OUT_PATH_MAX + 120]; /* the file inside the private dir */
    int fd;     /* open descriptor of tmp, -1 once released/closed */
    int force;
    int active; /* the private directory exists */
    gm_privdir d;
} gm_outfile;

/* Start writing path: checks it (GMSS_E_IO "write PATH: is a directory",
 * "... is a symbolic link ...", "... file exists (pass force to replace
 * it)"), tidies its folder (gm_out_tidy), makes the private directory and
 * opens o->tmp inside it for writing (o->fd).  Errors: GMSS_E_ARG
 * (NULL/empty/over-long path), GMSS_E_IO, GMSS_E_CANCELLED. */
int gm_outfile_begin(gm_outfile *o, const char *path, int force, gm_err *e);

/* Close the descriptor (writers that reopen tmp by name, e.g. HDF5). */
void gm_outfile_release_fd(gm_outfile *o);

/* fsync the temporary and move it onto path (rename with force, link
 * without: a file that appeared meanwhile is not replaced), then remove
 * the private directory.  Errors: GMSS_E_IO (fsync, close or move failed;
 * path appeared and !force; path became a link or a directory),
 * GMSS_E_CANCELLED.  Everything is removed on failure. */
int gm_outfile_commit(gm_outfile *o, gm_err *e);

/* Give up: close and remove the temporary and its directory.  Safe to
 * call twice, and after a failed commit. */
void gm_outfile_abort(gm_outfile *o);

/* ---- checks and tidying ------------------------------------------------------- */

/* GMSS_OK when nothing is at path, or (force) a regular file; otherwise
 * GMSS_E_IO: "PATH is a symbolic link (to TARGET): gmss neither writes
 * through nor replaces a link; remove it or choose another name", "PATH is
 * a directory", "PATH is not a regular file", or without force "PATH
 * exists" + exists_hint. */
int gm_out_check_target(const char *path, int force, const char *exists_hint,
                        gm_err *e);

/* Finish the private directories in dir whose owner is gone: roll an
 * interrupted set commit forward (or back), remove everything else.  Each
 * directory dealt with is logged at notice level.  Returns the number of
 * directories removed; problems are logged, never fatal. */
int gm_out_tidy(const char *dir, const gm_log *log);

/* ---- output sets (all or nothing) --------------------------------------------- */

typedef struct gm_outset_item {
    char *final; /* DIR/leaf */
    char *leaf;
    unsigned long long dev, ino; /* of the new file */
    int backup;                  /* the old file is in old/ */
    int moved;                   /* ... moved there (no hard links) */
    int placed;                  /* the new file is on final */
} gm_outset_item;

typedef struct gm_outset {
    char dir[GM_OUT_PATH_MAX];
    int force;
    int have_dir;
    gm_privdir d;
    gm_outset_item *item;
    size_t n;
    /* tests only: called after each step of the commit (0: backups made,
       1: journal written, 1 + k: k files moved); NULL in production */
    void (*step_hook)(void *user, int step);
    void *step_user;
} gm_outset;

/* An empty set of outputs, all in folder dir. */
void gm_outset_init(gm_outset *s, const char *dir, int force);

/* Reserve the output final (dir/leaf): checks it as gm_out_check_target,
 * makes the private directory on first use, and copies to tmp the name the
 * writer writes (PRIV/new/leaf; the writer may replace it).  Errors:
 * GMSS_E_IO, GMSS_E_ARG (final twice, not in dir), GMSS_E_LIMIT,
 * GMSS_E_NOMEM, GMSS_E_CANCELLED. */
int gm_outset_reserve(gm_outset *s, const char *final, char *tmp, size_t cap,
                      gm_err *e);

/* Publish every reserved output (see the top of this file); log "wrote
 * FINAL" for each.  On failure nothing of the set is on a final name and
 * every replaced file is back. */
int gm_outset_commit(gm_outset *s, const gm_log *log, gm_err *e);

/* Remove the set's private directory and forget the set (after commit,
 * too). */
void gm_outset_discard(gm_outset *s);

#endif
