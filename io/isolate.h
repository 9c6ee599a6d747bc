/* isolate.h — run a piece of reading in a child process first, so that a
 * third-party library that crashes on a damaged input cannot take the host
 * process down with it.
 *
 * Why: Debian's HDF5 1.10.8 dereferences NULL inside H5Gget_info on a
 * damaged symbol-table B-tree (doc/bad-inputs.md, finding 7).  No checking
 * gmss can do before calling HDF5 prevents that, and a plugin loaded into
 * someone else's FEM tool must not crash it.  So the HDF5 reader first runs
 * the very same read in a fork()ed child; only when the child ends normally
 * does the parent repeat it for real.  The library is deterministic on the
 * same bytes, so a read the child survived is a read the parent survives.
 *
 * How a child's end is classified:
 *   - it returned: its status (0 or the reader's own error) comes back;
 *   - a fatal signal (SEGV, BUS, FPE, ILL, ABRT) with a frame of the named
 *     library (`lib`, a substring of the shared object's path such as
 *     "libhdf5") on its stack: GM_ISOLATE_LIBCRASH — the input made the
 *     library crash;
 *   - a fatal signal with no such frame (a bug in gmss itself):
 *     GM_ISOLATE_CRASH.  In a build for fuzzing
 *     (FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION) the signal is passed on to
 *     the handler the child inherited (the sanitizer's), so that the fuzzer
 *     still reports gmss's own crashes with a stack;
 *   - killed or ended otherwise (sanitizer report, time limit): GM_ISOLATE_CRASH
 *     or GM_ISOLATE_TIMEOUT;
 *   - an exit code is taken as the child's own (returned status, library
 *     crash) only when the child also reported that very code through a
 *     pipe just before its _exit: an exit code chosen by someone else (a
 *     sanitizer's, valgrind's --error-exitcode, an atexit handler), even
 *     one in the ranges gmss uses, is GM_ISOLATE_CRASH with .exit_code.
 *
 * Threads: only the calling thread exists in the child.  The caller must
 * make sure no other thread of the process is inside the library at the
 * time of the fork (h5msc holds a mutex around every HDF5 use for that); a
 * host thread of its own inside the same library could leave the child
 * blocked on the library's lock — the time limit then ends it.
 * A host that reaps children itself (SIGCHLD ignored) makes the outcome
 * unknown: GM_ISOLATE_UNKNOWN, and the caller decides; so does a child that
 * stops using CPU time (GM_ISOLATE_STALLED, below).
 */
#ifndef GM_ISOLATE_H
#define GM_ISOLATE_H

typedef enum gm_isolate_end {
    GM_ISOLATE_RETURNED = 0, /* fn returned; .status is its return value */
    GM_ISOLATE_LIBCRASH,     /* fatal signal .sig inside the named library */
    GM_ISOLATE_CRASH,        /* fatal signal .sig (or abnormal exit) elsewhere */
    GM_ISOLATE_TIMEOUT,      /* still running after the time limit: killed */
    GM_ISOLATE_UNKNOWN,      /* fork or wait failed; .sig holds errno */
    GM_ISOLATE_STALLED       /* used no CPU time for GM_ISOLATE_STALL_S
                                seconds (blocked, e.g. on a lock another
                                thread held at the fork): killed */
} gm_isolate_end;

typedef struct gm_isolate_result {
    gm_isolate_end end;
    int status; /* fn's return value, when end == GM_ISOLATE_RETURNED */
    int sig;    /* signal number (LIBCRASH, CRASH), errno (UNKNOWN) */
    int exit_code; /* raw exit status of an abnormal exit, else 0 */
} gm_isolate_result;

/* A child whose CPU time (/proc/PID/stat utime + stime, plus that of the
 * processes it started, /proc/PID/task/PID/children: a sanitizer's
 * symbolizer) has not moved for this many seconds is taken as blocked.  fork() copies only the calling
 * thread: a lock another thread held at that instant (an allocator that
 * has no fork handlers, such as GCC 12's AddressSanitizer allocator, or a
 * library of the host's) stays locked in the child for ever. */
#define GM_ISOLATE_STALL_S 2.0

/* Run fn(ctx) in a child process and wait for it (at most timeout_s
 * seconds, 0: no limit).  fn's return value must be a gmss status
 * (0 or a negative gmss_status).  lib: substring of the path of the shared
 * object whose crashes are the input's fault (NULL: none).  Returns how the
 * child ended; never fails in the caller's process. */
gm_isolate_result gm_isolate_run(int (*fn)(void *ctx), void *ctx,
                                 const char *lib, unsigned timeout_s);

/* Text for an end ("crashed with signal 11 (Segmentation fault) inside
 * libhdf5"), into buf of n bytes; returns buf. */
const char *gm_isolate_describe(const gm_isolate_result *r, const char *lib,
                                char *buf, unsigned n);

#endif
