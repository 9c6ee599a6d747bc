/* test_job.c — the job file (io/job): the sample job, defaults, relative
 * paths, the effective-settings print (and that it reads back as the same
 * job), and one error case per rule, each checked for its status, the line
 * number (found here by searching the text for the offending line, not
 * taken from the parser) and the key named in the message. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "check.h"
#include "job.h"

#include <errno.h>
#include <limits.h>
#include <stdint.h>
#include <sys/stat.h>
#include <unistd.h>

/* marks a case that must be accepted */
#define GMSS_E_OK_MARK 1

static char tmp[256];

static void touch(const char *dir, const char *name)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    if (f) {
        fputs("x\n", f);
        fclose(f);
    }
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    static char buf[65536];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    return buf;
}

/* 1-based line of the first occurrence of needle in text (0: absent). */
static int line_of(const char *text, const char *needle)
{
    const char *p = strstr(text, needle);
    if (!p)
        return 0;
    int line = 1;
    for (const char *q = text; q < p; q++)
        line += *q == '\n';
    return line;
}

/* ---- the sample job ------------------------------------------------------ */

static const char *const sample_files[] = {
    "composite_modes.pch", "composite_modes.csv", "dummy_modes.csv",
    "dummy_rigid_mass.csv", "newsc_modes.pch", "newsc_modes.csv",
    "newsc_rigid_mass.csv", "newsc_ltm.pch", "event_qddot.csv",
    "event_q.csv", "event_qdot.csv", NULL
};

static int same_str(const char *a, const char *b)
{
    return (!a && !b) || (a && b && strcmp(a, b) == 0);
}

/* Field-by-field equality of two jobs (settings, not line numbers). */
static int same_job(const gm_job *a, const gm_job *b)
{
    int ok = same_str(a->title, b->title) &&
        same_str(a->composite_modes, b->composite_modes) &&
        a->composite_subcase == b->composite_subcase &&
        same_str(a->composite_table, b->composite_table) &&
        a->composite_damping == b->composite_damping &&
        a->interface_grid == b->interface_grid &&
        a->interface_components == b->interface_components &&
        a->n_interface == b->n_interface &&
        same_str(a->dummy_modes, b->dummy_modes) &&
        same_str(a->dummy_rigid_mass, b->dummy_rigid_mass) &&
        same_str(a->spacecraft_modes, b->spacecraft_modes) &&
        a->spacecraft_subcase == b->spacecraft_subcase &&
        same_str(a->spacecraft_table, b->spacecraft_table) &&
        same_str(a->spacecraft_rigid_mass, b->spacecraft_rigid_mass) &&
        same_str(a->spacecraft_damping_table, b->spacecraft_damping_table) &&
        a->dummy_damping == b->dummy_damping &&
        a->spacecraft_damping == b->spacecraft_damping &&
        same_str(a->spacecraft_k, b->spacecraft_k) &&
        same_str(a->spacecraft_m, b->spacecraft_m) &&
        same_str(a->spacecraft_ltm, b->spacecraft_ltm) &&
        !memcmp(a->ltm_subcases, b->ltm_subcases, sizeof a->ltm_subcases) &&
        a->ltm_accel == b->ltm_accel &&
        a->n_events == b->n_events && a->m0 == b->m0 &&
        same_str(a->m0_path, b->m0_path) &&
        a->recovered_damping == b->recovered_damping &&
        a->lv_damping == b->lv_damping &&
        same_str(a->lv_damping_table, b->lv_damping_table) &&
        a->route == b->route &&
        a->rigid_threshold_hz == b->rigid_threshold_hz &&
        a->srs_damping_spacecraft == b->srs_damping_spacecraft &&
        a->srs_damping == b->srs_damping && a->srs_points == b->srs_points &&
        a->srs_pad_periods == b->srs_pad_periods && a->forms == b->forms &&
        a->v0 == b->v0 && a->tuning == b->tuning &&
        a->alpha_min == b->alpha_min && a->alpha_max == b->alpha_max &&
        a->alpha_step == b->alpha_step &&
        a->local_tolerance == b->local_tolerance &&
        a->combine_lv == b->combine_lv && a->combine_sc == b->combine_sc &&
        a->weight == b->weight &&
        same_str(a->weights_table, b->weights_table) &&
        a->weight_sc == b->weight_sc &&
        same_str(a->weights_sc_table, b->weights_sc_table) &&
        a->truncation == b->truncation && a->threads == b->threads &&
        same_str(a->out_dir, b->out_dir) &&
        same_str(a->basename, b->basename) && a->op2 == b->op2 &&
        a->punch == b->punch && a->hdf5 == b->hdf5 && a->html == b->html &&
        a->force == b->force;
    for (size_t i = 0; ok && i < a->n_events; i++)
        ok = strcmp(a->events[i].name, b->events[i].name) == 0 &&
             same_str(a->events[i].qddot, b->events[i].qddot) &&
             same_str(a->events[i].q, b->events[i].q) &&
             same_str(a->events[i].qdot, b->events[i].qdot) &&
             a->events[i].initial_state == b->events[i].initial_state &&
             same_str(a->events[i].initial_state_path,
                      b->events[i].initial_state_path);
    return ok;
}

