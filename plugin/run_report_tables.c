/* run_report_tables.c — the report's conservatism and largest-response
 * tables.  Split from run.c: the run's state and the functions these files
 * share are in run_priv.h. */
#include "run_priv.h"

/* Name of the term in pair-matrix column l (bound.h: the rigid-body
 * subspace and each degenerate cluster are one term): "rigid body",
 * "<prefix>7+8 (4.29 Hz, degenerate)" or "<prefix>l (f Hz)". */
void run_lv_term_name(const run_state *st, int l, const char *prefix,
                      char *buf, size_t cap)
{
    const gm_bound_diag *d = &st->diag;
    if (l == d->rigid_col) {
        snprintf(buf, cap, "rigid body");
        return;
    }
    int n = 0;
    size_t k = (size_t)snprintf(buf, cap, "%s", prefix);
    for (int j = 0; j < d->L && k < cap; j++)
        if (d->term_col[j] == l)
            k += (size_t)snprintf(buf + k, cap - k, "%s%d", n++ ? "+" : "",
                                  j + 1);
    if (k < cap)
        snprintf(buf + k, cap - k, " (%.4g Hz%s)", st->rec.Omega[l] / TWO_PI,
                 n > 1 ? ", degenerate" : "");
}

/* "<prefix>l (f Hz), share %" of spacecraft mode s's dominant LV term
 * (§10; "rigid body, share %" for the rigid-body subspace), or "-" when
 * s < 0 or it has none. */
void run_dominant_lv_text(const run_state *st,
                          const gm_bound_case_diag *cd, int s,
                          const char *prefix, char *buf, size_t cap)
{
    int l = s >= 0 ? cd->dom_l[s * GM_BOUND_NDOM] : -1;
    if (l >= 0) {
        char nm[96];
        run_lv_term_name(st, l, prefix, nm, sizeof nm);
        snprintf(buf, cap, "%s, %.0f %%", nm,
                 100 * cd->dom_frac[s * GM_BOUND_NDOM]);
    } else
        snprintf(buf, cap, "-");
}

/* "paper / LV rss / SC abs / global 1.035": a bound case and its design
 * alpha, as the report's tables name it. */
static void case_label(const gm_bound_case *cs, double alpha, char *buf,
                       size_t cap)
{
    snprintf(buf, cap, "%s / LV %s / SC %s / %s %.4g",
             bound_form_name(cs->form), bound_comb_name(cs->lv_rule),
             bound_comb_name(cs->sc_rule), bound_tune_name(cs->tune), alpha);
}

/* cells of the conservatism tables (issue 6) */
typedef struct vs_rows {
    const run_state *st;
    int j0, nworst_of; /* worst table: the vsum entry, -1 for the summary */
    int rows[VK_N * VERIFY_NWORST][2]; /* (vsum index, item) */
} vs_rows;

static int vs_cell(void *user, size_t row, size_t col, char *buf, size_t cap)
{
    const vs_rows *vr = user;
    const run_state *st = vr->st;
    if (vr->nworst_of < 0) {
        const vsum *v = &st->vs[row];
        switch (col) {
        case 0:
            snprintf(buf, cap, "%s", st->c->events[v->event].name);
            break;
        case 1:
            case_label(&v->cs, v->alpha, buf, cap);
            break;
        case 2: snprintf(buf, cap, "%s", run_vk_name[v->kind]); break;
        case 3: snprintf(buf, cap, "%d", v->n); break;
        case 4:
            snprintf(buf, cap, "%d", v->below);
            return v->below > 0 ? REPORT_CELL_BAD : 0;
        case 5:
            snprintf(buf, cap, "%.4g", v->min);
            return v->n > 0 && v->min < 1 ? REPORT_CELL_BAD : 0;
        case 6: snprintf(buf, cap, "%.4g", v->median); break;
        case 7: snprintf(buf, cap, "%.4g", v->max); break;
        default:
            if (v->nworst > 0)
                run_vitem_label(st, v->kind, &v->worst[0], buf, cap);
            else
                snprintf(buf, cap, "-");
        }
        return 0;
    }
    const vsum *v = &st->vs[vr->rows[row][0]];
    const vitem *it = &v->worst[vr->rows[row][1]];
    switch (col) {
    case 0: snprintf(buf, cap, "%s", run_vk_name[v->kind]); break;
    case 1: run_vitem_label(st, v->kind, it, buf, cap); break;
    case 2: snprintf(buf, cap, "%.5g", it->bound); break;
    case 3: snprintf(buf, cap, "%.5g", it->peak); break;
    default:
        snprintf(buf, cap, "%.4g", it->ratio);
        return it->ratio < 1 ? REPORT_CELL_BAD : 0; /* not a bound */
    }
    return 0;
}

