/* run_verify.c — the verification stage: CGW and the exact coupled
 * transient, conservatism per bounded quantity (issue 6).  Split from run.c:
 * the run's state and the functions these files share are in run_priv.h. */
#include "run_priv.h"

const char *const run_vk_name[VK_N] = {"q_s", "members", "displacements",
                                       "accelerations",
                                       "interface_force"};

#define VERIFY_NEGLIGIBLE 1e-9
/* Largest output map p x (L + S) doubles the run builds (two of them). */
#define VERIFY_MAX_MAP 50000000.0
/* rows of modal element forces read at a time for the output maps (held
 * or streamed, issue 20): 2048 x 300 modes = 4.7 MiB of doubles */
#define VERIFY_ROW_BLOCK 2048

/* ---- verification: Chen-Garba-Wada reduced transient (method §9) -------- */

/* The CGW corrected interface accelerations from the recovered LV modes'
 * rigid-payload solution st->Qdd (core/cgw), logged and put in the verify
 * summary beside the exact coupled peaks peak_exact (same description cp). */
static int verify_cgw(run_state *st, const gm_tr_coupled *cp,
                      const double *peak_exact, json_t *jverify, gm_err *e)
{
    double pc[6] = {0, 0, 0, 0, 0, 0}, py[6] = {0, 0, 0, 0, 0, 0};
    double pcn[6] = {0, 0, 0, 0, 0, 0}, pyn[6] = {0, 0, 0, 0, 0, 0};
    gm_cgw_input in = {.dt = st->dt, .nt = (size_t)st->nt, .Qdd_l = st->Qdd,
                       .ldq = (size_t)st->rec.L};
    gm_cgw_outputs out = {.peak_xI_dd = pcn, .peak_yI_dd = pyn};
    int s = gm_cgw_run(cp, &in, &out, e);
    if (s)
        return gm_err_prefix(e, "CGW reduced transient (event %s): ",
                             st->ev->name);
    for (int a = 0; a < st->ni; a++) { /* 6 components, zero outside i */
        pc[st->icomp[a]] = pcn[a];
        py[st->icomp[a]] = pyn[a];
    }
    double worst = 0;
    for (int i = 0; i < 6; i++)
        if (peak_exact[i] > 0)
            worst = fmax(worst, fabs(pc[i] - peak_exact[i]) / peak_exact[i]);
    gm_logf(st->log, GMSS_LOG_INFO,
            "CGW reduced transient: interface acceleration peaks T1..R3 "
            "%.4g %.4g %.4g %.4g %.4g %.4g (largest difference from the "
            "exact coupled peaks %.2g %%; rigid-payload %.4g %.4g %.4g %.4g "
            "%.4g %.4g)",
            pc[0], pc[1], pc[2], pc[3], pc[4], pc[5], 100 * worst, py[0],
            py[1], py[2], py[3], py[4], py[5]);
    json_t *jc = run_js_obj(st, jverify, "cgw");
    run_js_set(st, jc, "interface_accel_peak", run_js_nums("%.6g", pc, 6));
    run_js_set(st, jc, "rigid_payload_interface_accel_peak",
               run_js_nums("%.6g", py, 6));
    run_js_set(st, jc, "max_rel_diff_from_exact", run_js_num("%.4g", worst));
    return GMSS_OK;
}

/* ---- verification: exact coupled transient (method §9) ------------------ */

typedef struct ratio_item {
    double r;
    int s;
} ratio_item;

static int ratio_cmp(const void *a, const void *b)
{
    double x = ((const ratio_item *)a)->r, y = ((const ratio_item *)b)->r;
    return (x > y) - (x < y);
}


static int vitem_cmp(const void *a, const void *b)
{
    double x = ((const vitem *)a)->ratio, y = ((const vitem *)b)->ratio;
    return (x > y) - (x < y);
}

/* Item label for the report and the JSON ("CBAR 3001 BM1A", "301 T2",
 * "mode 13"). */
void run_vitem_label(const run_state *st, int kind, const vitem *it,
                     char *buf, size_t cap)
{
    if (kind == VK_QS)
        snprintf(buf, cap, "mode %d (%.4g Hz)", (int)it->id,
                 st->omega_s[it->blk] / TWO_PI);
    else if (kind == VK_MEMBER) {
        const gm_elemres *er = &st->scm->elemres[it->blk];
        if (it->sub)
            snprintf(buf, cap, "%s %d/%d %s", er->etype, (int)it->id,
                     (int)it->sub, er->comp[it->comp]);
        else
            snprintf(buf, cap, "%s %d %s", er->etype, (int)it->id,
                     er->comp[it->comp]);
    } else if (kind == VK_IFACE && st->ngrid > 1) /* issue 17 */
        snprintf(buf, cap, "interface resultant %s %s about grid %d",
                 it->comp < 3 ? "force" : "moment", run_comp_names[it->comp],
                 st->if_ref_grid);
    else if (kind == VK_IFACE)
        snprintf(buf, cap, "interface %s %s", it->comp < 3 ? "force"
                 : "moment", run_comp_names[it->comp]);
    else
        snprintf(buf, cap, "grid %d %s", (int)it->id, run_comp_names[it->comp]);
}

/* Summarise n items (sorted here) into a new vsum entry and its JSON (in
 * jcase, the case's object of the verify summary). */
