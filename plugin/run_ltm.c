/* run_ltm.c — LTM_static of the spacecraft from a static run (method §1.4,
 * §8).  Split from run.c: the run's state and the functions these files
 * share are in run_priv.h. */
#include "run_priv.h"

void run_ltm_free(run_state *st)
{
    free(st->dtm_i);
    st->dtm_i = NULL;
    for (int b = 0; st->ltm_i && b < st->ltm_nalloc; b++)
        free(st->ltm_i[b]);
    free(st->ltm_i);
    st->ltm_i = NULL;
    st->ltm_nalloc = 0;
}

/* ---- LTM_static from a static run (method §1.4, §8) ---------------------- */

/* Every component name of r is V1..Vn (punch: the format names none). */
static int comps_generic(const gm_elemres *r)
{
    for (int32_t k = 0; k < r->ncomp; k++) {
        char want[16];
        snprintf(want, sizeof want, "V%d", k + 1);
        if (strcasecmp(r->comp[k], want) != 0)
            return 0;
    }
    return 1;
}

/* Same element type name, also when one reader prefixes the punched name
 * with C (punch modal "BAR", static "CBAR") and the other does not. */
static int etype_same(const char *a, const char *b)
{
    if (strcasecmp(a, b) == 0)
        return 1;
    if ((a[0] == 'C' || a[0] == 'c') && strcasecmp(a + 1, b) == 0)
        return 1;
    return (b[0] == 'C' || b[0] == 'c') && strcasecmp(a, b + 1) == 0;
}

/* The block of rs with the kind and element type of modal block r. */
static const gm_elemres *ltm_find_block(const gm_resultset *rs,
                                        const gm_elemres *r)
{
    for (int32_t b = 0; b < rs->nelemres; b++) {
        const gm_elemres *x = &rs->elemres[b];
        if (x->kind != r->kind || !etype_same(x->etype, r->etype))
            continue;
        if (x->etype_code && r->etype_code && x->etype_code != r->etype_code)
            continue;
        return x;
    }
    return NULL;
}

typedef struct ltm_key {
    int32_t eid, sub;
    int64_t item;
} ltm_key;

static int ltm_key_cmp(const void *a, const void *b)
{
    const ltm_key *x = a, *y = b;
    if (x->eid != y->eid)
        return (x->eid > y->eid) - (x->eid < y->eid);
    return (x->sub > y->sub) - (x->sub < y->sub);
}

/* One static subcase's block x into column a of ltm (rows of modal block r:
 * item * ncomp + comp, ld nrow), as LTM_static = -(file) / accel. */