static void test_sample(void)
{
    const char *src = getenv("GMSS_SOURCE_ROOT");
    char p[512], dir[512], want[600];
    snprintf(p, sizeof p, "%s/samples/sample.ini", src ? src : "..");
    char *text = read_text(p);
    CHECK(text != NULL, "samples/sample.ini readable (%s)", p);
    if (!text)
        return;
    snprintf(dir, sizeof dir, "%s/sample", tmp);
    mkdir(dir, 0755);
    for (int i = 0; sample_files[i]; i++)
        touch(dir, sample_files[i]);

    gm_job j;
    gm_err e;
    int rc = job_parse_string(text, "sample.ini", dir, &j, &e);
    CHECK(rc == GMSS_OK, "sample.ini parses: %s", rc ? e.msg : "ok");
    if (rc)
        return;
    snprintf(want, sizeof want, "%s/composite_modes.pch", dir);
    CHECK(strcmp(j.composite_modes, want) == 0,
          "composite_modes resolved against the base dir: %s",
          j.composite_modes);
    CHECK(j.interface_grid == 116, "interface_grid 116");
    CHECK(j.interface_components == 0x3f && j.n_interface == 6,
          "interface_components 123456");
    CHECK(j.n_events == 1 && strcmp(j.events[0].name, "thrust") == 0,
          "one event named thrust");
    snprintf(want, sizeof want, "%s/event_qdot.csv", dir);
    CHECK(j.n_events == 1 && strcmp(j.events[0].qdot, want) == 0,
          "event qdot path");
    /* issue 16 (session 11): the sample names no form or rule, so it runs
       the recommended analysis of doc/job-file.md: paper, QS+RSS over LV
       modes (session 12), RSS over spacecraft modes, the massive-mode and response
       floors on, the base-drive floor off */
    CHECK(j.forms == JOB_FORM_PAPER && j.line[JOB_K_FORM] == 0,
          "form defaults to paper");
    CHECK(j.combine_lv == JOB_COMBINE_QS_RSS &&
              j.combine_sc == JOB_COMBINE_RSS &&
              j.line[JOB_K_COMBINE_LV] == 0 && j.line[JOB_K_COMBINE_SC] == 0,
          "combine_lv = qs+rss, combine_sc = rss by default");
    CHECK(j.base_floor == 0 && j.massive_floor == 1 && j.response_floor == 1,
          "floors: base off, massive and response on by default");
    {
        /* the seed's rules stay available: samples/sample_seed.ini */
        char sp[512];
        snprintf(sp, sizeof sp, "%s/samples/sample_seed.ini",
                 src ? src : "..");
        char *st = read_text(sp); /* read_text's buffer is the sample's:
                                     keep a copy of it */
        st = st ? strdup(st) : NULL;
        read_text(p);
        gm_job js;
        gm_err es;
        int rs = st ? job_parse_string(st, "sample_seed.ini", dir, &js, &es)
                    : -1;
        CHECK(rs == GMSS_OK &&
                  js.forms == (JOB_FORM_PAPER | JOB_FORM_SRS_COUPLED) &&
                  js.combine_lv == (JOB_COMBINE_RSS | JOB_COMBINE_QS_RSS) &&
                  js.combine_sc == JOB_COMBINE_RSS && js.base_floor == 1 &&
                  js.massive_floor == 1 && js.response_floor == 0,
              "sample_seed.ini: paper,srs-coupled x rss,qs+rss x rss, the "
              "session-10 floors (%s)", rs ? (st ? es.msg : sp) : "ok");
        if (rs == GMSS_OK)
            job_free(&js);
        free(st);
    }
    CHECK(j.lv_damping == 0.01 && !j.lv_damping_table, "lv_damping 0.01");
    CHECK(j.m0 == JOB_M0_DUMMY && j.route == JOB_ROUTE_FORCING &&
          j.srs_damping_spacecraft && j.srs_points == 50,
          "recovery / srs settings");
    CHECK(j.rigid_threshold_hz == 0.01 &&
          j.line[JOB_K_RIGID_THRESHOLD_HZ] == 0,
          "rigid_threshold_hz defaults to 0.01 Hz");
    CHECK(j.srs_pad_periods == 1 && j.truncation == 1 && j.threads == 0,
          "pad_periods, truncation, threads defaults");
    CHECK(j.line[JOB_K_INTERFACE_GRID] == line_of(text, "interface_grid"),
          "line of interface_grid recorded (%d)",
          j.line[JOB_K_INTERFACE_GRID]);
    CHECK(strcmp(j.basename, "gmss_sample") == 0 && j.force == 1,
          "outputs basename/force");
    snprintf(want, sizeof want, "%s/newsc_ltm.pch", dir);
    CHECK(j.spacecraft_ltm && strcmp(j.spacecraft_ltm, want) == 0 &&
              j.ltm_accel == 1 && j.n_ltm_subcases == 0,
          "spacecraft_ltm resolved, spacecraft_ltm_accel defaults to 1");
    {
        int ok = 1;
        for (int a = 0; a < 6; a++)
            ok &= j.ltm_subcases[a] == a + 1;
        CHECK(ok, "spacecraft_ltm_subcases default: subcase c for "
              "component c (1..6)");
    }

    /* effective settings */
    size_t need = job_print_effective(&j, NULL, 0);
    char *eff = malloc(need + 1);
    size_t got = job_print_effective(&j, eff, need + 1);
    CHECK(need > 0 && got == need && strlen(eff) == need,
          "print size contract (need %zu, got %zu)", need, got);
    CHECK(strstr(eff, "\nrigid_threshold_hz = 0.01 ; (default)\n") != NULL,
          "default threshold marked (default)");
    CHECK(strstr(eff, "\ninterface_grid = 116\n") != NULL,
          "a set key is not marked default");
    CHECK(strstr(eff, "\npad_periods = 1 ; (default)\n") != NULL,
          "pad_periods marked (default)");
    CHECK(strstr(eff, "; alpha_min = 0.9 (default; not used: tuning = none)")
              != NULL, "alpha_min shown as not used");
    CHECK(strstr(eff, "; spacecraft_k = (none) (default)") != NULL,
          "absent optional input shown");
    CHECK(strstr(eff, "\nform = paper ; (default)\n") != NULL &&
              strstr(eff, "\ncombine_sc = rss ; (default)\n") != NULL &&
              strstr(eff, "\nresponse_floor = on ; (default)\n") != NULL,
          "the recommended analysis printed as defaults");
    CHECK(strstr(eff, "\n[event thrust]\nqddot = ") != NULL,
          "event section printed");
    char small[16];
    size_t n2 = job_print_effective(&j, small, sizeof small);
    CHECK(n2 == need && strlen(small) == sizeof small - 1,
          "truncated print is NUL terminated");

    /* the print reads back as the same job */
    gm_job k;
    rc = job_parse_string(eff, "effective.ini", "/", &k, &e);
    CHECK(rc == GMSS_OK, "effective settings parse back: %s",
          rc ? e.msg : "ok");
    if (rc == GMSS_OK) {
        CHECK(same_job(&j, &k), "round trip gives the same settings");
        job_free(&k);
    }
    free(eff);
    job_free(&j);
    CHECK(j.composite_modes == NULL && j.events == NULL, "job_free zeroes");
}