static int vsum_add(run_state *st, int ev, const gm_bound_case_diag *cd,
                    int subcase, int kind, vitem *it, int n, int negligible,
                    json_t *jcase, gm_err *e)
{
    vsum *p = realloc(st->vs, (size_t)(st->nvs + 1) * sizeof *p);
    if (!p)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    st->vs = p;
    vsum *v = &st->vs[st->nvs++];
    memset(v, 0, sizeof *v);
    v->event = ev;
    v->subcase = subcase;
    v->kind = kind;
    v->cs = cd->cs;
    v->alpha = cd->alpha;
    v->n = n;
    v->negligible = negligible;
    v->min = v->median = v->max = NAN;
    qsort(it, (size_t)n, sizeof *it, vitem_cmp);
    for (int a = 0; a < n; a++)
        v->below += it[a].ratio < 1.0;
    if (n > 0) {
        v->min = it[0].ratio;
        v->median = it[n / 2].ratio; /* upper median for even n, as the
                                        q_s summary has always given it */
        v->max = it[n - 1].ratio;
    }
    v->nworst = n < VERIFY_NWORST ? n : VERIFY_NWORST;
    memcpy(v->worst, it, (size_t)v->nworst * sizeof *it);
    if (n > 0) {
        v->all = malloc((size_t)n * sizeof *it);
        if (!v->all)
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        memcpy(v->all, it, (size_t)n * sizeof *it);
    }
    if (kind == VK_QS)
        return GMSS_OK; /* its JSON keeps the layout of the first version */
    json_t *jk = run_js_obj(st, jcase, run_vk_name[kind]);
    run_js_set(st, jk, "items", json_integer(n));
    run_js_set(st, jk, "below_1", json_integer(v->below));
    run_js_set(st, jk, "negligible", json_integer(negligible));
    if (n > 0) {
        run_js_set(st, jk, "min", run_js_num("%.4g", v->min));
        run_js_set(st, jk, "median", run_js_num("%.4g", v->median));
        run_js_set(st, jk, "max", run_js_num("%.4g", v->max));
        json_t *jw = run_js_arr(st, jk, "worst");
        for (int a = 0; a < v->nworst; a++) {
            char lab[96];
            run_vitem_label(st, kind, &it[a], lab, sizeof lab);
            json_t *o = run_js_add_obj(st, jw);
            run_js_set(st, o, "item", run_js_str(lab));
            run_js_set(st, o, "bound", run_js_num("%.6g", it[a].bound));
            run_js_set(st, o, "peak", run_js_num("%.6g", it[a].peak));
            run_js_set(st, o, "ratio", run_js_num("%.4g", it[a].ratio));
        }
    }
    return GMSS_OK;
}

/* The output rows of the exact transient: member-load components (linear
 * ones), then displacement and acceleration components of every point of
 * the spacecraft modeset.  Returns the row count; *Cx, *Ca p x (L+S)
 * (ld p), allocated here (NULL and 0 rows when the map would exceed
 * VERIFY_MAX_MAP: the caller warns). */