static int ltm_fill(const run_state *st, const gm_elemres *r,
                    const gm_elemres *x, int32_t subcase, int a, double *ltm,
                    gm_err *e)
{
    const char *path = st->c->spacecraft_ltm;
    size_t nrow = (size_t)r->nitem * (size_t)r->ncomp;
    int32_t *cmap = gm_calloc_array((size_t)r->ncomp + 1, sizeof *cmap);
    ltm_key *keys = gm_calloc_array((size_t)x->nitem + 1, sizeof *keys);
    if (!cmap || !keys) {
        free(cmap);
        free(keys);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    int s = GMSS_OK;
    int generic = r->ncomp == x->ncomp && (comps_generic(r) || comps_generic(x));
    for (int32_t k = 0; k < r->ncomp && !s; k++) {
        cmap[k] = -1;
        if (bound_comp_nonlinear(r->comp[k]) != 0)
            continue; /* no bound, no correction */
        if (generic)
            cmap[k] = k;
        for (int32_t j = 0; j < x->ncomp && cmap[k] < 0; j++)
            if (strcasecmp(r->comp[k], x->comp[j]) == 0)
                cmap[k] = j;
        if (cmap[k] < 0)
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft_ltm: %s: subcase %d: %s %s has no "
                           "component '%s' (the modal results of %s have it; "
                           "the static ones have %d components, the first "
                           "'%s'): the two runs must request the same element "
                           "output",
                           path, subcase, r->etype, r->table, r->comp[k],
                           st->c->spacecraft_modes, x->ncomp,
                           x->ncomp ? x->comp[0] : "");
    }
    for (int64_t i = 0; i < x->nitem; i++)
        keys[i] = (ltm_key){x->eid[i], x->sub ? x->sub[i] : 0, i};
    qsort(keys, (size_t)x->nitem, sizeof *keys, ltm_key_cmp);
    for (int64_t i = 0; !s && i + 1 < x->nitem; i++)
        if (!ltm_key_cmp(&keys[i], &keys[i + 1]))
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft_ltm: %s: subcase %d: %s element %d "
                           "(sub-location %d) appears twice",
                           path, subcase, x->etype, keys[i].eid, keys[i].sub);
    double sc = -1.0 / st->c->ltm_accel; /* inertial loads -M phi_R a */
    for (int64_t i = 0; !s && i < r->nitem; i++) {
        ltm_key q = {r->eid[i], r->sub ? r->sub[i] : 0, 0};
        const ltm_key *h = bsearch(&q, keys, (size_t)x->nitem, sizeof *keys,
                                   ltm_key_cmp);
        if (!h) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft_ltm: %s: subcase %d: %s element %d "
                           "(sub-location %d) of the modal results in %s is "
                           "not in the static results",
                           path, subcase, r->etype, q.eid, q.sub,
                           st->c->spacecraft_modes);
            break;
        }
        for (int32_t k = 0; k < r->ncomp; k++) {
            if (cmap[k] < 0)
                continue;
            double v = x->value[(size_t)h->item * (size_t)x->ncomp +
                                (size_t)cmap[k]];
            if (!isfinite(v)) {
                s = gm_err_set(e, GMSS_E_NUMERIC,
                               "spacecraft_ltm: %s: subcase %d: %s element "
                               "%d component %s is %g (a static result must "
                               "be finite)",
                               path, subcase, r->etype, q.eid, r->comp[k], v);
                break;
            }
            ltm[(size_t)i * (size_t)r->ncomp + (size_t)k + nrow * (size_t)a] =
                sc * v;
        }
    }
    free(cmap);
    free(keys);
    return s;
}

/* Issue 16: DTM_static from the displacements of the LTM run's subcases
 * rs[0 .. ni-1] at every point of m (the same sign rule as LTM_static:
 * -(file) / spacecraft_ltm_accel = K_oo^-1 M phi_R).  No displacements in
 * the file: no DTM (an info line); some point of m missing: no DTM (a
 * warning naming it); a different output system or a non-finite value:
 * an error. */
typedef struct dtm_key {
    int32_t id, idx;
} dtm_key;

static int dtm_key_cmp(const void *a, const void *b)
{
    int32_t x = ((const dtm_key *)a)->id, y = ((const dtm_key *)b)->id;
    return (x > y) - (x < y);
}