int run_report_conservatism(gm_report *r, run_state *st, gm_err *e)
{
    int s = report_section(r, "Conservatism: bound / exact coupled transient "
                           "peak", e);
    /* every ratio below 1 is not a bound: counted in the warnings at the
       top and red in the tables below (issue 19) */
    long nbelow = 0, ncmp = 0;
    int nrows = 0;
    for (int j = 0; j < st->nvs; j++) {
        nbelow += st->vs[j].below;
        ncmp += st->vs[j].n;
        nrows += st->vs[j].below > 0;
    }
    if (!s && nbelow > 0) {
        char w[320];
        snprintf(w, sizeof w, "%ld of %ld compared items have bound / exact "
                 "peak < 1: NOT bounds (in %d case-quantity rows; shown in "
                 "red in the conservatism tables)", nbelow, ncmp, nrows);
        s = report_warning(r, w, e);
    }
    char acc[320];
    if (st->phi_R_src)
        snprintf(acc, sizeof acc, "accelerations phi_R Psi Q'' + sum_s "
                 "phi_bs q_s''(t), absolute like the bounds (the rigid-body "
                 "motion phi_R from %s, so the bounds carry the truncation "
                 "correction of method section 8)", st->phi_R_src);
    else
        snprintf(acc, sizeof acc, "accelerations sum_s phi_bs q_s''(t), "
                 "relative to the interface like the bounds (no truncation "
                 "data in the run: the spacecraft file has no grid geometry "
                 "and no K/M was given)");
    char para[2400];
    snprintf(para, sizeof para,
        "For every bounded quantity, the bound over the peak of the same "
        "quantity in the exact coupled transient of the new spacecraft on the "
        "recovered LV (method section 9, no small-mass approximation, exact "
        "first-order-hold integration, same forcing): spacecraft modal "
        "coordinates q_s; member-load components sum_s (C_ab phi_bs) q_s(t) "
        "over the kept modes%s; grid displacements sum_s phi_bs q_s(t) relative "
        "to the interface%s; %s; the interface force and moment M_ii Rdd_i(t) + "
        "sum_s m_is qdd_s(t).  A ratio below 1 means the bound is NOT a bound "
        "for that item.  Items whose exact peak is below 1e-9 of the largest "
        "of their kind and component are left out as negligible; components "
        "without a bound (non-linear, labels) are not counted.  The median is "
        "the upper one for even counts.",
        st->ltm_i && st->c->truncation
            ? " minus (LTM_static - sum_s C_ab phi_bs m_si / omega_s^2) "
              "Psi Q''(t), the quasi-static part of the truncated modes "
              "(LTM_static from [inputs] spacecraft_ltm, so the bounds carry "
              "the member-load truncation correction of method section 8)"
            : "",
        !(st->dtm_i && st->c->truncation) ? ""
        : st->c->spacecraft_ltm
            ? " minus (DTM_static - sum_s phi_bs m_si / omega_s^2) Psi "
              "Q''(t) (DTM_static from the displacements of [inputs] "
              "spacecraft_ltm)"
            : " minus (DTM_static - sum_s phi_bs m_si / omega_s^2) Psi "
              "Q''(t) (DTM_static = K_oo^-1 M phi_R from the spacecraft's K "
              "and M, a multi-point interface)",
        acc);
    if (!s)
        s = report_paragraph(r, para, e);
    vs_rows *vr = calloc(1, sizeof *vr);
    if (!s && !vr)
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    if (!s) {
        static const char *const head[9] = {
            "event", "case", "quantity", "items", "below 1", "min (1)",
            "median (1)", "max (1)", "worst item"};
        vr->st = st;
        vr->nworst_of = -1;
        s = run_table_and_csv(r, st, "conservatism",
                              "bound / exact peak per case and quantity", 9,
                              head, (size_t)st->nvs, vs_cell, vr, e);
    }
    /* one table of the 20 worst items per quantity for every case */
    for (int j = 0; !s && j < st->nvs;) {
        int j1 = j + 1;
        while (j1 < st->nvs && st->vs[j1].event == st->vs[j].event &&
               st->vs[j1].subcase == st->vs[j].subcase &&
               st->vs[j1].kind > st->vs[j1 - 1].kind)
            j1++;
        size_t n = 0;
        for (int q = j; q < j1 && q < j + VK_N; q++)
            for (int w = 0; w < st->vs[q].nworst; w++) {
                vr->rows[n][0] = q;
                vr->rows[n][1] = w;
                n++;
            }
        vr->nworst_of = j;
        char cap[256];
        const vsum *v = &st->vs[j];
        snprintf(cap, sizeof cap, "20 lowest ratios per quantity: event %s, "
                 "%s / LV %s / SC %s / tuning %s", st->c->events[v->event].name,
                 bound_form_name(v->cs.form), bound_comb_name(v->cs.lv_rule),
                 bound_comb_name(v->cs.sc_rule), bound_tune_name(v->cs.tune));
        static const char *const head2[5] = {
            "quantity", "item", "bound (units of the quantity)",
            "exact peak (same units)", "ratio (1)"};
        if (n > 0)
            s = report_table_fn(r, cap, 5, head2, n, vs_cell, vr, e);
        j = j1;
    }
    free(vr);
    return s;
}