/* ---- a minimal job from a file, relative paths, defaults ----------------- */

static void test_load_file(void)
{
    char dir[512], sub[600], path[700], want[800];
    snprintf(dir, sizeof dir, "%s/data", tmp);
    snprintf(sub, sizeof sub, "%s/jobs", tmp);
    mkdir(dir, 0755);
    mkdir(sub, 0755);
    const char *files[] = {"c.op2", "d.csv", "dm.csv", "s.h5", "st.csv",
                           "sm.csv", "qdd.csv", NULL};
    for (int i = 0; files[i]; i++)
        touch(dir, files[i]);
    snprintf(path, sizeof path, "%s/my run.ini", sub);
    write_file(path,
               "\xEF\xBB\xBF; BOM, CRLF, comments\r\n"
               "[inputs]\r\n"
               "composite_modes = ../data/c.op2 ; inline comment\r\n"
               "composite_damping = 0.02\r\n"
               "interface_grid = 7\r\n"
               "interface_components = 312\r\n"
               "dummy_modes = ../data/d.csv\r\n"
               "   # indented comment is fine\r\n"
               "dummy_rigid_mass = ../data/dm.csv\r\n"
               "spacecraft_modes = ../data/s.h5\r\n"
               "spacecraft_table = ../data/st.csv\r\n"
               "spacecraft_rigid_mass = ../data/sm.csv\r\n"
               "\r\n"
               "[event a]\r\n"
               "qddot = ../data/qdd.csv\r\n"
               "[event b-2]\r\n"
               "qddot = ../data/qdd.csv\r\n"
               "[recovery]\r\n"
               "recovered_damping = energy\r\n"
               "[bounds]\r\n"
               "tuning = global\r\n"
               "alpha_step = 0.01\r\n"
               "combine_lv = weighted, abs\r\n"
               "weights = 1.5\r\n"
               "truncation = off\r\n");
    gm_job j;
    gm_err e;
    int rc = job_load(path, &j, &e);
    CHECK(rc == GMSS_OK, "minimal job (BOM, CRLF, spaces in name) loads: %s",
          rc ? e.msg : "ok");
    if (rc)
        return;
    char *real = realpath(dir, NULL);
    snprintf(want, sizeof want, "%s/c.op2", real ? real : "?");
    CHECK(strstr(j.composite_modes, "/../data/c.op2") != NULL,
          "relative path resolved against the job file's directory (%s)",
          j.composite_modes);
    char *rc2 = realpath(j.composite_modes, NULL);
    CHECK(rc2 && strcmp(rc2, want) == 0, "it names the data file");
    free(rc2);
    free(real);
    CHECK(j.interface_components == 0x7 && j.n_interface == 3,
          "interface_components 312 -> {1,2,3}");
    CHECK(j.composite_damping == 0.02 && !j.composite_table,
          "composite_damping constant");
    CHECK(j.n_events == 2 && strcmp(j.events[1].name, "b-2") == 0 &&
          j.events[1].q == NULL, "two events");
    CHECK(j.recovered_damping == JOB_RDAMP_ENERGY && j.lv_damping < 0,
          "energy damping, no lv_damping");
    CHECK(j.tuning == JOB_TUNING_GLOBAL && j.alpha_min == 0.9 &&
          j.alpha_max == 1.1 && j.alpha_step == 0.01, "global tuning range");
    CHECK(j.combine_lv == (JOB_COMBINE_WEIGHTED | JOB_COMBINE_ABS) &&
          j.weight == 1.5, "weighted combination with a constant weight");
    CHECK(j.truncation == 0, "truncation off");
    CHECK(j.interface_acc == JOB_IFACE_ACC_MAX && j.gpwg_check == JOB_GPWG_WARN,
          "defaults interface_acc = max, gpwg_check = warn");
    CHECK(strcmp(j.title, "my run.ini") == 0, "default title = file name");
    CHECK(strcmp(j.basename, "my run") == 0, "default basename = stem");
    char sreal[PATH_MAX];
    CHECK(realpath(sub, sreal) && strcmp(j.out_dir, sreal) == 0,
          "default output dir = the job file's directory");
    CHECK(j.op2 && j.hdf5 && j.html && !j.punch && !j.force,
          "default outputs op2, hdf5, html");
    char out[PATH_MAX + 32];
    CHECK(job_output_path(&j, "h5", out, sizeof out, &e) == GMSS_OK &&
              strstr(out, "/jobs/my run.h5") != NULL,
          "output path %s", out);
    CHECK(job_output_path(&j, "h5", out, 8, &e) == GMSS_E_LIMIT,
          "output path too long for the buffer");
    job_free(&j);

    rc = job_load("/nonexistent/job.ini", &j, &e);
    CHECK(rc == GMSS_E_IO && strstr(e.msg, "/nonexistent/job.ini"),
          "missing job file: %s", e.msg);
}

/* ---- error cases --------------------------------------------------------- */

/* The base job: every section, valid.  Cases splice lines in with %s. */
static const char *const base_fmt =
    "[job]\n"
    "title = errors\n"
    "%s"
    "[inputs]\n"
    "composite_modes = c.op2\n"
    "composite_table = ct.csv\n"
    "interface_grid = 116\n"
    "dummy_modes = d.csv\n"
    "dummy_rigid_mass = dm.csv\n"
    "spacecraft_modes = s.op2\n"
    "spacecraft_table = st.csv\n"
    "spacecraft_rigid_mass = sm.csv\n"
    "%s"
    "[event e1]\n"
    "qddot = qdd.csv\n"
    "%s"
    "[recovery]\n"
    "lv_damping = 0.01\n"
    "%s"
    "[srs]\n"
    "%s"
    "[bounds]\n"
    "%s"
    "[outputs]\n"
    "dir = out\n"
    "%s";

