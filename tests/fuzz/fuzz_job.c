/* fuzz_job.c — libFuzzer harness for the job-file reader (io/job.c).
 *
 * Each input is the text of one job file, parsed by job_parse_string with
 * its base directory set to a scratch directory (made once, in /dev/shm or
 * /tmp) that holds empty files under the input names samples/sample.ini
 * uses, so a mutated sample gets past the input-file checks and reaches
 * the option checks.  When a job parses, its effective-settings text
 * (job_print_effective, documented to be a valid job file for the same
 * run) must parse again: a failure there is reported as a crash.  The
 * same text is also read from a memfd through job_load, the path entry.
 * Everything is freed; LeakSanitizer checks it.
 */
#include "fuzz_input.h"

#include <string.h>
#include <sys/stat.h>

#include "job.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

static char base[64];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    static const char *names[] = {
        "composite_modes.pch", "composite_modes.csv", "dummy_modes.csv",
        "dummy_rigid_mass.csv", "newsc_modes.pch", "newsc_modes.csv",
        "newsc_rigid_mass.csv", "event_qddot.csv", "event_q.csv",
        "event_qdot.csv", "m0.csv", "k.op4", "m.op4", "modes.op2",
        "modes.h5", "damping.csv", "kbb_dummy.csv", "kbb_sc.csv",
    };
    snprintf(base, sizeof base, "/dev/shm/gmss_fuzz_job_XXXXXX");
    if (!mkdtemp(base)) {
        snprintf(base, sizeof base, "/tmp/gmss_fuzz_job_XXXXXX");
        if (!mkdtemp(base)) {
            perror("mkdtemp");
            abort();
        }
    }
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        char p[128];
        snprintf(p, sizeof p, "%s/%s", base, names[i]);
        FILE *f = fopen(p, "w");
        if (f)
            fclose(f);
    }
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > JOB_MAX_BYTES + 16)
        return 0;
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';

    gm_job j;
    gm_err e;
    gm_err_clear(&e);
    int rc = job_parse_string(text, "fuzz.ini", base, &j, &e);
    if (rc != GMSS_OK && e.msg[0] == '\0')
        abort(); /* a refusal must say why */
    if (rc == GMSS_OK) {
        size_t need = job_print_effective(&j, NULL, 0);
        char *eff = malloc(need + 1);
        if (eff) {
            job_print_effective(&j, eff, need + 1);
            gm_job k;
            gm_err e2;
            gm_err_clear(&e2);
            int rc2 = job_parse_string(eff, "effective.ini", base, &k, &e2);
            if (rc2 != GMSS_OK) {
                fprintf(stderr, "effective settings do not parse: %s\n%s\n",
                        e2.msg, eff);
                abort();
            }
            job_free(&k);
            free(eff);
        }
    }
    job_free(&j);

    /* the path entry: the same bytes from a memfd (relative input paths
     * then resolve against /proc/self/fd, so most jobs stop at the inputs;
     * this exercises the file reading and size checks) */
    char path[64];
    int fd = fuzz_input_open(data, size, path, sizeof path);
    gm_err_clear(&e);
    rc = job_load(path, &j, &e);
    if (rc != GMSS_OK && e.msg[0] == '\0')
        abort();
    job_free(&j);
    close(fd);
    free(text);
    return 0;
}