static int ltm_dtm(run_state *st, const gm_modeset *m,
                   const gm_resultset *const *rs, gm_err *e)
{
    const char *path = st->c->spacecraft_ltm;
    int ni = st->ni, nhave = 0;
    const gm_gridres *g[RUN_MAX_NI] = {NULL};
    for (int a = 0; a < ni; a++) {
        for (int32_t j = 0; j < rs[a]->ngridres; j++)
            if (rs[a]->gridres[j].quantity == GM_QTY_DISPLACEMENT)
                g[a] = &rs[a]->gridres[j];
        nhave += g[a] != NULL;
    }
    if (!gm_modeset_has_shapes(m) || nhave == 0) {
        gm_logf(st->log, GMSS_LOG_INFO, "truncation data: %s has no "
                "displacements: no displacement truncation correction "
                "(DTM_static)", path);
        return GMSS_OK;
    }
    if (nhave < ni) {
        gm_logf(st->log, GMSS_LOG_WARNING, "spacecraft_ltm: %s: only %d of "
                "the %d static subcases have displacements: no displacement "
                "truncation correction (DTM_static)", path, nhave, ni);
        return GMSS_OK;
    }
    size_t np = (size_t)m->npoint;
    double *dtm = gm_calloc_array(np * 6 * (size_t)ni + 1, sizeof(double));
    int s = dtm ? GMSS_OK : gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    double sc = -1.0 / st->c->ltm_accel; /* inertial loads -M phi_R a */
    int missing = 0;
    for (int a = 0; a < ni && !s && !missing; a++) {
        const gm_gridres *gr = g[a];
        dtm_key *keys = gm_calloc_array((size_t)gr->npoint + 1, sizeof *keys);
        if (!keys) {
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            break;
        }
        for (int32_t q = 0; q < gr->npoint; q++)
            keys[q] = (dtm_key){gr->point[q].id, q};
        qsort(keys, (size_t)gr->npoint, sizeof *keys, dtm_key_cmp);
        for (size_t p = 0; p < np && !s; p++) {
            dtm_key k = {m->point[p].id, 0};
            const dtm_key *h = bsearch(&k, keys, (size_t)gr->npoint,
                                       sizeof *keys, dtm_key_cmp);
            if (!h) {
                gm_logf(st->log, GMSS_LOG_WARNING, "spacecraft_ltm: %s: "
                        "subcase %d has no displacement of grid %d (a point "
                        "of the modal results %s): no displacement "
                        "truncation correction (DTM_static)", path,
                        rs[a]->subcase, k.id, st->c->spacecraft_modes);
                missing = 1;
                break;
            }
            int cdm = m->point[p].cd, cdl = gr->point[h->idx].cd;
            if (cdm >= 0 && cdl >= 0 && cdm != cdl) {
                s = gm_err_set(e, GMSS_E_FORMAT, "spacecraft_ltm: %s: "
                               "subcase %d: grid %d's displacements are in "
                               "system %d, its mode shapes in %s in system "
                               "%d", path, rs[a]->subcase, k.id, cdl,
                               st->c->spacecraft_modes, cdm);
                break;
            }
            for (int c = 0; c < 6; c++) {
                double v = gr->value[(size_t)h->idx * 6 + (size_t)c];
                if (!isfinite(v)) {
                    s = gm_err_set(e, GMSS_E_NUMERIC, "spacecraft_ltm: %s: "
                                   "subcase %d: grid %d %s displacement is "
                                   "%g (a static result must be finite)",
                                   path, rs[a]->subcase, k.id, run_comp_names[c],
                                   v);
                    break;
                }
                dtm[(p * 6 + (size_t)c) * (size_t)ni + (size_t)a] = sc * v;
            }
        }
        free(keys);
    }
    if (s || missing) {
        free(dtm);
        return s;
    }
    if (st->dtm_i) /* K and M gave one too (spacecraft_km): this replaces it */
        gm_logf(st->log, GMSS_LOG_INFO, "truncation data: DTM_static of %s "
                "replaces the one from spacecraft_k / spacecraft_m", path);
    free(st->dtm_i);
    st->dtm_i = dtm;
    gm_logf(st->log, GMSS_LOG_INFO, "truncation data: DTM_static from the "
            "displacements of %s at all %zu points", path, np);
    return GMSS_OK;
}

/* [inputs] spacecraft_ltm: the static element results of the cantilevered
 * spacecraft under unit interface accelerations (a SOL 101 run, one static
 * subcase per interface component, the subcases of spacecraft_ltm_subcases)
 * matched to the modal element results of m by element type and kind,
 * element id and sub-location, component name (punch's V1..Vn by
 * position).  The file holds the response to the inertial loads
 * -M phi_R a of an interface acceleration a = spacecraft_ltm_accel in +
 * direction, so LTM_static = C_ab K_oo^-1 M phi_R (method §1.4, the sign of
 * sum_s C_ab phi_bs m_si / omega_s^2 in [J-43]) = -(file) / a.  A modal
 * block that no subcase has gets no correction (a warning); one some
 * subcases have and others not, a missing element, component or subcase
 * are errors naming the file, subcase and element. */