/* ---- report: the largest response bounds and the pairs behind them ----
 * For the last event's cases: the REPORT_TOP largest member-load (force),
 * stress, displacement and acceleration bounds over every case, each with
 * the spacecraft mode whose term |T_s| Q_s carries most of it (its share
 * of sum_s |T_s| Q_s, or of the squares under the SC RSS rule) and that
 * mode's dominant LV mode (share of Q_s^2, §10).  T_s is the modal value
 * the bound combines: the member result of mode s, phi_s, omega_s^2 phi_s. */
#define REPORT_TOP 10
enum { RT_FORCE, RT_STRESS, RT_DISP, RT_ACC, RT_N };
static const char *const rt_title[RT_N] = {
    "Largest member-load bounds", "Largest stress bounds",
    "Largest displacement bounds", "Largest acceleration bounds"};

typedef struct rtop {
    double bound;
    int set;      /* index into st->res.set */
    int ccase;    /* index into st->diag.cd */
    int blk;      /* elemres block (members) */
    int64_t row;  /* item (members) or point (grids) */
    int comp;
    int qbest;    /* spacecraft mode with the largest term (-1 none) */
    double share; /* its share of the sum of terms (or of squares) */
} rtop;

typedef struct rtop_rows {
    const run_state *st;
    int kind;
    int n;
    rtop top[REPORT_TOP];
} rtop_rows;

static void rtop_offer(rtop_rows *t, const rtop *c)
{
    if (!(c->bound > 0) || !isfinite(c->bound))
        return;
    if (t->n == REPORT_TOP && c->bound <= t->top[REPORT_TOP - 1].bound)
        return;
    int k = t->n < REPORT_TOP ? t->n++ : REPORT_TOP - 1;
    while (k > 0 && t->top[k - 1].bound < c->bound) {
        t->top[k] = t->top[k - 1];
        k--;
    }
    t->top[k] = *c;
}