int run_verify_maps(const run_state *st, size_t *p_out, size_t *nmem,
                    double **Cx, double **Ca, gm_err *e)
{
    const gm_modeset *m = st->scm;
    size_t L = (size_t)st->rec.L, S = (size_t)st->S, N = L + S;
    size_t nm = 0;
    /* no modeset (a spacecraft from arrays, plugin/stages.c): the
       interface force rows only */
    int32_t nblk = m ? m->nelemres : 0;
    for (int32_t b = 0; b < nblk; b++)
        for (int32_t c = 0; c < m->elemres[b].ncomp; c++)
            if (bound_comp_nonlinear(m->elemres[b].comp[c]) == 0)
                nm += (size_t)m->elemres[b].nitem;
    size_t ng = m && gm_modeset_has_shapes(m) ? (size_t)m->npoint * 6 : 0;
    /* issue 16: the ni interface force rows last (issue 17: the 6
       resultant components with several grids) */
    size_t p = nm + 2 * ng + (size_t)run_iface_n(st);
    *p_out = 0;
    *nmem = nm;
    *Cx = *Ca = NULL;
    if (p == 0 || (double)p * (double)N > VERIFY_MAX_MAP)
        return GMSS_OK;
    *Cx = gm_calloc_array(p * N, sizeof(double));
    *Ca = gm_calloc_array(p * N, sizeof(double));
    if (!*Cx || !*Ca) {
        free(*Cx);
        free(*Ca);
        *Cx = *Ca = NULL;
        return gm_err_set(e, GMSS_E_NOMEM, "verification: out of memory for "
                          "the %zu x %zu output maps", p, N);
    }
    size_t r = 0, ni = (size_t)st->ni;
    /* the modal forces a row block at a time, held or streamed (issue 20:
       run_elem_rows, the same doubles) */
    double *F = nm > 0 ? gm_calloc_array(S * VERIFY_ROW_BLOCK, sizeof *F)
                       : NULL;
    if (nm > 0 && !F) {
        free(*Cx);
        free(*Ca);
        *Cx = *Ca = NULL;
        return gm_err_set(e, GMSS_E_NOMEM, "verification: out of memory");
    }
    for (int32_t b = 0; b < nblk; b++) {
        const gm_elemres *er = &m->elemres[b];
        size_t nrow = (size_t)er->nitem * (size_t)er->ncomp;
        const double *ltm =
            st->c->truncation && st->ltm_i ? st->ltm_i[b] : NULL;
        for (size_t row0 = 0; row0 < nrow; row0 += VERIFY_ROW_BLOCK) {
            size_t nb = nrow - row0 < VERIFY_ROW_BLOCK ? nrow - row0
                                                       : VERIFY_ROW_BLOCK;
            int s0 = run_elem_rows(st, b, row0, nb, F, e);
            if (s0) {
                free(F);
                free(*Cx);
                free(*Ca);
                *Cx = *Ca = NULL;
                return gm_err_prefix(e, "verification output map: ");
            }
            for (size_t row = row0; row < row0 + nb; row++) {
                int32_t c = (int32_t)(row % (size_t)er->ncomp);
                if (bound_comp_nonlinear(er->comp[c]) != 0)
                    continue;
                const double *Fr = F + (row - row0);
                for (size_t q = 0; q < S; q++) /* modal member force */
                    (*Cx)[r + p * (L + q)] = Fr[q * nb];
                /* with LTM_static the quasi-static part of the truncated
                   modes (mode acceleration): q_s'' + omega_s^2 q_s =
                   -m_si R_i'' gives -(LTM_static - sum_s C phi_s m_si /
                   omega_s^2) R_i'', R_i'' = Psi Q'' — the quantity the
                   corrected bound bounds (method §8) */
                for (size_t a = 0; ltm && a < ni; a++) {
                    double rl = ltm[row + nrow * a];
                    for (size_t q = 0; q < S; q++)
                        rl -= Fr[q * nb] * st->m_si_i[q + S * a] /
                              (st->omega_s[q] * st->omega_s[q]);
                    for (size_t l = 0; l < L; l++)
                        (*Ca)[r + p * l] -= rl * st->Psi_i[a + ni * l];
                }
                r++;
            }
        }
    }
    free(F);
    int absacc = st->c->truncation && st->phi_R_pt;
    const double *dtm = st->c->truncation ? st->dtm_i : NULL;
    for (size_t k = 0; k < ng; k++) {
        for (size_t q = 0; q < S; q++) {
            double ph = gm_shape_at(m, q * ng + k);
            (*Cx)[nm + k + p * (L + q)] = ph;       /* displacement */
            (*Ca)[nm + ng + k + p * (L + q)] = ph;  /* acceleration */
        }
        /* issue 16: with DTM_static the truncated modes' quasi-static
           displacement -(DTM_static - sum_s phi_s m_si / omega_s^2) R_i'' */
        for (size_t a = 0; dtm && a < ni; a++) {
            double rl = dtm[k * ni + a];
            for (size_t q = 0; q < S; q++)
                rl -= gm_shape_at(m, q * ng + k) * st->m_si_i[q + S * a] /
                      (st->omega_s[q] * st->omega_s[q]);
            for (size_t l = 0; l < L; l++)
                (*Ca)[nm + k + p * l] -= rl * st->Psi_i[a + ni * l];
        }
        /* rigid-body part of the absolute acceleration: phi_bR u_i'' with
           u_i'' = Psi Q'' (Psi 6 x L, zero rows outside the interface) */
        for (size_t l = 0; absacc && l < L; l++) {
            double v = 0;
            if (st->ngrid > 1) /* issue 17: [point][6][n_i], Psi n_i x L */
                for (size_t a = 0; a < ni; a++)
                    v += st->phi_R_i[k * ni + a] * st->Psi_i[a + ni * l];
            else
                for (int i = 0; i < 6; i++)
                    v += st->phi_R_pt[k * 6 + (size_t)i] *
                         st->rec.Psi[(size_t)i + 6 * l];
            (*Ca)[nm + ng + k + p * l] = v;
        }
    }
    /* issue 16: the interface force F_i = M_ii Psi Q'' + m_is q'' */
    gm_tr_coupled cp;
    memset(&cp, 0, sizeof cp);
    cp.S = S;
    cp.L = L;
    cp.ni = ni;
    cp.m_si = st->m_si_i;
    cp.ldmsi = S;
    cp.M_ii = st->M_ii_i;
    cp.Psi = st->Psi_i;
    cp.ldpsi = ni;
    /* issue 17: a multi-point interface, its resultant about if_ref_grid
       T^T (M_ii Psi Q'' + m_is q'') (T^T K_bb = 0, core/iface.h); without
       the grids' geometry no bounds (run_bound.c): the rows stay 0 and
       are not compared */
    int s = st->ngrid > 1
                ? (st->have_T_if ? iface_resultant_map(&cp, st->T_if, *Ca, p,
                                                       nm + 2 * ng, e)
                                 : GMSS_OK)
                : gm_tr_interface_force_map(&cp, *Ca, p, nm + 2 * ng, e);
    if (s) {
        free(*Cx);
        free(*Ca);
        *Cx = *Ca = NULL;
        return s;
    }
    *p_out = p;
    return GMSS_OK;
}

/* Issue 16: items whose bound is the response floor (run_bound.c
 * resp_apply) are the envelope of the same coupled transient this stage
 * integrates (alpha = 1 is it): their ratio is >= 1 by construction, no
 * independent check.  Counted in the JSON and said in the log.  Session
 * 12: the other items (ind: their bound is the rule's own, above the
 * floor) are the independent part of the comparison: "independent" in the
 * JSON, their count, how many below 1 and the smallest ratio. */
typedef struct vind {
    int n, below;
    double min;
} vind;

static void vind_add(vind *v, int floored, double r)
{
    if (floored)
        return;
    if (v->n == 0 || r < v->min)
        v->min = r;
    v->n++;
    v->below += r < 1.0;
}