int run_spacecraft_ltm(run_state *st, const gm_modeset *m, gm_err *e)
{
    const gm_job *c = st->c;
    gm_file f;
    gm_file_init(&f);
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_results = 1;
    o.want_shapes = 0;
    o.want_matrices = 0;
    o.log = *st->log;
    o.threads = st->threads;
    int s = gm_read_any(c->spacecraft_ltm, &o, &f, e);
    if (s)
        return gm_err_prefix(e, "spacecraft_ltm: ");
    const gm_results *res = f.results;
    if (!res || res->nset < 1) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "spacecraft_ltm: %s holds no static subcases (the "
                       "element results of a SOL 101 run under unit "
                       "interface accelerations, one subcase per interface "
                       "component)", c->spacecraft_ltm);
        gm_file_free(&f);
        return s;
    }
    const gm_resultset *rs[RUN_MAX_NI];
    char have[160];
    size_t nh = 0;
    have[0] = '\0';
    for (int32_t k = 0; k < res->nset && nh + 16 < sizeof have; k++)
        nh += (size_t)snprintf(have + nh, sizeof have - nh, "%s%d",
                               k ? ", " : "", res->set[k].subcase);
    for (int a = 0; a < st->ni && !s; a++) {
        char dn[32];
        rs[a] = gm_results_find_set(res, c->ltm_subcases[a]);
        if (!rs[a])
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft_ltm: %s: no static subcase %d (for "
                           "interface %s %s; the file's subcases: %s)",
                           c->spacecraft_ltm, c->ltm_subcases[a],
                           st->ngrid > 1 ? "DOF" : "component",
                           st->ngrid > 1 ? run_dof_name(st, a, dn, sizeof dn)
                                         : run_comp_names[st->icomp[a]],
                           have);
    }
    int nb = m->nelemres, nmiss = 0;
    st->ltm_i = s ? NULL : gm_calloc_array((size_t)nb + 1, sizeof *st->ltm_i);
    if (!s && !st->ltm_i)
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    st->ltm_nalloc = st->ltm_i ? nb : 0;
    for (int b = 0; b < nb && !s; b++) {
        const gm_elemres *r = &m->elemres[b];
        const gm_elemres *x0 = ltm_find_block(rs[0], r);
        for (int a = 1; a < st->ni && !s; a++)
            if (!ltm_find_block(rs[a], r) != !x0)
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "spacecraft_ltm: %s: %s %s (%s) is in static "
                               "subcase %d but not in subcase %d",
                               c->spacecraft_ltm, r->etype, r->table,
                               r->kind == GM_RES_FORCE ? "forces"
                               : r->kind == GM_RES_STRESS ? "stresses"
                                                          : "strains",
                               x0 ? c->ltm_subcases[0] : c->ltm_subcases[a],
                               x0 ? c->ltm_subcases[a] : c->ltm_subcases[0]);
        if (s)
            break;
        if (!x0) {
            nmiss++;
            gm_logf(st->log, GMSS_LOG_WARNING,
                    "spacecraft_ltm: %s has no %s %s of the modal results "
                    "(%s): that block's member-load bounds carry no LTM "
                    "truncation correction",
                    c->spacecraft_ltm, r->etype,
                    r->kind == GM_RES_FORCE ? "forces"
                    : r->kind == GM_RES_STRESS ? "stresses" : "strains",
                    r->table);
            continue;
        }
        size_t nrow = (size_t)r->nitem * (size_t)r->ncomp;
        st->ltm_i[b] = gm_calloc_array(nrow * (size_t)st->ni + 1,
                                       sizeof(double));
        if (!st->ltm_i[b]) {
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            break;
        }
        for (int a = 0; a < st->ni && !s; a++)
            s = ltm_fill(st, r, ltm_find_block(rs[a], r),
                         c->ltm_subcases[a], a, st->ltm_i[b], e);
    }
    /* the same model: grids both files place (OP2 GEOM1 / BGPDT, HDF5
       GRID) at the same point in the same system */
    double ext = 0;
    for (int32_t q = 0; q < st->scf.ngrid; q++)
        for (int k = 0; k < 3; k++)
            ext = fmax(ext, fabs(st->scf.grid[q].x[k]));
    for (int32_t g = 0; g < f.ngrid && !s; g++) {
        const gm_grid *a = &f.grid[g];
        for (int32_t q = 0; q < st->scf.ngrid && !s; q++) {
            const gm_grid *b = &st->scf.grid[q];
            if (b->id != a->id)
                continue;
            double d = 0;
            for (int k = 0; k < 3; k++)
                d = fmax(d, fabs(a->x[k] - b->x[k]));
            if (a->cp != b->cp || d > 1e-6 * fmax(ext, 1e-300))
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "spacecraft_ltm: %s: grid %d is at (%.9g, "
                               "%.9g, %.9g) in system %d, but at (%.9g, "
                               "%.9g, %.9g) in system %d in %s: the LTM run "
                               "and the modal run are not the same model",
                               c->spacecraft_ltm, a->id, a->x[0], a->x[1],
                               a->x[2], a->cp, b->x[0], b->x[1], b->x[2],
                               b->cp, c->spacecraft_modes);
        }
    }
    /* the interface is fixed in a cantilevered static run: a moving
       interface grid means a different (free or differently supported)
       model.  One grid: all six components; several grids (session 13):
       the interface DOFs (a component outside a grid's set is the
       spacecraft's own DOF, a pin, and may move) */
    for (int a = 0; a < st->ni && !s; a++)
        for (int32_t g = 0; g < rs[a]->ngridres && !s; g++) {
            const gm_gridres *gr = &rs[a]->gridres[g];
            if (gr->quantity != GM_QTY_DISPLACEMENT)
                continue;
            for (int32_t p = 0; p < gr->npoint && !s; p++)
                for (int d = 0; d < (st->ngrid > 1 ? st->ni : 1) && !s; d++) {
                    int gid = st->ngrid > 1 ? st->dof_grid[d]
                                            : c->interface_grid;
                    if (gr->point[p].id != gid)
                        continue;
                    for (int q = 0; q < 6 && !s; q++) {
                        if (st->ngrid > 1 && q != st->dof_comp[d])
                            continue;
                        if (gr->value[(size_t)p * 6 + q] != 0)
                            s = gm_err_set(
                                e, GMSS_E_FORMAT,
                                "spacecraft_ltm: %s: subcase %d: the "
                                "interface grid %d moves (%s = %g): the LTM "
                                "run must be cantilevered at the interface",
                                c->spacecraft_ltm, rs[a]->subcase, gid,
                                run_comp_names[q],
                                gr->value[(size_t)p * 6 + q]);
                    }
                }
        }
    if (!s) /* issue 16: the same run's displacements */
        s = ltm_dtm(st, m, rs, e);
    if (!s) {
        st->ltm_nblk = nb - nmiss;
        st->ltm_nmiss = nmiss;
        char used[RUN_MAX_NI * 10 + 16];
        size_t nu = 0;
        used[0] = '\0';
        for (int a = 0; a < st->ni && nu + 16 < sizeof used; a++)
            nu += (size_t)snprintf(used + nu, sizeof used - nu, "%s%d",
                                   a ? "," : "", c->ltm_subcases[a]);
        gm_logf(st->log, GMSS_LOG_INFO,
                "truncation data: LTM_static from %s (static subcases %s for "
                "the interface components, each the response to the "
                "inertial loads of an interface acceleration %.6g): %d of %d "
                "element-result blocks", c->spacecraft_ltm, used,
                c->ltm_accel, nb - nmiss, nb);
    }
    gm_file_free(&f);
    if (s)
        run_ltm_free(st);
    return s;
}