typedef struct ecase {
    int sec;               /* 0 job, 1 inputs, 2 event, 3 recovery, 4 srs,
                              5 bounds, 6 outputs, 7 end of file */
    const char *add;       /* lines added to that section */
    const char *drop;      /* a line of the base removed (prefix), or NULL */
    int status;
    const char *at;        /* text of the line the error must name, or NULL */
    int line;              /* expected line when at is NULL (-1: unchecked) */
    const char *want;      /* substring of the message */
} ecase;

static const ecase cases[] = {
    {7, "[bogus]\n", NULL, GMSS_E_FORMAT, "[bogus]", 0, "unknown section"},
    {4, "pionts = 60\n", NULL, GMSS_E_FORMAT, "pionts", 0, "[srs] pionts: unknown key"},
    {4, "points = 60\npoints = 70\n", NULL, GMSS_E_FORMAT, "points = 70", 0, "given twice"},
    {4, "points = fifty\n", NULL, GMSS_E_FORMAT, "points = fifty", 0, "[srs] points: 'fifty' is not an integer"},
    {4, "points = 50 # no inline hash comments\n", NULL, GMSS_E_FORMAT, "points = 50 #", 0, "points"},
    {4, "points = 10\n", NULL, GMSS_E_ARG, "points = 10", 0, "10 is outside [50, 100000]"},
    {4, "damping = 1.5\n", NULL, GMSS_E_ARG, "damping = 1.5", 0, "[srs] damping: 1.5 is outside [0, 1)"},
    {4, "damping = lots\n", NULL, GMSS_E_FORMAT, "damping = lots", 0, "neither 'spacecraft' nor a number"},
    {4, "pad_periods = nan\n", NULL, GMSS_E_FORMAT, "pad_periods", 0, "not a finite number"},
    {3, "rigid_threshold_hz = 0\n", NULL, GMSS_E_ARG, "rigid_threshold_hz", 0, "outside (0, 10]"},
    {3, "route = fast\n", NULL, GMSS_E_FORMAT, "route = fast", 0, "not one of forcing, pencil, approx1, approx2"},
    {3, "recovered_damping = energy\n", NULL, GMSS_E_ARG, "lv_damping", 0, "[recovery] lv_damping: not used with recovered_damping = energy"},
    {3, "", "lv_damping", GMSS_E_FORMAT, "[recovery]", 0, "needs lv_damping"},
    {3, "m0 = nofile.csv\n", NULL, GMSS_E_IO, "m0 =", 0, "nofile.csv"},
    {5, "tuning = local\nalpha_min = 0.8\n", NULL, GMSS_E_ARG, "alpha_min", 0, "[bounds] alpha_min: applies only to tuning = global, not tuning = local"},
    {5, "local_tolerance = 0.2\n", NULL, GMSS_E_ARG, "local_tolerance", 0, "applies only to tuning = local, not tuning = none"},
    {5, "tuning = global\nalpha_min = 1.2\n", NULL, GMSS_E_ARG, "alpha_min", 0, "must be below alpha_max"},
    {5, "tuning = global\nalpha_step = 0.00001\n", NULL, GMSS_E_LIMIT, "alpha_step", 0, "tuning factors"},
    {5, "combine_lv = rss,weighted\n", NULL, GMSS_E_ARG, "combine_lv", 0, "[bounds] combine_lv: 'weighted' needs weights"},
    {5, "combine_sc = weighted\n", NULL, GMSS_E_ARG, "combine_sc", 0, "needs weights"},
    {5, "weights = 2\n", NULL, GMSS_E_ARG, "weights", 0, "[bounds] weights: not used"},
    {5, "combine_sc = weighted\nweights = d.csv\n", NULL, GMSS_E_ARG, "combine_sc", 0, "[bounds] combine_sc: 'weighted': the table of weights (line"},
    {5, "combine_sc = weighted\nweights = d.csv\n", NULL, GMSS_E_ARG, "combine_sc", 0, "give weights_sc"},
    {5, "weights_sc = d.csv\n", NULL, GMSS_E_ARG, "weights_sc", 0, "[bounds] weights_sc: not used"},
    {5, "combine_sc = weighted\nweights_sc = 2\nweights = 2\n", NULL, GMSS_E_ARG, "weights = 2", 0, "[bounds] weights: not used: combine_lv does not list"},
    {5, "combine_sc = weighted\nweights_sc = nofile.csv\n", NULL, GMSS_E_IO, "weights_sc", 0, "nofile.csv"},
    {5, "combine_sc = qs+rss\n", NULL, GMSS_E_FORMAT, "combine_sc", 0, "'qs+rss' is not one of abs, rss, weighted"},
    {5, "form = srs-coupled\n", NULL, GMSS_E_ARG, "form", 0, "list paper too"},
    {5, "form = paper,paper\n", NULL, GMSS_E_FORMAT, "form", 0, "listed twice"},
    {5, "form = paper,\n", NULL, GMSS_E_FORMAT, "form", 0, "empty item"},
    {5, "threads = 2000\n", NULL, GMSS_E_ARG, "threads", 0, "outside [0, 1024]"},
    {5, "truncation = maybe\n", NULL, GMSS_E_FORMAT, "truncation", 0, "not yes or no"},
    {5, "interface_acc = rss\n", NULL, GMSS_E_FORMAT, "interface_acc", 0, "'rss' is not one of j41, peak, max"},
    {1, "gpwg_check = strict\n", NULL, GMSS_E_FORMAT, "gpwg_check", 0, "'strict' is not one of warn, error, off"},
    {1, "composite_damping = 0.01\n", NULL, GMSS_E_ARG, "composite_damping", 0, "contradicts composite_table"},
    {1, "", "composite_table", GMSS_E_FORMAT, "[inputs]", 0, "composite modal damping"},
    {1, "interface_components = 1237\n", NULL, GMSS_E_FORMAT, "interface_components", 0, "digits 1..6"},
    {1, "interface_components = 112\n", NULL, GMSS_E_FORMAT, "interface_components", 0, "listed twice"},
    {1, "interface_grid = 0\n", "interface_grid", GMSS_E_ARG, "interface_grid = 0", 0, "outside [1, 999999999]"},
    /* issue 17: interface_grids = G[:comps], ... */
    {1, "interface_grids = 116\n", NULL, GMSS_E_ARG, "interface_grids", 0, "contradicts interface_grid (line"},
    {1, "interface_grids = 101:123, 102:123, 103 : 123, 104:1 2 3\n", "interface_grid", GMSS_E_FORMAT, "[inputs]", 0, "required key missing (a multi-point interface needs the dummy's boundary stiffness"},
    {1, "interface_grids = 101:123, 102:123\ndummy_boundary_stiffness = d.csv\n", "interface_grid", GMSS_E_FORMAT, "[inputs]", 0, "required key missing (a multi-point interface needs the new spacecraft's boundary stiffness"},
    {1, "interface_grids = 101:123, 102:123\ndummy_boundary_stiffness = d.csv\nspacecraft_boundary_stiffness = d.csv\nspacecraft_ltm = d.csv\nspacecraft_ltm_subcases = 1,2,3\n", "interface_grid", GMSS_E_ARG, "spacecraft_ltm_subcases", 0, "3 subcases for 6 interface DOFs (give one per DOF of interface_grids"},
    {1, "dummy_boundary_stiffness = d.csv\n", NULL, GMSS_E_ARG, "dummy_boundary_stiffness", 0, "applies only to a multi-point interface"},
    {3, "m0 = spacecraft\n", NULL, GMSS_E_ARG, "m0", 0, "spacecraft applies only to a multi-point interface"},
    {1, "interface_resultant_grid = 205\n", NULL, GMSS_E_ARG, "interface_resultant_grid", 0, "applies only to a multi-point interface"},
    {1, "interface_grids = 101:1237\n", "interface_grid", GMSS_E_FORMAT, "interface_grids", 0, "grid 101: components are digits 1..6"},
    {1, "interface_grids = 101:121\n", "interface_grid", GMSS_E_FORMAT, "interface_grids", 0, "grid 101: component 1 is listed twice"},
    {1, "interface_grids = 101, 102:12, 101:3\n", "interface_grid", GMSS_E_ARG, "interface_grids", 0, "grid 101 is listed twice"},
    {1, "interface_grids = 101:\n", "interface_grid", GMSS_E_FORMAT, "interface_grids", 0, "grid 101 has ':' but no components"},
    {1, "interface_grids = 0:123\n", "interface_grid", GMSS_E_ARG, "interface_grids", 0, "0 is outside [1, 999999999]"},
    {1, "interface_grids = x:123\n", "interface_grid", GMSS_E_FORMAT, "interface_grids", 0, "'x' is not an integer"},
    {1, "interface_grids = 101,,102\n", "interface_grid", GMSS_E_FORMAT, "interface_grids", 0, "empty item"},
    {1, "interface_grids = 1, 2, 3, 4, 5, 6, 7\n", "interface_grid", GMSS_E_LIMIT, "interface_grids", 0, "7 grids with n_i = 42 interface DOFs, at most 36"},
    {1, "spacecraft_k = k.op4\n", NULL, GMSS_E_ARG, "spacecraft_k", 0, "go together"},
    {1, "spacecraft_ltm = nofile.op2\n", NULL, GMSS_E_IO, "spacecraft_ltm", 0, "[inputs] spacecraft_ltm: input file"},
    {1, "spacecraft_ltm_subcases = 1,2,3,4,5,6\n", NULL, GMSS_E_ARG, "spacecraft_ltm_subcases", 0, "applies only with spacecraft_ltm"},
    {1, "spacecraft_ltm_accel = 9.81\n", NULL, GMSS_E_ARG, "spacecraft_ltm_accel", 0, "applies only with spacecraft_ltm"},
    {1, "spacecraft_ltm = s.op2\nspacecraft_ltm_subcases = 1,2,3\n", NULL, GMSS_E_ARG, "spacecraft_ltm_subcases", 0, "3 subcases for 6 interface components"},
    {1, "spacecraft_ltm = s.op2\nspacecraft_ltm_subcases = 1,2,3,4,5,5\n", NULL, GMSS_E_ARG, "spacecraft_ltm_subcases", 0, "subcase 5 is listed twice"},
    {1, "spacecraft_ltm = s.op2\nspacecraft_ltm_subcases = 1,2,x,4,5,6\n", NULL, GMSS_E_FORMAT, "spacecraft_ltm_subcases", 0, "'x' is not an integer"},
    {1, "spacecraft_ltm = s.op2\nspacecraft_ltm_subcases = 1,2,,4,5,6\n", NULL, GMSS_E_FORMAT, "spacecraft_ltm_subcases", 0, "empty item"},
    {1, "spacecraft_ltm = s.op2\nspacecraft_ltm_subcases = 0,2,3,4,5,6\n", NULL, GMSS_E_ARG, "spacecraft_ltm_subcases", 0, "0 is outside [1, 99999999]"},
    {1, "spacecraft_ltm = s.op2\nspacecraft_ltm_subcases = 1,2,3,4,5,6,7\n", NULL, GMSS_E_ARG, "spacecraft_ltm_subcases", 0, "7 subcases for 6 interface components"},
    {1, "spacecraft_ltm = s.op2\nspacecraft_ltm_accel = 0\n", NULL, GMSS_E_ARG, "spacecraft_ltm_accel", 0, "must not be 0"},
    {1, "spacecraft_ltm = s.op2\nspacecraft_ltm_accel = -9.80665\ninterface_components = 135\nspacecraft_ltm_subcases = 11, 13 ,15\n", "title", GMSS_E_OK_MARK, NULL, -1, NULL},
    /* issue 17: spacecraft_rigid_mass may be left out (M_ii from the
       modes file's MEFFMASS RBMASSS / OGPWG or K / M, checked when the run
       reads it), and spacecraft_table for spacecraft_damping: the runs of
       tests/test_meff.c load such jobs */
    {1, "", "spacecraft_table", GMSS_E_FORMAT, "[inputs]", 0, "spacecraft_table: required key missing (the new spacecraft's modal table, or spacecraft_damping"},
    {1, "spacecraft_damping = 0.02\n", NULL, GMSS_E_ARG, "spacecraft_damping", 0, "exactly one of spacecraft_table (its zeta column) and spacecraft_damping"},
    {1, "spacecraft_damping = 2%\n", "spacecraft_table", GMSS_E_FORMAT, "spacecraft_damping", 0, "'2%' is neither a damping ratio"},
    {1, "", "composite_modes", GMSS_E_FORMAT, "[inputs]", 0, "[inputs] composite_modes: required key missing"},
    {1, "dummy_modes = missing.csv\n", "dummy_modes", GMSS_E_IO, "missing.csv", 0, "[inputs] dummy_modes: input file"},
    {1, "dummy_modes = .\n", "dummy_modes", GMSS_E_IO, "dummy_modes = .", 0, "not a regular file"},
    {1, "title = again\n", NULL, GMSS_E_FORMAT, "title = again", 0, "unknown key"},
    {0, "[job]\n", NULL, GMSS_E_FORMAT, "[job]\n[inputs]", 0, "appears twice"},
    {0, "", "title", GMSS_E_OK_MARK, NULL, -1, NULL},
    /* issue 19: [job] units, a label (SI | kg-mm-s | lbf-in-s) */
    {0, "units = si\n", NULL, GMSS_E_FORMAT, "units = si", 0, "[job] units: 'si' is not one of SI, kg-mm-s, lbf-in-s"},
    {0, "units = kg-m-s\n", NULL, GMSS_E_FORMAT, "units", 0, "'kg-m-s' is not one of SI, kg-mm-s, lbf-in-s"},
    {0, "units = SI\nunits = SI\n", NULL, GMSS_E_FORMAT, NULL, -1, "[job] units: given twice"},
    {2, "qdd = x.csv\n", NULL, GMSS_E_FORMAT, "qdd =", 0, "[event e1] qdd: unknown key"},
    {2, "[event e1]\n", NULL, GMSS_E_FORMAT, "[event e1]\n[rec", 0, "appears twice"},
    {2, "[event]\n", NULL, GMSS_E_FORMAT, "[event]", 0, "[event NAME]"},
    {2, "[event a b]\n", NULL, GMSS_E_FORMAT, "[event a b]", 0, "an event section"},
    {2, "[event e2]\n", NULL, GMSS_E_FORMAT, "[event e2]", 0, "[event e2] qddot: required key missing"},
    {2, "", "qddot", GMSS_E_FORMAT, "[event e1]", 0, "qddot: required key missing"},
    {2, "qdot = nofile.csv\n", NULL, GMSS_E_IO, "qdot", 0, "[event e1] qdot: input file"},
    /* issue 15: [event] initial_state */
    {2, "initial_state = rest\n", "title", GMSS_E_OK_MARK, NULL, -1, NULL},
    {2, "initial_state = AUTO\n", "title", GMSS_E_OK_MARK, NULL, -1, NULL},
    {2, "initial_state = d.csv\n", "title", GMSS_E_OK_MARK, NULL, -1, NULL},
    {2, "initial_state = first-sample\n", NULL, GMSS_E_FORMAT, "initial_state", 0, "[event e1] initial_state: first-sample needs both q and qdot"},
    {2, "q = qdd.csv\ninitial_state = first-sample\n", NULL, GMSS_E_FORMAT, "initial_state", 0, "first-sample needs both q and qdot"},
    {2, "initial_state = nofile.csv\n", NULL, GMSS_E_IO, "initial_state", 0, "[event e1] initial_state: input file"},
    {2, "q = qdd.csv\nqdot = qdd.csv\ninitial_state = d.csv\n", NULL, GMSS_E_ARG, "initial_state", 0, "a file is for histories of qddot alone"},
    {2, "initial_state = rest\ninitial_state = auto\n", NULL, GMSS_E_FORMAT, "initial_state = auto", 0, "given twice"},
    {6, "dir = nodir\n", "dir", GMSS_E_IO, "dir = nodir", 0, "does not create it"},
    {6, "dir = c.op2\n", "dir", GMSS_E_IO, "dir = c.op2", 0, "not a directory"},
    {6, "basename = a/b\n", NULL, GMSS_E_FORMAT, "basename", 0, "plain file name"},
    {6, "op2 = no\nhdf5 = no\nhtml = no\n", NULL, GMSS_E_ARG, "op2 = no", 0, "nothing would be written"},
    {6, "basename = exists\n", NULL, GMSS_E_IO, "[outputs]", 0, "[outputs] force: output"},
    {6, "title =\n", NULL, GMSS_E_FORMAT, "title =\n", 0, "empty value"},
    {7, " indented = 1\n", NULL, GMSS_E_FORMAT, " indented", 0, "indented line"},
    {7, "just some words\n", NULL, GMSS_E_FORMAT, "just some words", 0, "syntax error"},
    {7, "[outputs\n", NULL, GMSS_E_FORMAT, "[outputs\n", 0, "syntax error"},
    {7, "[srs] trailing\n", NULL, GMSS_E_FORMAT, "[srs] trailing", 0, "text after the section header"},
    {7, "LONG", NULL, GMSS_E_LIMIT, "title = aaa", 0, "characters long"},
    /* issue #21: names that collide on a case-insensitive file system,
       terminal escapes in output names, an undamped LV */
    {2, "[event E1]\nqddot = qdd.csv\n", NULL, GMSS_E_FORMAT, "[event E1]", 0, "[event E1] and [event e1] (line 12) differ only in case"},
    {6, "basename = a\x1b[31mb\n", NULL, GMSS_E_FORMAT, "basename = a", 0, "[outputs] basename: contains the control character 0x1b at character 2"},
    {3, "lv_damping = 0\n", "lv_damping", GMSS_E_ARG, "lv_damping = 0", 0, "[recovery] lv_damping: 0 is outside (0, 1): the pair bounds need damped LV modes"},
};