static void verify_by_resp(run_state *st, json_t *jcase, int kind, int nby,
                           int n, const vind *ind)
{
    if (!st->resp_Y)
        return;
    json_t *jk = json_object_get(jcase, run_vk_name[kind]);
    if (jk) {
        run_js_set(st, jk, "set_by_response_floor", json_integer(nby));
        json_t *ji = run_js_obj(st, jk, "independent");
        run_js_set(st, ji, "items", json_integer(ind->n));
        run_js_set(st, ji, "below_1", json_integer(ind->below));
        if (ind->n > 0)
            run_js_set(st, ji, "min", run_js_num("%.4g", ind->min));
    }
    char tail[64] = "";
    if (ind->n > 0)
        snprintf(tail, sizeof tail, ", smallest ratio %.4g", ind->min);
    if (nby > 0)
        gm_logf(st->log, GMSS_LOG_NOTICE, "verification, event %s: %d of %d "
                "%s bounds are the response floor (the tuning envelope of "
                "this same coupled transient under both damping "
                "conventions): their ratios are >= 1 by construction, not "
                "an independent check (doc/bounds.md \"Response floor\", "
                "doc/verification.md); the other %d (the rule's own "
                "bound): %d below 1%s", st->ev->name, nby, n,
                run_vk_name[kind], ind->n, ind->below, tail);
}