/* modal value T_s of a ranked quantity */
static double rtop_T(const run_state *st, int kind, const rtop *t, int q)
{
    const gm_modeset *m = st->scm;
    if (kind == RT_FORCE || kind == RT_STRESS) {
        const gm_elemres *er = &m->elemres[t->blk];
        size_t nrow = (size_t)er->nitem * (size_t)er->ncomp;
        return gm_elemres_at(er, (size_t)q * nrow
                                     + (size_t)t->row * (size_t)er->ncomp
                                     + (size_t)t->comp);
    }
    double ph = gm_shape_at(m, ((size_t)q * (size_t)m->npoint
                                + (size_t)t->row) * 6 + (size_t)t->comp);
    return kind == RT_ACC ? st->omega_s[q] * st->omega_s[q] * ph : ph;
}

static int rtop_cell(void *user, size_t row, size_t col, char *buf,
                     size_t cap)
{
    const rtop_rows *rr = user;
    const run_state *st = rr->st;
    const rtop *t = &rr->top[row];
    const gm_bound_case_diag *cd = &st->diag.cd[t->ccase];
    int qbest = t->qbest;
    switch (col) {
    case 0:
        case_label(&cd->cs, cd->alpha, buf, cap);
        break;
    case 1:
        if (rr->kind == RT_FORCE || rr->kind == RT_STRESS) {
            const gm_elemres *er =
                &st->res.set[t->set].elemres[t->blk];
            if (er->sub && er->sub[t->row])
                snprintf(buf, cap, "%s %d/%d %s", er->etype,
                         (int)er->eid[t->row], (int)er->sub[t->row],
                         er->comp[t->comp]);
            else
                snprintf(buf, cap, "%s %d %s", er->etype,
                         (int)er->eid[t->row], er->comp[t->comp]);
        } else
            snprintf(buf, cap, "grid %d %s",
                     (int)st->scm->point[t->row].id, run_comp_names[t->comp]);
        break;
    case 2:
        snprintf(buf, cap, "%.5g", t->bound);
        break;
    case 3:
        if (qbest >= 0)
            snprintf(buf, cap, "%d (%.4g Hz), %.0f %%", qbest + 1,
                     st->omega_s[qbest] / TWO_PI, 100 * t->share);
        else /* no mode moves it: the interface (truncation) term alone */
            snprintf(buf, cap, "none (interface term)");
        break;
    default:
        run_dominant_lv_text(st, cd, qbest, "", buf, cap);
    }
    return 0;
}

/* The S x S correlation matrix (row-major = column-major: symmetric) of
 * SC rule CQC or DSC for the spacecraft modes, as the bound builds it
 * (core/bound.c corr_matrix: bound_rho_cqc / bound_rho_dsc on omega_s,
 * xi_s and the DSC duration the bound used), or NULL out of memory. */
static double *report_rho(const run_state *st, gm_bound_comb rule)
{
    size_t S = (size_t)st->S;
    double *R = gm_calloc_array(S > 0 ? S * S : 1, sizeof *R);
    if (!R)
        return NULL;
    const double *w = st->omega_s, *x = st->xi_s;
    for (size_t i = 0; i < S; i++) {
        R[i + S * i] = 1;
        for (size_t j = i + 1; j < S; j++)
            R[i + S * j] = R[j + S * i] =
                rule == GM_COMB_CQC
                    ? bound_rho_cqc(w[i], x[i], w[j], x[j])
                    : bound_rho_dsc(w[i], x[i], w[j], x[j],
                                    st->diag.dsc_duration);
    }
    return R;
}

/* The dominance share of the spacecraft mode that carries most of a bound
 * combined from the S terms r_q = |T_q| Q_q (*qbest that mode, -1 when
 * every term is 0).  Each mode's share of the combined quantity:
 *   ABS          r_q / sum_p r_p
 *   RSS          r_q^2 / sum_p r_p^2
 *   CQC / DSC    r_q sum_p rho_qp r_p / sum_q sum_p rho_qp r_q r_p
 * the last being mode q's row of the double sum R^2 (its own term rho_qq
 * r_q^2 = r_q^2 and half of every cross term it takes part in).  The
 * shares of all modes add up to 1 under every rule, and the CQC / DSC
 * share is the ABS share when every rho = 1 and the RSS share when rho = I
 * (the two limits of the double sum, core/bound.h).  Before session 11
 * CQC / DSC rows were given the ABS share (doc/report.md). */