static void build_case(const ecase *c, char *out, size_t cap)
{
    const char *add[8] = {"", "", "", "", "", "", "", ""};
    char longline[300];
    if (strcmp(c->add, "LONG") == 0) {
        memset(longline, 'a', 250);
        memcpy(longline, "title = ", 8);
        longline[250] = '\n';
        longline[251] = '\0';
        add[c->sec] = longline;
    } else
        add[c->sec] = c->add;
    char text[8192];
    snprintf(text, sizeof text, base_fmt, add[0], add[1], add[2], add[3],
             add[4], add[5], add[6]);
    if (c->sec == 7)
        strncat(text, add[7], sizeof text - strlen(text) - 1);
    if (c->drop) {
        /* remove the first line starting with drop (from the base part) */
        char *p = text;
        while (p && *p) {
            if (strncmp(p, c->drop, strlen(c->drop)) == 0 &&
                (c->add[0] == '\0' || strstr(p, c->add) != p)) {
                char *nl = strchr(p, '\n');
                memmove(p, nl + 1, strlen(nl + 1) + 1);
                break;
            }
            p = strchr(p, '\n');
            if (p)
                p++;
        }
    }
    snprintf(out, cap, "%s", text);
}

static void test_errors(void)
{
    char dir[512];
    snprintf(dir, sizeof dir, "%s/err", tmp);
    mkdir(dir, 0755);
    const char *files[] = {"c.op2", "ct.csv", "d.csv", "dm.csv", "s.op2",
                           "st.csv", "sm.csv", "qdd.csv", "k.op4", NULL};
    for (int i = 0; files[i]; i++)
        touch(dir, files[i]);
    char out[600];
    snprintf(out, sizeof out, "%s/out", dir);
    mkdir(out, 0755);
    touch(out, "exists.h5");

    char text[8192];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const ecase *c = &cases[i];
        build_case(c, text, sizeof text);
        gm_job j;
        gm_err e;
        int rc = job_parse_string(text, "job.ini", dir, &j, &e);
        if (c->status == GMSS_E_OK_MARK) {
            CHECK(rc == GMSS_OK, "case %zu (drop %s) is valid: %s", i,
                  c->drop ? c->drop : "-", rc ? e.msg : "ok");
            if (rc == GMSS_OK) {
                CHECK(strcmp(j.title, "job.ini") == 0,
                      "default title is the job name");
                job_free(&j);
            }
            continue;
        }
        CHECK(rc == c->status, "case %zu '%s': status %d (want %d): %s", i,
              c->add[0] ? c->add : c->drop, rc, c->status,
              rc ? e.msg : "accepted");
        if (rc == GMSS_OK) {
            job_free(&j);
            continue;
        }
        int line = c->at ? line_of(text, c->at) : c->line;
        if (line >= 0) {
            char head[64];
            snprintf(head, sizeof head, "job.ini:%d: ", line);
            CHECK(strncmp(e.msg, head, strlen(head)) == 0,
                  "case %zu names line %d: %s", i, line, e.msg);
        }
        CHECK(strstr(e.msg, c->want) != NULL, "case %zu message has '%s'", i,
              c->want);
        CHECK(j.composite_modes == NULL && j.events == NULL,
              "case %zu: job left freed", i);
    }

    /* not writable (meaningless for root, who may write anywhere) */
    if (geteuid() != 0) {
        char ro[600];
        snprintf(ro, sizeof ro, "%s/ro", dir);
        mkdir(ro, 0555);
        ecase c = {6, "dir = ro\n", "dir", GMSS_E_IO, "dir = ro", 0,
                   "not writable"};
        build_case(&c, text, sizeof text);
        gm_job j;
        gm_err e;
        int rc = job_parse_string(text, "job.ini", dir, &j, &e);
        CHECK(rc == GMSS_E_IO && strstr(e.msg, "not writable"),
              "read-only output dir: %s", rc ? e.msg : "accepted");
        if (rc == GMSS_OK)
            job_free(&j);
        rmdir(ro);
    } else
        printf("ok %d - read-only output dir # SKIP running as root\n",
               ++check_n_);

    /* with force = yes the existing output is fine */
    ecase f = {6, "basename = exists\nforce = yes\n", NULL, 0, NULL, -1, ""};
    build_case(&f, text, sizeof text);
    gm_job j;
    gm_err e;
    int rc = job_parse_string(text, "job.ini", dir, &j, &e);
    CHECK(rc == GMSS_OK, "existing output with force = yes: %s",
          rc ? e.msg : "ok");
    if (rc == GMSS_OK)
        job_free(&j);

    /* NUL byte (a binary file given as the job) */
    char path[700];
    snprintf(path, sizeof path, "%s/bin.ini", dir);
    FILE *fp = fopen(path, "wb");
    if (fp) {
        fwrite("[job]\ntitle = a\0b\n", 1, 18, fp);
        fclose(fp);
    }
    rc = job_load(path, &j, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, ":2: ") &&
              strstr(e.msg, "NUL"), "NUL byte: %s", e.msg);

    /* no events at all */
    rc = job_parse_string("[inputs]\ncomposite_modes = c.op2\n"
                          "composite_table = ct.csv\ninterface_grid = 1\n"
                          "dummy_modes = d.csv\ndummy_rigid_mass = dm.csv\n"
                          "spacecraft_modes = s.op2\n"
                          "spacecraft_table = st.csv\n"
                          "spacecraft_rigid_mass = sm.csv\n"
                          "[recovery]\nlv_damping = 0.02\n",
                          "job.ini", dir, &j, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "no [event NAME] section"),
          "no events: %s", e.msg);
    rc = job_parse_string("title = x\n", "job.ini", dir, &j, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "job.ini:1: not a job "
                                                "file: 'title' comes before "
                                                "any [section] header"),
          "key before any section: %s", e.msg);
    rc = job_parse_string("", "job.ini", dir, &j, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "required key missing"),
          "empty job: %s", e.msg);
    CHECK(job_parse_string(NULL, "x", dir, &j, &e) == GMSS_E_ARG,
          "NULL text");
    CHECK(job_load(NULL, &j, &e) == GMSS_E_ARG, "NULL path");
}

