/* stages.h — private to plugin/gmss.c and plugin/stages.c: what the stage
 * entry points (gmss.h "the analysis as stages", issue 18) need from the
 * ABI layer: the thread's last error and a session's log and threads.
 * Nothing here is exported (hidden visibility; the stg_ prefix is not
 * matched by gmss.map's gmss_*). */
#ifndef GMSS_STAGES_H
#define GMSS_STAGES_H

#include "gmss.h"
#include "error.h"

/* Record e (its status, GMSS_E_INTERNAL when none) as the thread's last
 * error and return its status. */
gmss_status stg_fail_err(const gm_err *e);
/* The same for a status and a message. */
gmss_status stg_fail(gmss_status st, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* The session's log (level-filtered as for every call); NULL session: a
 * log that drops everything. */
gm_log stg_session_log(gmss_session *s);
/* GMSS_PARAM_THREADS of the session (0 all cores), -1 for NULL. */
int stg_session_threads(const gmss_session *s);

#endif