static double report_dominance(int S, const double *r, int squares,
                               const double *rho, int *qbest)
{
    double sum = 0, best = 0;
    *qbest = -1;
    for (int q = 0; q < S; q++) {
        double part = r[q];
        if (rho) {
            double row = 0;
            const double *col = rho + (size_t)S * (size_t)q;
            for (int p = 0; p < S && r[q] > 0; p++)
                row += col[p] * r[p];
            part = r[q] * row;
        } else if (squares)
            part = r[q] * r[q];
        sum += part;
        if (part > best) {
            best = part;
            *qbest = q;
        }
    }
    return sum > 0 ? best / sum : 0;
}

int run_report_top_responses(gm_report *r, run_state *st, gm_err *e)
{
    const gm_bound_diag *d = &st->diag;
    const gm_modeset *m = st->scm;
    int set0 = st->res.nset - d->ncase;
    if (!m || d->ncase < 1 || set0 < 0)
        return GMSS_OK;
    rtop_rows *rr = calloc(RT_N, sizeof *rr);
    if (!rr)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int k = 0; k < RT_N; k++) {
        rr[k].st = st;
        rr[k].kind = k;
    }
    for (int cc = 0; cc < d->ncase; cc++) {
        const gm_resultset *rs = &st->res.set[set0 + cc];
        for (int b = 0; b < rs->nelemres && b < m->nelemres; b++) {
            const gm_elemres *er = &rs->elemres[b];
            const gm_elemres *mr = &m->elemres[b];
            if (er->nitem != mr->nitem || er->ncomp != mr->ncomp
                || strcmp(er->etype, mr->etype) != 0)
                continue; /* not the block it was bound from */
            int kind = er->kind == GM_RES_FORCE    ? RT_FORCE
                       : er->kind == GM_RES_STRESS ? RT_STRESS : -1;
            if (kind < 0)
                continue;
            for (int c = 0; c < er->ncomp; c++) {
                if (bound_comp_nonlinear(er->comp[c]))
                    continue;
                for (int64_t it = 0; it < er->nitem; it++) {
                    rtop t = {er->value[it * er->ncomp + c], set0 + cc, cc,
                              b, it, c, -1, 0};
                    rtop_offer(&rr[kind], &t);
                }
            }
        }
        for (int g = 0; g < rs->ngridres && gm_modeset_has_shapes(m); g++) {
            const gm_gridres *gr = &rs->gridres[g];
            int kind = gr->quantity == GM_QTY_DISPLACEMENT   ? RT_DISP
                       : gr->quantity == GM_QTY_ACCELERATION ? RT_ACC : -1;
            if (kind < 0)
                continue;
            for (int32_t p = 0; p < gr->npoint; p++) {
                int32_t ix = gm_modeset_point_index(m, gr->point[p].id);
                if (ix < 0)
                    continue;
                for (int c = 0; c < 6; c++) {
                    rtop t = {gr->value[(size_t)p * 6 + c], set0 + cc, cc,
                              -1, ix, c, -1, 0};
                    rtop_offer(&rr[kind], &t);
                }
            }
        }
    }
    /* the spacecraft mode behind each ranked row, once per row */
    double *term = calloc((size_t)(st->S > 0 ? st->S : 1), sizeof *term);
    double *rho[2] = {NULL, NULL}; /* CQC, DSC: S x S, built when used */
    int s = term ? GMSS_OK : gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int k = 0; k < RT_N && !s; k++)
        for (int i = 0; i < rr[k].n && !s; i++) {
            rtop *t = &rr[k].top[i];
            const gm_bound_case_diag *cd = &d->cd[t->ccase];
            if ((k == RT_FORCE || k == RT_STRESS) &&
                !m->elemres[t->blk].value && !m->elemres[t->blk].value32) {
                /* issue 20: a streamed block's row, every mode at once */
                size_t nc = (size_t)m->elemres[t->blk].ncomp;
                s = run_elem_rows(st, t->blk, (size_t)t->row * nc +
                                  (size_t)t->comp, 1, term, e);
                for (int q = 0; q < st->S && !s; q++)
                    term[q] = fabs(term[q]) * cd->Q_s[q];
                if (s)
                    break;
            } else
                for (int q = 0; q < st->S; q++)
                    term[q] = fabs(rtop_T(st, k, t, q)) * cd->Q_s[q];
            gm_bound_comb rule = cd->cs.sc_rule;
            const double *R = NULL;
            if (rule == GM_COMB_CQC || rule == GM_COMB_DSC) {
                int w = rule == GM_COMB_DSC;
                if (!rho[w] && !(rho[w] = report_rho(st, rule))) {
                    s = gm_err_set(e, GMSS_E_NOMEM, "out of memory (%s "
                                   "correlation matrix of %d modes)",
                                   bound_comb_name(rule), st->S);
                    break;
                }
                R = rho[w];
            }
            t->share = report_dominance(st->S, term, rule == GM_COMB_RSS, R,
                                        &t->qbest);
        }
    free(term);
    free(rho[0]);
    free(rho[1]);
    char cap[768];
    snprintf(cap, sizeof cap, "Each row: the bound, the spacecraft mode s "
             "whose term |T_s| Q_s carries the largest share of it (of the "
             "sum of the terms; of their squares under the SC RSS rule; "
             "under CQC / DSC the mode's row of the double sum, "
             "|T_s| Q_s sum_r rho_sr |T_r| Q_r over the whole double sum; "
             "T_s is the mode's member result, phi_s or omega_s^2 phi_s), "
             "and the LV mode l with the largest share of that mode's "
             "Q_s^2.  Event %s, all %d cases; the full result sets are in "
             "the OP2, HDF5 and punch outputs.", st->ev ? st->ev->name : "",
             d->ncase);
    if (!s)
        s = report_section(r, "Largest response bounds and the pairs "
                           "behind them", e);
    if (!s)
        s = report_paragraph(r, cap, e);
    static const char *const rt_tag[RT_N] = {"top_member_loads",
                                             "top_stresses",
                                             "top_displacements",
                                             "top_accelerations"};
    for (int k = 0; k < RT_N && !s; k++) {
        if (rr[k].n == 0)
            continue;
        char bh[96];
        if (k == RT_FORCE)
            snprintf(bh, sizeof bh, "bound (%s; %s for moments)",
                     run_ulab(st, JOB_DIM_FORCE), run_ulab(st, JOB_DIM_MOMENT));
        else if (k == RT_STRESS)
            snprintf(bh, sizeof bh, "bound (%s)", run_ulab(st, JOB_DIM_STRESS));
        else if (k == RT_DISP)
            snprintf(bh, sizeof bh, "bound (%s; rad for R1..R3)",
                     run_ulab(st, JOB_DIM_LENGTH));
        else
            snprintf(bh, sizeof bh, "bound (%s; rad/s^2 for R1..R3)",
                     run_ulab(st, JOB_DIM_ACCELERATION));
        const char *const head[5] = {"case", "quantity", bh,
                                     "spacecraft mode s (share)",
                                     "LV mode l of that s (share)"};
        snprintf(cap, sizeof cap, "%s (top %d over the cases)", rt_title[k],
                 rr[k].n);
        s = run_table_and_csv(r, st, rt_tag[k], cap, 5, head, (size_t)rr[k].n,
                              rtop_cell, &rr[k], e);
    }
    free(rr);
    return s;
}