/* issue 19: [job] units carried as a label, its effective line */
/* interface_grids with one grid is interface_grid + interface_components
 * (issue 17); the effective settings write it back and read it again. */
static void test_interface_grids(void)
{
    char dir[512];
    snprintf(dir, sizeof dir, "%s/err", tmp); /* test_errors' files */
    static const struct {
        const char *add;
        unsigned comps;
        int ni;
        const char *eff;
    } tc[] = {
        {"interface_grids = 116 : 621\n", 0x23, 3, "interface_grids = 116:126\n"},
        {"interface_components = 35\ninterface_grids = 116\n", 0x14, 2,
         "interface_grids = 116:35\n"},
        {"interface_grids = 116\n", 0x3f, 6, "interface_grids = 116:123456\n"},
    };
    for (size_t i = 0; i < sizeof tc / sizeof tc[0]; i++) {
        ecase c = {1, tc[i].add, "interface_grid", GMSS_E_OK_MARK, NULL, -1,
                   NULL};
        char text[8192], eff[8192];
        build_case(&c, text, sizeof text);
        gm_job j, j2;
        gm_err e;
        int rc = job_parse_string(text, "job.ini", dir, &j, &e);
        CHECK(rc == GMSS_OK, "interface_grids case %zu parses (%s)", i,
              rc ? e.msg : "ok");
        if (rc)
            continue;
        CHECK(j.interface_grid == 116 && j.n_interface_grids == 1 &&
                  j.interface_grid_ids[0] == 116 &&
                  j.interface_components == tc[i].comps &&
                  j.interface_grid_comps[0] == tc[i].comps &&
                  j.n_interface == tc[i].ni,
              "'%.*s': grid %d, components 0x%x, n_i %d (want 116, 0x%x, "
              "%d)", (int)strcspn(tc[i].add, "\n"), tc[i].add,
              j.interface_grid, j.interface_components, j.n_interface,
              tc[i].comps, tc[i].ni);
        job_print_effective(&j, eff, sizeof eff);
        CHECK(strstr(eff, tc[i].eff) != NULL &&
                  strstr(eff, "; interface_grid = (none)") != NULL,
              "effective settings write '%.*s' and no interface_grid",
              (int)strcspn(tc[i].eff, "\n"), tc[i].eff);
        rc = job_parse_string(eff, "eff.ini", dir, &j2, &e);
        CHECK(rc == GMSS_OK && j2.interface_grid == 116 &&
                  j2.interface_components == tc[i].comps &&
                  j2.n_interface == tc[i].ni,
              "the effective settings read back to the same interface (%s)",
              rc ? e.msg : "ok");
        if (rc == GMSS_OK)
            job_free(&j2);
        job_free(&j);
    }
}