/* Items of one case against the transient's peaks; JSON and vsum entries. */
static int verify_case_items(run_state *st, int ev, int k,
                             const gm_resultset *rs, size_t p, size_t nm,
                             const double *peak_y, json_t *jcase, gm_err *e)
{
    const gm_modeset *m = st->scm;
    const gm_bound_case_diag *cd = &st->diag.cd[k];
    size_t nif = (size_t)run_iface_n(st), ng = (p - nm - nif) / 2;
    vitem *it = gm_calloc_array(p > 0 ? p : 1, sizeof *it);
    double *gmax = gm_calloc_array(GM_MAX_COMPS, sizeof(double));
    if (!it || !gmax) {
        free(it);
        free(gmax);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    int s = GMSS_OK;
    /* member loads: rows in verify_maps order; bound blocks in the
       modeset's block order (bound.h) */
    if (nm > 0 && rs->nelemres == m->nelemres) {
        size_t r = 0;
        int n = 0, negl = 0, nby = 0;
        vind ind = {0, 0, 0};
        for (int32_t b = 0; b < m->nelemres; b++) {
            const gm_elemres *er = &m->elemres[b], *bb = &rs->elemres[b];
            int same = bb->nitem == er->nitem && bb->ncomp == er->ncomp;
            /* per component maxima of the peaks */
            for (int32_t c = 0; c < er->ncomp; c++)
                gmax[c] = 0;
            size_t r0 = r;
            for (int64_t i = 0; i < er->nitem; i++)
                for (int32_t c = 0; c < er->ncomp; c++)
                    if (bound_comp_nonlinear(er->comp[c]) == 0) {
                        gmax[c] = fmax(gmax[c], peak_y[r0]);
                        r0++;
                    }
            for (int64_t i = 0; i < er->nitem; i++)
                for (int32_t c = 0; c < er->ncomp; c++) {
                    if (bound_comp_nonlinear(er->comp[c]) != 0)
                        continue;
                    double ry = st->resp_Y ? st->resp_Y[r] : NAN;
                    double pk = peak_y[r++];
                    double bd = same ? bb->value[(size_t)i * bb->ncomp + c]
                                     : NAN;
                    if (!isfinite(bd))
                        continue;
                    if (!(pk > VERIFY_NEGLIGIBLE * gmax[c])) {
                        negl++;
                        continue;
                    }
                    nby += bd <= ry;
                    vind_add(&ind, bd <= ry, bd / pk);
                    it[n++] = (vitem){bd, pk, bd / pk, er->eid[i],
                                      er->sub[i], b, c};
                }
        }
        s = vsum_add(st, ev, cd, rs->subcase, VK_MEMBER, it, n, negl, jcase,
                     e);
        if (!s)
            verify_by_resp(st, jcase, VK_MEMBER, nby, n, &ind);
    }
    /* grid displacements and accelerations */
    for (int kind = VK_DISP; !s && kind <= VK_ACCEL && ng > 0; kind++) {
        int qty = kind == VK_DISP ? GM_QTY_DISPLACEMENT : GM_QTY_ACCELERATION;
        const gm_gridres *g = NULL;
        for (int32_t j = 0; j < rs->ngridres; j++)
            if (rs->gridres[j].quantity == qty)
                g = &rs->gridres[j];
        if (!g)
            continue;
        const double *pk = peak_y + nm + (kind == VK_ACCEL ? ng : 0);
        double cmax[6] = {0, 0, 0, 0, 0, 0};
        for (size_t q = 0; q < ng; q++)
            cmax[q % 6] = fmax(cmax[q % 6], pk[q]);
        int n = 0, negl = 0, nby = 0;
        vind ind = {0, 0, 0};
        const double *ry = st->resp_Y
                               ? st->resp_Y + nm + (kind == VK_ACCEL ? ng : 0)
                               : NULL;
        for (int32_t j = 0; j < g->npoint; j++) {
            int32_t pi = gm_modeset_point_index(m, g->point[j].id);
            if (pi < 0)
                continue;
            for (int c = 0; c < 6; c++) {
                double bd = g->value[(size_t)j * 6 + c];
                double y = pk[(size_t)pi * 6 + c];
                if (!isfinite(bd))
                    continue;
                if (!(y > VERIFY_NEGLIGIBLE * cmax[c])) {
                    negl++;
                    continue;
                }
                int fl = ry && bd <= ry[(size_t)pi * 6 + c];
                nby += fl;
                vind_add(&ind, fl, bd / y);
                it[n++] = (vitem){bd, y, bd / y, g->point[j].id, 0, 0, c};
            }
        }
        s = vsum_add(st, ev, cd, rs->subcase, kind, it, n, negl, jcase, e);
        if (!s)
            verify_by_resp(st, jcase, kind, nby, n, &ind);
    }
    /* issue 16: interface force and moment components; negligible below
       VERIFY_NEGLIGIBLE of the largest force (moment) peak */
    const double *row = NULL;
    for (int r = 0; st->iface && r < st->niface; r++)
        if ((int)st->iface[(size_t)r * RUN_IFACE_COLS] == rs->subcase)
            row = st->iface + (size_t)r * RUN_IFACE_COLS;
    if (!s && row) {
        const double *pk = peak_y + nm + 2 * ng;
        double fmx[2] = {0, 0};
        for (size_t a = 0; a < nif; a++) {
            int c = run_iface_comp(st, (int)a);
            fmx[c >= 3] = fmax(fmx[c >= 3], pk[a]);
        }
        int n = 0, negl = 0, nby = 0;
        vind ind = {0, 0, 0};
        for (size_t a = 0; a < nif; a++) {
            int c = run_iface_comp(st, (int)a);
            double bd = row[RUN_IFACE_BOUND + c];
            if (!isfinite(bd))
                continue;
            if (!(pk[a] > VERIFY_NEGLIGIBLE * fmx[c >= 3])) {
                negl++;
                continue;
            }
            int fl = st->resp_Y && bd <= st->resp_Y[nm + 2 * ng + a];
            nby += fl;
            vind_add(&ind, fl, bd / pk[a]);
            it[n++] = (vitem){bd, pk[a], bd / pk[a],
                              st->ngrid > 1 ? st->if_ref_grid : 0, 0, 0, c};
        }
        s = vsum_add(st, ev, cd, rs->subcase, VK_IFACE, it, n, negl, jcase,
                     e);
        if (!s)
            verify_by_resp(st, jcase, VK_IFACE, nby, n, &ind);
    }
    free(it);
    free(gmax);
    return s;
}

/* Issue 16: the spacecraft modes that matter.  A mode carries a share
 * max_i m_si^2 / M_ii(i,i) of the spacecraft's rigid mass in its most
 * participating interface direction (the effective mass [J-9] over the
 * rigid mass); the goal of issue 16 asks q_s >= 1 x the exact peak for
 * every mode at or above VERIFY_MASS_FRAC (0.5 %). */
#define VERIFY_MASS_FRAC 0.005

static double verify_mass_frac(const run_state *st, int s)
{
    double f = 0;
    for (int i = 0; i < st->ni; i++) {
        double m = st->m_si_i[(size_t)s + (size_t)st->S * i],
               M = st->M_ii_i[i + st->ni * i];
        if (M > 0)
            f = fmax(f, m * m / M);
    }
    return f;
}

/* Every compared item of event ev, all cases, to
 * BASENAME_EVENT_verify.csv: bound, exact coupled peak and ratio at full
 * precision (%.17g), the q_s rows with their mass share (above). */
static int verify_csv(run_state *st, int ev, gm_err *e)
{
    char suffix[96], final[2 * GM_ERR_MSG_MAX], tmp[2 * GM_ERR_MSG_MAX];
    snprintf(suffix, sizeof suffix, "_%s_verify.csv",
             st->c->events[ev].name);
    int s = run_out_path(st, suffix, final, sizeof final, e);
    if (!s)
        s = run_out_reserve(st, final, tmp, sizeof tmp, e);
    if (s)
        return s;
    gm_textout w;
    if ((s = gm_textout_open(&w, tmp, e)))
        return s;
    fprintf(w.fp, "event,subcase,form,lv_rule,sc_rule,tuning,alpha,kind,"
                  "item,id,sub,component,bound,exact_peak,ratio,"
                  "mode_hz,mass_share\n");
    for (int j = 0; j < st->nvs; j++) {
        const vsum *v = &st->vs[j];
        if (v->event != ev)
            continue;
        for (int a = 0; a < v->n && v->all; a++) {
            const vitem *it = &v->all[a];
            char lab[96], comp[GM_NAME_MAX + 8] = "";
            run_vitem_label(st, v->kind, it, lab, sizeof lab);
            if (v->kind == VK_MEMBER)
                snprintf(comp, sizeof comp, "%s",
                         st->scm->elemres[it->blk].comp[it->comp]);
            else if (v->kind != VK_QS)
                snprintf(comp, sizeof comp, "%s", run_comp_names[it->comp]);
            fprintf(w.fp, "%s,%d,%s,%s,%s,%s,%.17g,%s,\"%s\",%d,%d,%s,"
                          "%.17g,%.17g,%.17g,",
                    st->c->events[ev].name, v->subcase,
                    bound_form_name(v->cs.form),
                    bound_comb_name(v->cs.lv_rule),
                    bound_comb_name(v->cs.sc_rule),
                    bound_tune_name(v->cs.tune), v->alpha, run_vk_name[v->kind],
                    lab, (int)it->id, (int)it->sub, comp, it->bound,
                    it->peak, it->ratio);
            if (v->kind == VK_QS)
                fprintf(w.fp, "%.9g,%.9g\n", st->omega_s[it->blk] / TWO_PI,
                        verify_mass_frac(st, it->blk));
            else
                fprintf(w.fp, ",\n");
        }
    }
    return gm_textout_commit(&w, e);
}

/* The q_s ratios (it[n], ascending) of the modes carrying at least
 * VERIFY_MASS_FRAC of the spacecraft's mass: JSON "q_s_massive" and a log
 * line; returns how many of them are below 1. */
static int verify_massive(run_state *st, const gm_bound_case_diag *cd,
                          json_t *jcase, const ratio_item *it, int n)
{
    int m = 0, below = 0, first = -1, last = -1, mid = -1;
    for (int a = 0; a < n; a++)
        if (verify_mass_frac(st, it[a].s) >= VERIFY_MASS_FRAC) {
            m++;
            below += it[a].r < 1.0;
            if (first < 0)
                first = a;
            last = a;
        }
    for (int a = 0, k = 0; a < n && m > 0; a++) /* upper median */
        if (verify_mass_frac(st, it[a].s) >= VERIFY_MASS_FRAC && k++ == m / 2)
            mid = a;
    /* a mode whose bound is the massive-mode floor (massive.h) is the
       tuning envelope of this same coupled transient (alpha = 1 is it, bit
       for bit): its ratio is >= 1 by construction, so the comparison is no
       independent check of it (doc/bounds.md "Massive-mode floor") */
    const double *Qm = st->diag.Q_massive;
    int by_floor = 0;
    vind ind = {0, 0, 0}; /* the modes whose bound is the rule's own */
    for (int a = 0; a < n; a++)
        if (verify_mass_frac(st, it[a].s) >= VERIFY_MASS_FRAC) {
            int fl = Qm && cd->Q_s[it[a].s] <= Qm[it[a].s];
            by_floor += fl;
            vind_add(&ind, fl, it[a].r);
        }
    json_t *jm = run_js_obj(st, jcase, "q_s_massive");
    run_js_set(st, jm, "mass_share_min", run_js_num("%g", VERIFY_MASS_FRAC));
    run_js_set(st, jm, "modes", json_integer(m));
    run_js_set(st, jm, "below_1", json_integer(below));
    run_js_set(st, jm, "set_by_massive_floor", json_integer(by_floor));
    if (Qm) {
        json_t *ji = run_js_obj(st, jm, "independent");
        run_js_set(st, ji, "modes", json_integer(ind.n));
        run_js_set(st, ji, "below_1", json_integer(ind.below));
        if (ind.n > 0)
            run_js_set(st, ji, "min", run_js_num("%.4g", ind.min));
    }
    if (m > 0) {
        run_js_set(st, jm, "min", run_js_num("%.4g", it[first].r));
        run_js_set(st, jm, "median", run_js_num("%.4g", it[mid].r));
        run_js_set(st, jm, "max", run_js_num("%.4g", it[last].r));
        json_t *jw = run_js_arr(st, jm, "worst");
        for (int a = 0, k = 0; a < n && k < VERIFY_NWORST; a++)
            if (verify_mass_frac(st, it[a].s) >= VERIFY_MASS_FRAC) {
                k++;
                json_t *o = run_js_add_obj(st, jw);
                run_js_set(st, o, "mode",
                           json_integer(st->scm->mode[it[a].s].id));
                run_js_set(st, o, "hz",
                           run_js_num("%.6g", st->omega_s[it[a].s] / TWO_PI));
                run_js_set(st, o, "mass_share",
                           run_js_num("%.4g", verify_mass_frac(st, it[a].s)));
                run_js_set(st, o, "ratio", run_js_num("%.4g", it[a].r));
            }
        gm_logf(st->log, GMSS_LOG_INFO,
                "  verify %s / LV %s / SC %s: q_s of the %d modes with >= "
                "%.1f %% of the spacecraft's mass: min %.3g (mode %d), "
                "median %.3g, max %.3g; %d below 1",
                bound_form_name(cd->cs.form), bound_comb_name(cd->cs.lv_rule),
                bound_comb_name(cd->cs.sc_rule), m, 100 * VERIFY_MASS_FRAC,
                it[first].r, st->scm->mode[it[first].s].id, it[mid].r,
                it[last].r, below);
        if (by_floor)
            gm_logf(st->log, GMSS_LOG_INFO,
                    "  verify: %d of these %d bounds are set by the "
                    "massive-mode floor, the tuning envelope of this same "
                    "coupled transient under both damping conventions: "
                    "their ratios are >= 1 by construction, not an "
                    "independent check (doc/verification.md); the other "
                    "%d (the rule's own bound): %d below 1",
                    by_floor, m, ind.n, ind.below);
    }
    return below;
}

void run_vpeaks_free(run_vpeaks *v)
{
    free(v->peak_q);
    free(v->vpeak);
    free(v->Om0);
    memset(v, 0, sizeof *v);
}

int run_verify_transient(run_state *st, run_vpeaks *v, gm_err *e)
{
    memset(v, 0, sizeof *v);
    const gm_recovery *r = &st->rec;
    int L = r->L, S = st->S, nt = st->nt;
    double *F_l = gm_calloc_array((size_t)L * nt, sizeof(double));
    v->peak_q = gm_calloc_array((size_t)S, sizeof(double));
    if (!F_l || !v->peak_q) {
        free(F_l);
        run_vpeaks_free(v);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    recover_forcing(r, nt, st->F_c, F_l); /* */
    /* conservatism of member loads, displacements, accelerations (issue 6):
       their exact peaks through output maps of the coupled coordinates */
    size_t vp = 0, vnm = 0;
    double *vCx = NULL, *vCa = NULL;
    int s = run_verify_maps(st, &vp, &vnm, &vCx, &vCa, e);
    if (!s && vp > 0 && !(v->vpeak = gm_calloc_array(vp, sizeof(double))))
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    if (s) {
        free(F_l);
        run_vpeaks_free(v);
        free(vCx);
        free(vCa);
        return s;
    }
    v->vp = vp;
    v->vnm = vnm;
    if (vp == 0 && st->scm &&
        (st->scm->nelemres > 0 || gm_modeset_has_shapes(st->scm)))
        gm_logf(st->log, GMSS_LOG_WARNING,
                "verification: member loads and grid responses not compared "
                "(the output map would exceed %.0f values); q_s only",
                VERIFY_MAX_MAP);
    gm_tr_outputs phys;
    memset(&phys, 0, sizeof phys);
    phys.p = vp;
    phys.Cx = vCx;
    phys.Ca = vCa;
    phys.ldc = vp;
    phys.peak_y = v->vpeak;
    gm_tr_coupled *cp = &v->cp;
    memset(cp, 0, sizeof *cp);
    cp->S = (size_t)S;
    cp->L = (size_t)L;
    cp->ni = (size_t)st->ni;
    cp->omega_s = st->omega_s;
    cp->xi_s = st->xi_s;
    cp->m_si = st->m_si_i;
    cp->ldmsi = (size_t)S;
    cp->M_ii = st->M_ii_i;
    cp->Omega_l = r->Omega;
    cp->xi_l = r->xi;
    cp->Psi = st->Psi_i;
    cp->ldpsi = (size_t)st->ni;
    cp->M0 = st->c->m0 == JOB_M0_ZERO ? NULL : st->M0_i;
    cp->K_bb = st->K_bbs; /* issue 17: a multi-point interface */
    cp->K0 = st->K0;
    s = run_span_progress(st, "exact coupled transient", 0.0, e);
    /* issue 15: a quasi-static start begins in the coupled system's static
       equilibrium under F_l(0), the new spacecraft included */
    if (!s && st->start == GM_START_STATIC) {
        if (!(v->Om0 = gm_calloc_array((size_t)L, sizeof(double))))
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        else
            run_coupled_desc(st, v->Om0, cp);
    }
    if (!s)
        s = gm_tr_coupled_run(cp, st->dt, (size_t)nt, F_l, (size_t)L, NULL,
                              v->peak_q, NULL, NULL, v->peak_ni,
                              vp ? &phys : NULL, e);
    free(F_l);
    free(vCx);
    free(vCa);
    if (s) {
        run_vpeaks_free(v);
        return gm_err_prefix(e, "verification transient (event %s): ",
                             st->ev->name);
    }
    return GMSS_OK;
}

int run_stage_verify(run_state *st, gm_err *e)
{
    int S = st->S, L = st->rec.L, nt = st->nt;
    run_vpeaks vk;
    int s = run_verify_transient(st, &vk, e);
    if (s)
        return s;
    double *peak_q = vk.peak_q, *vpeak = vk.vpeak, *Om0 = vk.Om0;
    const double *peak_ni = vk.peak_ni;
    size_t vp = vk.vp, vnm = vk.vnm;
    gm_tr_coupled cp = vk.cp;
    double peak_Ri[RUN_MAX_NI] = {0};
    for (int a = 0; a < st->ni; a++) /* n6 components, zero outside i */
        peak_Ri[st->icomp[a]] = peak_ni[a];
    ratio_item *it = gm_calloc_array((size_t)S, sizeof(ratio_item));
    if (!it) {
        run_vpeaks_free(&vk);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    int ev_index = (int)(st->ev - st->c->events);
    gm_logf(st->log, GMSS_LOG_INFO,
            "exact coupled transient (%d LV + %d spacecraft modes, %d "
            "steps, from %s): interface acceleration peaks T1..R3 %.4g "
            "%.4g %.4g %.4g %.4g %.4g",
            L, S, nt,
            st->start == GM_START_STATIC
                ? "the static equilibrium under the initial loads"
                : "rest",
            peak_Ri[0], peak_Ri[1], peak_Ri[2], peak_Ri[3],
            peak_Ri[4], peak_Ri[5]);
    json_t *jv = run_js_obj(st, st->jev, "verify");
    run_js_set(st, jv, "start", run_js_str(recover_start_name(st->start)));
    run_js_set(st, jv, "interface_accel_peak",
               run_js_nums("%.6g", peak_Ri, st->n6));
    if (st->ngrid > 1) { /* issue 17: per grid, the DOFs by name */
        char dn[32];
        json_t *jd = run_js_arr(st, jv, "interface_dofs");
        for (int a = 0; a < st->ni; a++)
            run_js_add(st, jd, run_js_str(run_dof_name(st, a, dn, sizeof dn)));
        char lb[2048];
        size_t n = 0;
        for (int a = 0; a < st->ni && n < sizeof lb; a++)
            n += (size_t)snprintf(lb + n, sizeof lb - n, "%s%s %.4g",
                                  a ? ", " : "",
                                  run_dof_name(st, a, dn, sizeof dn),
                                  peak_ni[a]);
        gm_logf(st->log, GMSS_LOG_INFO, "exact coupled transient, event %s: "
                "interface acceleration peaks per grid: %s", st->ev->name,
                lb);
    }
    if (st->start == GM_START_STATIC)
        gm_logf(st->log, GMSS_LOG_WARNING, "event %s: the Chen-Garba-Wada "
                "reduced transient (core/cgw) starts from rest: for this "
                "event, which starts from a quasi-static state, its "
                "interface accelerations are not comparable (the exact "
                "coupled transient above starts in the static equilibrium)",
                st->ev->name);
    s = run_span_progress(st, "reduced transient (CGW)", 0.6, e);
    if (!s && st->ngrid > 1)
        gm_logf(st->log, GMSS_LOG_NOTICE, "event %s: no Chen-Garba-Wada "
                "reduced transient for a multi-point interface (its "
                "equations have no boundary stiffness K_bb)", st->ev->name);
    else if (!s)
        s = verify_cgw(st, &cp, peak_Ri, jv, e);
    free(Om0); /* cp.Omega_l of a static start: used up to here */
    if (s) {
        free(peak_q);
        free(it);
        free(vpeak);
        return s;
    }
    json_t *jcases = run_js_arr(st, jv, "cases");
    const gm_bound_diag *d = &st->diag;
    for (int k = 0; k < d->ncase; k++) {
        const gm_bound_case_diag *cd = &d->cd[k];
        int n = 0;
        run_span_progress(st, "comparing", 0.8 + 0.2 * k / d->ncase, e);
        for (int q = 0; q < S; q++)
            if (peak_q[q] > 0) {
                it[n].r = cd->Q_s[q] / peak_q[q];
                it[n].s = q;
                n++;
            }
        qsort(it, (size_t)n, sizeof *it, ratio_cmp);
        int below = 0;
        for (int a = 0; a < n; a++)
            below += it[a].r < 1.0;
        json_t *jk = run_js_add_obj(st, jcases);
        run_js_set(st, jk, "form", run_js_str(bound_form_name(cd->cs.form)));
        run_js_set(st, jk, "lv", run_js_str(bound_comb_name(cd->cs.lv_rule)));
        run_js_set(st, jk, "sc", run_js_str(bound_comb_name(cd->cs.sc_rule)));
        run_js_set(st, jk, "tuning", run_js_str(bound_tune_name(cd->cs.tune)));
        run_js_set(st, jk, "modes", json_integer(n));
        run_js_set(st, jk, "below_1", json_integer(below));
        if (n > 0) {
            run_js_set(st, jk, "min", run_js_num("%.4g", it[0].r));
            run_js_set(st, jk, "median", run_js_num("%.4g", it[n / 2].r));
            run_js_set(st, jk, "max", run_js_num("%.4g", it[n - 1].r));
            json_t *jw = run_js_arr(st, jk, "worst");
            for (int a = 0; a < n && a < 20; a++) {
                json_t *o = run_js_add_obj(st, jw);
                run_js_set(st, o, "mode",
                           json_integer(st->scm->mode[it[a].s].id));
                run_js_set(st, o, "hz",
                           run_js_num("%.6g", st->omega_s[it[a].s] / TWO_PI));
                run_js_set(st, o, "ratio", run_js_num("%.4g", it[a].r));
            }
            verify_massive(st, cd, jk, it, n);
            gm_logf(st->log, GMSS_LOG_INFO,
                    "  verify %s / LV %s / SC %s: bound / exact coupled "
                    "transient peak of q_s: min %.3g (mode %d), median "
                    "%.3g, max %.3g; %d of %d modes below 1",
                    bound_form_name(cd->cs.form),
                    bound_comb_name(cd->cs.lv_rule),
                    bound_comb_name(cd->cs.sc_rule), it[0].r,
                    st->scm->mode[it[0].s].id, it[n / 2].r, it[n - 1].r,
                    below, n);
        }
        /* issue 6: every bounded quantity of the case */
        const gm_resultset *rs =
            st->res.nset >= d->ncase ? &st->res.set[st->res.nset - d->ncase + k]
                                     : NULL;
        int j0 = st->nvs;
        vitem *vq = gm_calloc_array((size_t)S, sizeof *vq);
        if (!vq)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        for (int a = 0; !s && a < n; a++)
            vq[a] = (vitem){cd->Q_s[it[a].s], peak_q[it[a].s], it[a].r,
                            st->scm->mode[it[a].s].id, 0, it[a].s, 0};
        if (!s)
            s = vsum_add(st, ev_index, cd, rs ? rs->subcase : 0, VK_QS, vq,
                         n, S - n, jk, e);
        free(vq);
        if (!s && rs && vp > 0)
            s = verify_case_items(st, ev_index, k, rs, vp, vnm, vpeak, jk,
                                  e);
        if (!s)
            for (int j = j0; j < st->nvs; j++)
                if (st->vs[j].kind != VK_QS && st->vs[j].n > 0)
                    gm_logf(st->log, GMSS_LOG_INFO,
                            "  verify %s / LV %s / SC %s: %s: min %.3g, "
                            "median %.3g, max %.3g; %d of %d below 1",
                            bound_form_name(cd->cs.form),
                            bound_comb_name(cd->cs.lv_rule),
                            bound_comb_name(cd->cs.sc_rule),
                            run_vk_name[st->vs[j].kind], st->vs[j].min,
                            st->vs[j].median, st->vs[j].max, st->vs[j].below,
                            st->vs[j].n);
        if (s)
            break;
    }
    free(peak_q);
    free(it);
    free(vpeak);
    if (!s)
        s = verify_csv(st, ev_index, e);
    return s;
}