/* ---- report: interface force and moment bounds (issue 16) ---------------- */
typedef struct if_rows {
    const run_state *st;
    int n;
    int (*row)[2]; /* (iface row, component) */
} if_rows;

static int if_cell(void *user, size_t row, size_t col, char *buf, size_t cap)
{
    const if_rows *t = user;
    const run_state *st = t->st;
    const double *R = st->iface + (size_t)t->row[row][0] * RUN_IFACE_COLS;
    int c = t->row[row][1], sub = (int)R[0];
    const gm_resultset *rs = NULL;
    for (int32_t k = 0; k < st->res.nset; k++)
        if (st->res.set[k].subcase == sub)
            rs = &st->res.set[k];
    switch (col) {
    case 0: snprintf(buf, cap, "%s", st->c->events[(int)R[1]].name); break;
    case 1: snprintf(buf, cap, "%d: %s", sub, rs ? rs->subtitle : ""); break;
    case 2: snprintf(buf, cap, "%s %s", c < 3 ? "force" : "moment",
                     run_comp_names[c]); break;
    case 3: snprintf(buf, cap, "%.5g", R[RUN_IFACE_BOUND + c]); break;
    case 4: snprintf(buf, cap, "%.5g", R[RUN_IFACE_MODAL + c]); break;
    case 5: snprintf(buf, cap, "%.5g", R[RUN_IFACE_RES + c]); break;
    default: {
        /* bound / exact from gmss verify, when it ran */
        for (int j = 0; j < st->nvs; j++) {
            const vsum *v = &st->vs[j];
            if (v->kind != VK_IFACE || v->subcase != sub)
                continue;
            for (int w = 0; w < v->nworst; w++)
                if (v->worst[w].comp == c) {
                    snprintf(buf, cap, "%.4g", v->worst[w].ratio);
                    return v->worst[w].ratio < 1 ? REPORT_CELL_BAD : 0;
                }
        }
        snprintf(buf, cap, "-");
    }
    }
    return 0;
}