static void test_units(void)
{
    static const struct {
        const char *key;
        job_units u;
        const char *acc, *force, *stress;
    } want[] = {{"SI", JOB_UNITS_SI, "m/s^2", "N", "Pa"},
                {"kg-mm-s", JOB_UNITS_KG_MM_S, "mm/s^2", "mN", "kPa"},
                {"lbf-in-s", JOB_UNITS_LBF_IN_S, "in/s^2", "lbf", "psi"}};
    char dir[512];
    snprintf(dir, sizeof dir, "%s/err", tmp);
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        char add[64], text[8192];
        snprintf(add, sizeof add, "units = %s\n", want[i].key);
        ecase c = {0, add, NULL, GMSS_E_OK_MARK, NULL, -1, NULL};
        build_case(&c, text, sizeof text);
        gm_job j;
        gm_err e;
        int rc = job_parse_string(text, "job.ini", dir, &j, &e);
        CHECK(rc == GMSS_OK && j.units == want[i].u
                  && strcmp(job_units_name(j.units), want[i].key) == 0
                  && strcmp(job_unit(j.units, JOB_DIM_ACCELERATION),
                            want[i].acc) == 0
                  && strcmp(job_unit(j.units, JOB_DIM_FORCE), want[i].force)
                         == 0
                  && strcmp(job_unit(j.units, JOB_DIM_STRESS),
                            want[i].stress) == 0,
              "units = %s: acceleration %s, force %s, stress %s (%s)",
              want[i].key, want[i].acc, want[i].force, want[i].stress,
              rc ? e.msg : "ok");
        if (rc)
            continue;
        size_t n = job_print_effective(&j, NULL, 0);
        char *eff = malloc(n + 1);
        char line[64];
        snprintf(line, sizeof line, "\nunits = %s\n", want[i].key);
        CHECK(eff && job_print_effective(&j, eff, n + 1) == n
                  && strstr(eff, line) != NULL,
              "the effective job has 'units = %s' (not marked default)",
              want[i].key);
        free(eff);
        job_free(&j);
    }
    /* not given: stated as not stated, no unit */
    char text[8192];
    ecase c = {0, "", NULL, GMSS_E_OK_MARK, NULL, -1, NULL};
    build_case(&c, text, sizeof text);
    gm_job j;
    gm_err e;
    int rc = job_parse_string(text, "job.ini", dir, &j, &e);
    CHECK(rc == GMSS_OK && j.units == JOB_UNITS_UNSTATED
              && job_unit(j.units, JOB_DIM_VELOCITY) == NULL
              && strcmp(job_units_name(j.units), "model units, not stated")
                     == 0,
          "units not given: 'model units, not stated', no unit label");
    if (rc == GMSS_OK) {
        size_t n = job_print_effective(&j, NULL, 0);
        char *eff = malloc(n + 1);
        CHECK(eff && job_print_effective(&j, eff, n + 1) == n
                  && strstr(eff, "; units = (none) (default)") != NULL,
              "the effective job shows '; units = (none) (default)'");
        free(eff);
        job_free(&j);
    }
}

static void rm_tree(const char *dir)
{
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "# could not remove %s\n", dir);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "/tmp/gmss_test_job_XXXXXX");
    if (!mkdtemp(tmp)) {
        printf("Bail out! mkdtemp: %s\n", strerror(errno));
        return 1;
    }
    test_sample();
    test_load_file();
    test_errors();
    test_interface_grids();
    test_units();
    rm_tree(tmp);
    return check_done();
}