int run_report_interface(gm_report *r, run_state *st, gm_err *e)
{
    if (!st->iface || st->niface == 0)
        return GMSS_OK;
    if_rows tt = {st, 0, NULL}, *t = &tt;
    t->row = gm_calloc_array((size_t)st->niface * 6, sizeof *t->row);
    if (!t->row)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int q = 0; q < st->niface; q++)
        for (int a = 0; a < run_iface_n(st); a++) {
            int c = run_iface_comp(st, a); /* issue 17: the resultant's */
            if (isfinite(st->iface[(size_t)q * RUN_IFACE_COLS +
                                   RUN_IFACE_BOUND + c])) {
                t->row[t->n][0] = q;
                t->row[t->n][1] = c;
                t->n++;
            }
        }
    int s = report_section(r, "Interface force and moment bounds", e);
    if (!s)
        s = report_paragraph(r,
            "The force and moment the spacecraft exerts on the launch "
            "vehicle at the interface, in the interface frame (doc/bounds.md "
            "\"Interface force\"): from the spacecraft's Newton law F_i = "
            "M_ii Rdd_i + sum_s m_is qdd_s with the modal equations "
            "substituted, F_i = M_res Rdd_i - sum_s m_is (omega_s^2 q_s + 2 "
            "xi_s omega_s qd_s), bounded per component by the case's rule "
            "over spacecraft modes of |m_is| omega_s^2 sqrt(1 + 4 xi_s^2) "
            "Q_s (modal part) plus ||M_res Rdd_i|| (residual-mass part, the "
            "interface acceleration of the truncation corrections; 0 when "
            "every mode is kept).  Bounding M_ii Rdd_i and sum_s m_is qdd_s "
            "separately counts each mode's own mass twice.  The last column "
            "is bound / exact coupled-transient peak from gmss verify (red "
            "below 1: not a bound).", e);
    if (!s && st->ngrid > 1) { /* issue 17 */
        char para[400];
        snprintf(para, sizeof para, "Multi-point interface (%d grids): the "
                 "rows are the resultant force and moment about grid %d, "
                 "T^T F_b with T the interface DOFs' rigid-body motions about "
                 "it (the per-grid forces carry K_bb u_b, which the method "
                 "does not bound; doc/recovery.md).", st->ngrid,
                 st->if_ref_grid);
        s = report_paragraph(r, para, e);
    }
    static const char *const head[7] = {
        "event", "case (subcase: form / rules / tuning)", "component",
        "bound", "modal part", "residual-mass part",
        "bound / exact peak (1)"};
    if (!s)
        s = report_table_fn(r, "interface force (model force units) and "
                            "moment (force x length) bounds", 7, head,
                            (size_t)t->n, if_cell, t, e);
    free(t->row);
    return s;
}
