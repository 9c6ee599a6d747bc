/* run_spacecraft.c — the new spacecraft: K/M, rigid geometry, the OGPWG
 * check, load_spacecraft.  Split from run.c: the run's state and the
 * functions these files share are in run_priv.h. */
#include "run_priv.h"

#include "cbread.h"
#include "meff.h"

static int spacecraft_damping(run_state *st, gm_err *e);

/* ---- the new spacecraft ---------------------------------------------------- */

/* The one matrix of a K or M file (or the only one whose name starts
 * with `letter`). */
static int read_km(const char *path, const char *what, char letter,
                   gm_file *f, const gm_matrix **out, gm_err *e)
{
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_shapes = 0;
    o.want_elements = 0;
    int s = gm_read_any(path, &o, f, e);
    if (s)
        return gm_err_prefix(e, "%s: ", what);
    const gm_matrix *a = f->nmatrix == 1 ? &f->matrix[0] : NULL;
    for (int32_t k = 0; !a && k < f->nmatrix; k++)
        if (f->matrix[k].name[0] == letter) {
            if (a) {
                a = NULL;
                break;
            }
            a = &f->matrix[k];
        }
    if (!a)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s holds %d matrices (%s%s%s...): give a file "
                          "with one, or one whose name starts with %c",
                          what, path, f->nmatrix,
                          f->nmatrix > 0 ? f->matrix[0].name : "",
                          f->nmatrix > 1 ? ", " : "",
                          f->nmatrix > 1 ? f->matrix[1].name : "", letter);
    if (a->nrow != a->ncol || a->nrow < 7)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s: matrix %s is %d x %d (a square spacecraft "
                          "matrix with more DOFs than the interface is "
                          "needed)",
                          what, path, a->name, a->nrow, a->ncol);
    *out = a;
    return GMSS_OK;
}

/* Several grids (issue 17): the tables given with K and M (M_ii, m_si,
 * K_bb) are compared entry by entry, relative to the largest K/M entry;
 * above this a warning (the 0.1 % the run allows between two sources of
 * M_ii; a table written with 9 digits from the same model is ~1e-9). */
#define RUN_KM_TAB_TOL 1e-3

/* spacecraft_k / spacecraft_m: phi_R, M_ii and m_si from the matrices
 * (core/scmodal, CHOLMOD) with the mode shapes of the modes file (unit
 * modal mass by now) on the o-set; replace the tables' values, compared
 * with them when the tables give them.  DOF rows: the matrices' own labels
 * (punch DMIG), or — OP4 and OP2 matrices carry none — the modes file's
 * points in order, T1..R3 each.  Several grids (issue 17): the n_i
 * interface DOFs of interface_grids, also K_bb (into st->K_bbs) and
 * phi_R / DTM_static at every point in the [point][6][n_i] layout. */
static int spacecraft_km(run_state *st, const gm_modeset *m, gm_err *e)
{
    const gm_job *c = st->c;
    gm_file fk, fm;
    gm_file_init(&fk);
    gm_file_init(&fm);
    const gm_matrix *K = NULL, *M = NULL;
    int32_t *pt = NULL, *cp = NULL, *dcomp = NULL;
    double *phi = NULL, *xyz = NULL;
    gm_scmodal out;
    memset(&out, 0, sizeof out);
    int s = read_km(c->spacecraft_k, "spacecraft_k", 'K', &fk, &K, e);
    if (!s)
        s = read_km(c->spacecraft_m, "spacecraft_m", 'M', &fm, &M, e);
    if (s)
        goto done;
    int n = K->nrow, S = st->S;
    if (M->nrow != n) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "K (%s, %d DOFs) and M (%s, %d DOFs) differ in size",
                       c->spacecraft_k, n, c->spacecraft_m, M->nrow);
        goto done;
    }
    pt = gm_calloc_array((size_t)n, sizeof *pt);
    cp = gm_calloc_array((size_t)n, sizeof *cp);
    if (!pt || !cp) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    const gm_matrix *lab = K->row_grid ? K : (M->row_grid ? M : NULL);
    if (lab) {
        for (int r = 0; r < n; r++) {
            int gp = gm_modeset_point_index(m, lab->row_grid[r]);
            int q = lab->row_comp[r];
            if (gp < 0) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: matrix row %d is grid %d, which is "
                               "missing from the shapes in %s",
                               lab == K ? c->spacecraft_k : c->spacecraft_m,
                               r + 1, lab->row_grid[r], c->spacecraft_modes);
                goto done;
            }
            if (q < 1 || q > 6) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: matrix row %d: grid %d component %d (only "
                               "grid components 1..6 are supported)",
                               lab == K ? c->spacecraft_k : c->spacecraft_m,
                               r + 1, lab->row_grid[r], q);
                goto done;
            }
            pt[r] = gp;
            cp[r] = q - 1;
        }
    } else {
        if (n != 6 * m->npoint) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s holds %d DOFs without DOF labels, but the "
                           "shapes in %s have %d points (%d DOFs): an "
                           "unlabelled matrix's rows must be the modes "
                           "file's points in order, T1..R3 each",
                           c->spacecraft_k, n, c->spacecraft_modes,
                           m->npoint, 6 * m->npoint);
            goto done;
        }
        for (int r = 0; r < n; r++) {
            pt[r] = r / 6;
            cp[r] = r % 6;
        }
    }
    /* the interface DOFs: the grid's T1..R3 (one grid), or issue 17's
       n_i DOFs grid by grid (several: dof_grid / dof_comp) */
    int mp = st->ngrid > 1, nit = mp ? st->ni : 6;
    int32_t idof_i[RUN_MAX_NI];
    int pi = gm_modeset_point_index(m, c->interface_grid);
    for (int a = 0; a < nit; a++) {
        int g = mp ? st->dof_grid[a] : c->interface_grid;
        int q = mp ? st->dof_comp[a] : a;
        int pa = mp ? gm_modeset_point_index(m, g) : pi;
        idof_i[a] = -1;
        int nrow = 0;
        for (int r = 0; pa >= 0 && r < n; r++)
            if (pt[r] == pa && cp[r] == q && nrow++ == 0)
                idof_i[a] = r;
        if (nrow > 1) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "interface DOF %d of %d, grid %d component %s, is "
                           "%d rows of the matrices (each DOF once)",
                           a + 1, nit, g, run_comp_names[q], nrow);
            goto done;
        }
        if (idof_i[a] < 0) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "the matrices lack interface DOF %d of %d, grid "
                           "%d component %s%s",
                           a + 1, nit, g, run_comp_names[q],
                           pa < 0 ? " (the grid is missing from the shapes)"
                                  : "");
            goto done;
        }
    }
    /* o-set shapes, ascending DOF order (scmodal's idof_o) */
    int no = n - nit;
    phi = gm_calloc_array((size_t)no * S, sizeof *phi);
    if (!phi) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    for (int k = 0; k < S; k++) {
        int o = 0;
        for (int r = 0; r < n; r++) {
            int isi = 0;
            for (int q = 0; q < nit; q++)
                isi |= idof_i[q] == r;
            if (isi)
                continue;
            phi[o++ + (size_t)no * k] = gm_shape_at(
                m, ((size_t)k * m->npoint + (size_t)pt[r]) * 6 + (size_t)cp[r]);
        }
    }
    /* geometry for the determinacy check when the modes file has grids in
       the basic system */
    double ref[3] = {0, 0, 0};
    int geo = st->scf.ngrid > 0 && !mp; /* several grids: redundant */
    xyz = gm_calloc_array((size_t)n * 3, sizeof *xyz);
    dcomp = gm_calloc_array((size_t)n, sizeof *dcomp);
    for (int r = 0; geo && xyz && dcomp && r < n; r++) {
        const gm_grid *g = NULL;
        for (int32_t q = 0; q < st->scf.ngrid && !g; q++)
            if (st->scf.grid[q].id == m->point[pt[r]].id)
                g = &st->scf.grid[q];
        if (!g || g->cp != 0) {
            geo = 0;
            break;
        }
        memcpy(xyz + 3 * (size_t)r, g->x, sizeof g->x);
        dcomp[r] = cp[r] + 1;
        if (pt[r] == pi)
            memcpy(ref, g->x, sizeof ref);
    }
    gm_scm_input in;
    memset(&in, 0, sizeof in);
    in.K = K;
    in.M = M;
    in.ni = nit;
    in.idof_i = idof_i;
    in.accept_nondeterminate = mp; /* issue 17: K_bb carries it */
    if (geo && xyz && dcomp) {
        in.dof_xyz = xyz;
        in.dof_comp = dcomp;
        in.ref_xyz = ref;
    }
    in.S = S;
    in.phi_s = phi;
    in.ldphi = no;
    if ((s = scm_compute(&in, &out, e))) {
        gm_err_prefix(e, "K %s, M %s, shapes %s: ", c->spacecraft_k,
                      c->spacecraft_m, c->spacecraft_modes);
        goto done;
    }
    /* compare with the tables, then replace */
    double dM = 0, Mbig = 0, dm = 0, mbig = 0, dK = 0, Kbig = 0;
    for (int k = 0; k < nit * nit; k++) {
        dM = fmax(dM, fabs(out.M_ii[k] - st->M_ii[k]));
        Mbig = fmax(Mbig, fabs(out.M_ii[k]));
    }
    for (size_t k = 0; k < (size_t)S * nit; k++) {
        dm = fmax(dm, fabs(out.m_si[k] - st->m_si[k]));
        mbig = fmax(mbig, fabs(out.m_si[k]));
    }
    for (int k = 0; mp && k < nit * nit; k++) {
        if (st->K_bbs)
            dK = fmax(dK, fabs(out.K_bb[k] - st->K_bbs[k]));
        Kbig = fmax(Kbig, fabs(out.K_bb[k]));
    }
    double rM = st->have_tab_mass ? dM / fmax(Mbig, 1e-300) : NAN;
    double rm = st->have_tab_mpf ? dm / fmax(mbig, 1e-300) : NAN;
    double rK = mp && st->K_bbs ? dK / fmax(Kbig, 1e-300) : NAN;
    double mkm = run_iface_mass(st, out.M_ii), mtab = run_iface_mass(st, st->M_ii);
    if (st->have_tab_mass && mtab > 0 && fabs(mkm / mtab - 1) > 1e-3) {
        s = gm_err_set(e, GMSS_E_ARG,
                       "the mass from K and M (%.9g, %s) and from %s (%.9g) "
                       "differ by a factor %.6g: the decks do not match "
                       "(units or models)",
                       mkm, c->spacecraft_m, c->spacecraft_rigid_mass,
                       mtab, mkm / mtab);
        goto done;
    }
    /* issue 17: the tables of a multi-point interface given with K and M
       are compared entry by entry; above RUN_KM_TAB_TOL a warning */
    if (mp && (rM > RUN_KM_TAB_TOL || rm > RUN_KM_TAB_TOL ||
               rK > RUN_KM_TAB_TOL))
        gm_logf(st->log, GMSS_LOG_WARNING,
                "spacecraft from K and M (%s, %s) and the tables differ: "
                "M_ii %.3g (%s), m_si %.3g (%s), K_bb %.3g (%s) of the "
                "largest entry (tolerance %g; nan = no table): the K/M "
                "values are used; the decks may not match",
                c->spacecraft_k, c->spacecraft_m, rM,
                c->spacecraft_rigid_mass ? c->spacecraft_rigid_mass : "-", rm,
                c->spacecraft_table ? c->spacecraft_table : "-", rK,
                c->spacecraft_boundary_stiffness
                    ? c->spacecraft_boundary_stiffness : "-",
                RUN_KM_TAB_TOL);
    /* M_ii is n6 x n6 = nit x nit in either case */
    memcpy(st->M_ii, out.M_ii, (size_t)nit * nit * sizeof *st->M_ii);
    memcpy(st->m_si, out.m_si, (size_t)S * nit * sizeof *st->m_si);
    if (mp) {
        free(st->K_bbs);
        st->K_bbs = out.K_bb; /* n_i x n_i, symmetric */
        out.K_bb = NULL;
    }
    /* phi_R = -K_oo^-1 K_oi per point for the truncation corrections
       (method §1.1, §8): interface DOFs the identity; a point of the
       shapes with DOFs the matrices lack gets none (then the geometry is
       tried).  Layout [point][T1..R3][w]: w = 6 with one grid (the
       interface grid's T1..R3, packed to the chosen components later),
       w = n_i with several (issue 17: already the interface DOFs, the
       layout of gm_bound_sc.phi_R_pt; run_pack_interface copies it).
       Several grids also get DTM_static from u_static = K_oo^-1 M [phi_R;
       I] (method §1.4; 0 at the interface DOFs): the truncated modes'
       quasi-static displacement of the bound (issue 16's dtm_static). */
    size_t w = (size_t)(mp ? nit : 6);
    free(st->phi_R_pt);
    st->phi_R_pt = gm_calloc_array((size_t)m->npoint * 6 * w, sizeof(double));
    unsigned char *got = gm_calloc_array((size_t)m->npoint * 6, 1);
    double *dtm = mp ? gm_calloc_array((size_t)m->npoint * 6 * w,
                                       sizeof(double))
                     : NULL;
    if (!st->phi_R_pt || !got || (mp && !dtm)) {
        free(got);
        free(dtm);
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    for (int a = 0; a < nit; a++) {
        size_t k = (size_t)pt[idof_i[a]] * 6 + (size_t)cp[idof_i[a]];
        st->phi_R_pt[k * w + (size_t)a] = 1;
        got[k] = 1;
    }
    for (int o = 0; o < out.no; o++) {
        int r = out.idof_o[o];
        size_t k = (size_t)pt[r] * 6 + (size_t)cp[r];
        for (int a = 0; a < nit; a++) {
            st->phi_R_pt[k * w + (size_t)a] = out.phi_R[o + (size_t)out.no * a];
            if (dtm)
                dtm[k * w + (size_t)a] = out.u_static[o + (size_t)out.no * a];
        }
        got[k] = 1;
    }
    for (size_t k = 0; k < (size_t)m->npoint * 6; k++)
        if (!got[k] && m->point[k / 6].kind == GM_POINT_GRID) {
            gm_logf(st->log, mp ? GMSS_LOG_WARNING : GMSS_LOG_INFO,
                    "truncation data: grid %d component %s is not in the "
                    "matrices: phi_R from K and M not used",
                    m->point[k / 6].id, run_comp_names[k % 6]);
            free(st->phi_R_pt);
            st->phi_R_pt = NULL;
            free(dtm);
            dtm = NULL;
            break;
        }
    free(got);
    if (st->phi_R_pt)
        st->phi_R_src = "K/M";
    if (dtm) {
        free(st->dtm_i);
        st->dtm_i = dtm;
    }
    gm_logf(st->log, GMSS_LOG_INFO,
            "spacecraft from K and M (%s, %s; %d DOFs, %s): mass %.9g; "
            "interface %s (phi_R vs geometric %.3g relative); largest "
            "|phi_s' M phi_s - 1| %.3g; vs the tables: M_ii %.3g, m_si %.3g "
            "relative%s",
            c->spacecraft_k, c->spacecraft_m, n,
            lab ? "DOF labels of the matrix" : "rows = the modes file's points",
            mkm,
            mp                     ? "of several grids, redundant by design"
            : out.determinate == 1 ? "statically determinate"
            : out.determinate == 0 ? "NOT determinate (accepted)"
                                   : "not checked (no basic-system grids)",
            out.rigid_diff_rel, out.genmass_maxdev, rM, rm,
            mp ? "; K_bb from K and M" : "");
    if (mp)
        gm_logf(st->log, GMSS_LOG_INFO, "spacecraft from K and M: boundary "
                "stiffness K_bb (%d x %d), largest entry %.9g; vs %s: %.3g "
                "relative", nit, nit, Kbig,
                c->spacecraft_boundary_stiffness
                    ? c->spacecraft_boundary_stiffness : "no table",
                rK);
    json_t *jk = run_js_obj(st, st->js, "spacecraft_km");
    run_js_set(st, jk, "dofs", json_integer(n));
    run_js_set(st, jk, "mass", run_js_num("%.12g", mkm));
    run_js_set(st, jk, "determinate", json_integer(out.determinate));
    run_js_set(st, jk, "genmass_maxdev",
               run_js_num("%.3e", out.genmass_maxdev));
    run_js_set(st, jk, "M_ii_vs_table", run_js_num("%.3e", isnan(rM) ? -1.0 : rM));
    run_js_set(st, jk, "m_si_vs_table", run_js_num("%.3e", isnan(rm) ? -1.0 : rm));
    if (mp)
        run_js_set(st, jk, "K_bb_vs_table",
                   run_js_num("%.3e", isnan(rK) ? -1.0 : rK));
done:
    scm_free(&out);
    free(pt);
    free(cp);
    free(dcomp);
    free(phi);
    free(xyz);
    gm_file_free(&fk);
    gm_file_free(&fm);
    return s;
}

static int grid_id_cmp(const void *a, const void *b)
{
    int32_t x = ((const gm_grid *)a)->id, y = ((const gm_grid *)b)->id;
    return (x > y) - (x < y);
}

/* The geometric rigid-body transformation about the interface grid
 * (method §1.1) of every point of the spacecraft shapes, from the grid
 * geometry of the spacecraft file (OP2 GEOM1 / BGPDT, HDF5 GRID), for the
 * truncation corrections of method §8.  Needs every grid of the shapes in
 * the geometry, in the basic system (cp 0) and with its shapes in the basic
 * system (cd 0); otherwise there are no truncation data and the log says
 * which grid stopped it.  Scalar points do not move rigidly (zero rows). */
static int spacecraft_rigid_geometry(run_state *st, const gm_modeset *m,
                                     gm_err *e)
{
    const char *why = NULL;
    char whybuf[200];
    int32_t ng = st->scf.ngrid;
    if (ng < 1) {
        gm_logf(st->log, GMSS_LOG_INFO,
                "truncation data: none (%s carries no grid geometry and no "
                "K / M was given): the bounds are relative accelerations "
                "and member loads without the corrections of method §8",
                st->c->spacecraft_modes);
        return GMSS_OK;
    }
    gm_grid *g = gm_calloc_array((size_t)ng, sizeof *g);
    double *phi = gm_calloc_array((size_t)m->npoint * 36, sizeof *phi);
    if (!g || !phi) {
        free(g);
        free(phi);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    memcpy(g, st->scf.grid, (size_t)ng * sizeof *g);
    qsort(g, (size_t)ng, sizeof *g, grid_id_cmp);
    gm_grid key;
    memset(&key, 0, sizeof key);
    key.id = st->c->interface_grid;
    const gm_grid *gi = bsearch(&key, g, (size_t)ng, sizeof *g, grid_id_cmp);
    if (!gi) {
        snprintf(whybuf, sizeof whybuf, "the interface grid %d is not in "
                 "the geometry", key.id);
        why = whybuf;
    } else if (gi->cp != 0) {
        snprintf(whybuf, sizeof whybuf, "the interface grid %d is given in "
                 "coordinate system %d, not the basic system", gi->id,
                 gi->cp);
        why = whybuf;
    }
    static const int32_t all6[6] = {1, 2, 3, 4, 5, 6};
    for (int32_t p = 0; !why && p < m->npoint; p++) {
        if (m->point[p].kind != GM_POINT_GRID)
            continue;
        key.id = m->point[p].id;
        const gm_grid *gp =
            bsearch(&key, g, (size_t)ng, sizeof *g, grid_id_cmp);
        int cd = gp ? (m->point[p].cd >= 0 ? m->point[p].cd : gp->cd) : 0;
        if (!gp)
            snprintf(whybuf, sizeof whybuf, "grid %d of the shapes is not in "
                     "the geometry", key.id);
        else if (gp->cp != 0 || cd != 0)
            snprintf(whybuf, sizeof whybuf, "grid %d uses coordinate "
                     "systems cp %d / cd %d (only the basic system is "
                     "supported)", key.id, gp->cp, cd);
        if (!gp || gp->cp != 0 || cd != 0) {
            why = whybuf;
            break;
        }
        gm_err e2;
        gm_err_clear(&e2);
        if (scm_rigid_point(gp->x, gi->x, 6, all6, phi + (size_t)p * 36,
                            &e2)) {
            snprintf(whybuf, sizeof whybuf, "grid %d: %s", key.id, e2.msg);
            why = whybuf;
        }
    }
    free(g);
    if (why) {
        free(phi);
        gm_logf(st->log, GMSS_LOG_WARNING,
                "truncation data: none from the geometry of %s: %s; the "
                "bounds are relative accelerations and member loads without "
                "the corrections of method §8",
                st->c->spacecraft_modes, why);
        return GMSS_OK;
    }
    st->phi_R_pt = phi;
    st->phi_R_src = "geometry";
    gm_logf(st->log, GMSS_LOG_INFO,
            "truncation data: geometric phi_R about grid %d at %d points "
            "(grid geometry of %s)",
            st->c->interface_grid, m->npoint, st->c->spacecraft_modes);
    return GMSS_OK;
}

/* Largest normalised difference accepted between the spacecraft's M_ii
 * and the modes file's grid point weight generator (OGPWG) moved to the
 * interface (core/scmodal scm_rigid_mass_diff: each entry over the root of
 * its two diagonal terms), the same 0.1 % the run allows between the K/M
 * mass and the table's. */
#define RUN_GPWG_TOL 1e-3

/* issue 17: PARAM,WTMASS of the deck (run_priv.h) */
#define RUN_WTMASS_TOL 1e-9 /* relative: the PVT0 holds it to the digit */
int run_wtmass(run_state *st, const gm_file *f, const char *path,
               double *w, gm_err *e)
{
    const gm_job *c = st->c;
    const gm_pvt0 *pv = &f->pvt0;
    *w = c->wtmass;
    if (!pv->present || !pv->has_wtmass)
        return GMSS_OK;
    double wf = pv->wtmass;
    if (!(wf > 0 && wf <= 1))
        return gm_err_set(e, GMSS_E_FORMAT, "%s: PARAM,WTMASS %g in the run "
                          "parameters (PVT0 / PVT) is outside (0, 1]", path,
                          wf);
    if (!c->wtmass_given) {
        *w = wf;
        if (wf != 1)
            gm_logf(st->log, GMSS_LOG_INFO, "%s: PARAM,WTMASS %g from the "
                    "run parameters scales its OGPWG (weight units) to mass "
                    "([job] wtmass not given)", path, wf);
        return GMSS_OK;
    }
    if (fabs(c->wtmass - wf) > RUN_WTMASS_TOL * wf)
        return gm_err_set(e, GMSS_E_ARG, "[job] wtmass = %g, but %s was run "
                          "with PARAM,WTMASS %g (PVT0 / PVT): its OGPWG "
                          "(weight units) would be scaled by the wrong "
                          "factor (M_ii %.6g x the deck's); state wtmass = "
                          "%g or leave it out", c->wtmass, path, wf,
                          c->wtmass / wf, wf);
    return GMSS_OK;
}

/* Method §1.2: M_ii must equal the mass properties about i; the modes
 * file's OGPWG (MO about its reference point, basic frame) is moved to the
 * interface grid, M_i = T^T MO T (scm_gpwg_move), and compared with the
 * M_ii the run uses (from K and M, else spacecraft_rigid_mass).  Needs the
 * interface grid (and the reference grid unless it is 0, the basic
 * origin) in the file's geometry with cp 0, and the interface grid's
 * shapes in cd 0 (MO is in the basic frame); otherwise a notice says why
 * it was not checked.  Above RUN_GPWG_TOL: a warning, or with
 * gpwg_check = error an error. */
static int spacecraft_gpwg(run_state *st, const gm_modeset *m, gm_err *e)
{
    const gm_job *c = st->c;
    const gm_gpwg *g = &st->scf.gpwg;
    if (st->M_ii_src && strcmp(st->M_ii_src, "OGPWG") == 0) {
        json_t *jg = run_js_obj(st, st->js, "gpwg");
        run_js_set(st, jg, "present", json_integer(1));
        run_js_set(st, jg, "checked", json_integer(0));
        run_js_set(st, jg, "M_ii_from", run_js_str("OGPWG"));
        return GMSS_OK;
    }
    if (c->gpwg_check == JOB_GPWG_OFF || !g->present) {
        json_t *jg = run_js_obj(st, st->js, "gpwg");
        run_js_set(st, jg, "present", json_integer(g->present ? 1 : 0));
        run_js_set(st, jg, "checked", json_integer(0));
        if (g->present)
            gm_logf(st->log, GMSS_LOG_INFO, "OGPWG of %s not compared with "
                    "M_ii (gpwg_check = off)", c->spacecraft_modes);
        return GMSS_OK;
    }
    const gm_grid *gi = NULL, *gr = NULL;
    for (int32_t k = 0; k < st->scf.ngrid; k++) {
        if (st->scf.grid[k].id == c->interface_grid)
            gi = &st->scf.grid[k];
        if (g->ref_point > 0 && st->scf.grid[k].id == g->ref_point)
            gr = &st->scf.grid[k];
    }
    int pi = gm_modeset_point_index(m, c->interface_grid);
    char why[256] = "";
    if (!gi)
        snprintf(why, sizeof why, "the interface grid %d is not in its "
                 "geometry", c->interface_grid);
    else if (g->ref_point > 0 && !gr)
        snprintf(why, sizeof why, "its reference point, grid %d, is not in "
                 "its geometry", (int)g->ref_point);
    else if (gi->cp != 0 || (gr && gr->cp != 0))
        snprintf(why, sizeof why, "grid %d is given in coordinate system "
                 "%d, not the basic system", gi->cp ? gi->id : gr->id,
                 gi->cp ? gi->cp : gr->cp);
    else if (g->ref_point < 0)
        snprintf(why, sizeof why, "reference point %d", (int)g->ref_point);
    else if (pi >= 0 && m->point[pi].cd > 0)
        snprintf(why, sizeof why, "the interface grid's output system is "
                 "%d, MO is in the basic frame", m->point[pi].cd);
    if (why[0]) {
        gm_logf(st->log, GMSS_LOG_NOTICE, "OGPWG of %s (reference point %d) "
                "not compared with M_ii: %s", c->spacecraft_modes,
                (int)g->ref_point, why);
        json_t *jg = run_js_obj(st, st->js, "gpwg");
        run_js_set(st, jg, "present", json_integer(1));
        run_js_set(st, jg, "checked", json_integer(0));
        run_js_set(st, jg, "reference_point", json_integer((int)g->ref_point));
        return GMSS_OK;
    }
    const double origin[3] = {0, 0, 0};
    double Mg[36];
    scm_gpwg_move(g->mo, gr ? gr->x : origin, gi->x, Mg);
    /* issue 17: OGPWG is in the deck's input (weight) units; PARAM,WTMASS
       scales the mass the modes see ([job] wtmass) */
    double wt;
    int sw = run_wtmass(st, &st->scf, c->spacecraft_modes, &wt, e);
    if (sw)
        return sw;
    for (int k = 0; k < 36; k++)
        Mg[k] *= wt;
    int32_t ia = 0, ib = 0;
    double d = scm_rigid_mass_diff(st->M_ii, Mg, &ia, &ib);
    int km = c->spacecraft_k && c->spacecraft_m;
    const char *src = km ? c->spacecraft_m
                      : st->M_ii_src ? st->M_ii_src
                                     : c->spacecraft_rigid_mass;
    double a = st->M_ii[ia + 6 * ib], b = Mg[ia + 6 * ib];
    gm_logf(st->log, GMSS_LOG_INFO,
            "OGPWG of %s (reference point %d) moved to the interface grid "
            "%d: mass %.9g; largest difference from M_ii (%s%s) %.3g of "
            "the diagonal at %s,%s (M_ii %.9g, OGPWG %.9g; tolerance %g)",
            c->spacecraft_modes, (int)g->ref_point, c->interface_grid, Mg[0],
            km ? "from K and M, " : "", src, d, run_comp_names[ia],
            run_comp_names[ib], a, b, RUN_GPWG_TOL);
    json_t *jg = run_js_obj(st, st->js, "gpwg");
    run_js_set(st, jg, "present", json_integer(1));
    run_js_set(st, jg, "checked", json_integer(1));
    run_js_set(st, jg, "reference_point", json_integer((int)g->ref_point));
    /* "table" for spacecraft_rigid_mass; else "MEFFMASS RBMASSS" */
    run_js_set(st, jg, "M_ii_from",
               run_js_str(km ? "K/M"
                          : !st->M_ii_src ||
                                  st->M_ii_src == c->spacecraft_rigid_mass
                              ? "table"
                              : st->M_ii_src));
    run_js_set(st, jg, "mass", run_js_num("%.9g", Mg[0]));
    run_js_set(st, jg, "max_rel_diff", run_js_num("%.3e", d));
    json_t *je = run_js_arr(st, jg, "entry");
    run_js_add(st, je, run_js_str(run_comp_names[ia]));
    run_js_add(st, je, run_js_str(run_comp_names[ib]));
    run_js_set(st, jg, "M_ii_entry", run_js_num("%.9g", a));
    run_js_set(st, jg, "ogpwg_entry", run_js_num("%.9g", b));
    run_js_set(st, jg, "tolerance", run_js_num("%g", RUN_GPWG_TOL));
    if (!(d <= RUN_GPWG_TOL)) {
        /* issue 17: a mass ratio of 1 / g of a unit system is a WTMASS */
        double ratio = st->M_ii[0] / Mg[0];
        for (int u = JOB_UNITS_SI; u <= JOB_UNITS_LBF_IN_S && Mg[0] > 0;
             u++) {
            double w = 1 / job_units_g((job_units)u);
            if (fabs(ratio - w) <= 1e-3 * w)
                gm_logf(st->log, GMSS_LOG_WARNING, "M_ii / OGPWG mass = "
                        "%.6g = 1 / %.7g (1 g in %s): the deck's masses are "
                        "weights scaled by PARAM,WTMASS; give [job] wtmass "
                        "= %.6g (now %g) so that the OGPWG is compared in "
                        "mass units", ratio * wt,
                        job_units_g((job_units)u),
                        job_units_name((job_units)u), ratio * wt,
                        wt);
        }
        if (c->gpwg_check == JOB_GPWG_ERROR)
            return gm_err_set(e, GMSS_E_ARG,
                              "[inputs] gpwg_check = error: the spacecraft's "
                              "M_ii (%s) differs from the grid point weight "
                              "generator of %s (OGPWG, reference point %d, "
                              "moved to grid %d) by %.3g of the diagonal at "
                              "%s,%s: M_ii %.9g, OGPWG %.9g (tolerance %g; "
                              "mass %.9g vs %.9g)",
                              src, c->spacecraft_modes, (int)g->ref_point,
                              c->interface_grid, d, run_comp_names[ia],
                              run_comp_names[ib], a, b, RUN_GPWG_TOL, st->M_ii[0],
                              Mg[0]);
        gm_logf(st->log, GMSS_LOG_WARNING,
                "the spacecraft's M_ii (%s) differs from the grid point "
                "weight generator of %s (OGPWG, reference point %d, moved to "
                "grid %d) by %.3g of the diagonal at %s,%s: M_ii %.9g, "
                "OGPWG %.9g (tolerance %g; mass %.9g vs %.9g): the decks may "
                "not match",
                src, c->spacecraft_modes, (int)g->ref_point,
                c->interface_grid, d, run_comp_names[ia], run_comp_names[ib], a, b,
                RUN_GPWG_TOL, st->M_ii[0], Mg[0]);
    }
    return GMSS_OK;
}

/* A Craig-Bampton spacecraft (doc/craig-bampton.md; io/cbread, core/cb):
 * its modes are the q-set eigen-solution of the CB matrices, omega_s,
 * m_si and M_ii come from them, the shapes and modal element forces from
 * the OTMs (in st->scf as a modes file would give them), phi_R at the
 * output points from the displacement OTM's b-set columns.  The b-set must
 * be the interface grid's T1..R3 and statically determinate; with several
 * grids (session 13) the n_i interface DOFs, K_bb the boundary stiffness
 * (cb_bset_multipoint). */
/* RUN_CB_KBB_RATIO: run_priv.h (the stages' CB spacecraft from arrays
   checks the same) */

/* The truncation data of a CB spacecraft from its own matrices (method
 * §1.4; doc/craig-bampton.md): LTM_static and DTM_static are the OTMs'
 * static responses to unit interface accelerations over every q-set mode
 * (io/cbread cb_otm_static), in the run's interface components; the modes
 * kept (spacecraft_cb_keep_modes) are the bound's modes, so the
 * truncation terms carry the modes left out.  Also the stages' CB
 * spacecraft from arrays (plugin/stages.c). */
int run_spacecraft_cb_static(run_state *st, gm_cb_model *cm, gm_err *e)
{
    const gm_modeset *m = st->scm;
    int ni = st->ni, nb = cm->cb.nb;
    size_t np = (size_t)m->npoint;
    st->dtm_i = gm_calloc_array(np * 6 * (size_t)ni + 1, sizeof(double));
    if (!st->dtm_i)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (size_t p = 0; p < np * 6; p++)
        for (int a = 0; a < ni; a++)
            st->dtm_i[p * (size_t)ni + (size_t)a] =
                cm->dtm_static[p * (size_t)nb + (size_t)st->icomp[a]];
    if (!cm->ltm_static || cm->nltm != m->nelemres)
        return GMSS_OK;
    int nblk = m->nelemres;
    st->ltm_i = gm_calloc_array((size_t)nblk + 1, sizeof *st->ltm_i);
    if (!st->ltm_i)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    st->ltm_nalloc = nblk;
    for (int b = 0; b < nblk; b++) {
        size_t nrow = (size_t)m->elemres[b].nitem * (size_t)m->elemres[b].ncomp;
        st->ltm_i[b] = gm_calloc_array(nrow * (size_t)ni + 1, sizeof(double));
        if (!st->ltm_i[b])
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        for (int a = 0; a < ni; a++)
            memcpy(st->ltm_i[b] + nrow * (size_t)a,
                   cm->ltm_static[b] + nrow * (size_t)st->icomp[a],
                   nrow * sizeof(double));
    }
    st->ltm_nblk = nblk;
    st->ltm_nmiss = 0;
    gm_logf(st->log, GMSS_LOG_INFO,
            "truncation data: LTM_static and DTM_static from the "
            "Craig-Bampton matrices (all %d q-set modes; %d kept as modes)",
            cm->S_all, cm->cb.S);
    return GMSS_OK;
}

/* Session 13: the displacement OTM's b-set columns at an interface DOF's
 * own row are the constraint mode's unit value there (u = Phi_b u_b +
 * Phi_q q: Phi_b = I at the b-set); a deviation above this (the OTM is
 * written from the same T, so exact but for the file's digits) means the
 * b-set rows are not those DOFs. */
#define RUN_CB_BSET_UNIT_TOL 1e-6

/* Reorder the columns of the p x nb column-major A by perm (new column a
 * = old column perm[a]). */
static int cb_perm_cols(double *A, size_t p, int nb, const int *perm)
{
    double *t = gm_calloc_array(p * (size_t)nb + 1, sizeof *t);
    if (!t)
        return -1;
    for (int a = 0; a < nb; a++)
        memcpy(t + p * (size_t)a, A + p * (size_t)perm[a], p * sizeof *t);
    memcpy(A, t, p * (size_t)nb * sizeof *t);
    free(t);
    return 0;
}

/* The same for the rows' inner index of [k][nb] (row-major per k). */
static int cb_perm_inner(double *A, size_t nk, int nb, const int *perm)
{
    double t[RUN_MAX_NI];
    for (size_t k = 0; k < nk; k++) {
        double *r = A + k * (size_t)nb;
        for (int a = 0; a < nb; a++)
            t[a] = r[perm[a]];
        memcpy(r, t, (size_t)nb * sizeof *t);
    }
    return 0;
}

/* Session 13, issue 17: a CB spacecraft with a multi-point b-set
 * (interface_grids, n_i DOFs at several grids, any components).  The
 * b-set must be the n_i interface DOFs: from DMIG labels in any order
 * (matched by grid and component), from an OP4 row list in the order of
 * interface_grids.  Where the displacement OTM has rows at an interface
 * DOF, its b-set columns there must be that DOF's unit vector.  The CB
 * arrays are put into the interface DOFs' order (m_si, M_bb, K_bb, the
 * OTMs' b-set columns and static responses), K_bb is the boundary
 * stiffness (redundant by design: no determinacy check), M_bb must be
 * positive definite. */
static int cb_bset_multipoint(run_state *st, gm_cb_model *cm, gm_err *e)
{
    const gm_job *c = st->c;
    gm_cb *cb = &cm->cb;
    int ni = st->ni, nb = cb->nb;
    char dn[32];
    if (nb != ni)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "Craig-Bampton spacecraft %s (%s): a b-set of %d "
                          "rows, but interface_grids has n_i = %d DOFs at %d "
                          "grids: the b-set must be the interface DOFs",
                          c->spacecraft_cb_k, cm->kname, nb, ni, st->ngrid);
    int perm[RUN_MAX_NI];
    for (int a = 0; a < ni; a++)
        perm[a] = a;
    if (cm->labelled) {
        for (int r = 0; r < nb; r++) {
            int hit = -1;
            for (int a = 0; a < ni && hit < 0; a++)
                if (cm->b_grid[r] == st->dof_grid[a] &&
                    cm->b_comp[r] == st->dof_comp[a] + 1)
                    hit = a;
            if (hit < 0)
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "Craig-Bampton spacecraft %s: %s b-set row "
                                  "%d (matrix row %d) is grid %d component "
                                  "%d, not an interface DOF of "
                                  "interface_grids",
                                  c->spacecraft_cb_k, cm->kname, r + 1,
                                  cb->idof_b[r] + 1, cm->b_grid[r],
                                  cm->b_comp[r]);
            perm[hit] = r; /* labels are unique (cbread): a bijection */
        }
    }
    /* the displacement OTM's rows at the interface DOFs */
    const gm_modeset *m = &cm->modes.set[0];
    int nchk = 0;
    for (int a = 0; a < ni; a++) {
        int p = gm_modeset_point_index(m, st->dof_grid[a]);
        if (p < 0)
            continue;
        const double *row =
            cm->phi_R_pt + ((size_t)p * 6 + (size_t)st->dof_comp[a]) * nb;
        nchk++;
        for (int r = 0; r < nb; r++) {
            double want = r == perm[a] ? 1 : 0;
            if (!(fabs(row[r] - want) <= RUN_CB_BSET_UNIT_TOL))
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "Craig-Bampton spacecraft: %s (%s) row of "
                                  "interface DOF %d of %d (%s): b-set column "
                                  "%d is %.9g, not %g: the b-set rows of %s "
                                  "(%s) are not the interface DOFs of "
                                  "interface_grids in %s",
                                  c->spacecraft_otm_disp, cm->dname, a + 1,
                                  ni, run_dof_name(st, a, dn, sizeof dn),
                                  r + 1, row[r], want, c->spacecraft_cb_k,
                                  cm->labelled ? "DMIG labels"
                                               : c->spacecraft_cb_bset,
                                  cm->labelled ? "any order"
                                               : "their order");
        }
    }
    if (isnan(cb->kbb_hz))
        return gm_err_set(e, GMSS_E_FORMAT, "Craig-Bampton spacecraft %s: "
                          "M_bb (%s, %d x %d) is not positive definite",
                          c->spacecraft_cb_k, cm->mname, nb, nb);
    size_t np6 = (size_t)m->npoint * 6;
    double eff[RUN_MAX_NI];
    for (int a = 0; a < ni; a++)
        eff[a] = cb->effmass_frac[perm[a]];
    memcpy(cb->effmass_frac, eff, (size_t)ni * sizeof *eff);
    int bad = cb_perm_cols(cb->m_si, (size_t)cb->S, nb, perm) ||
              cb_perm_cols(cb->M_bb, (size_t)nb, nb, perm) ||
              cb_perm_cols(cb->K_bb, (size_t)nb, nb, perm);
    /* rows too (M_bb, K_bb symmetric in the new order) */
    cb_perm_inner(cb->M_bb, (size_t)nb, nb, perm);
    cb_perm_inner(cb->K_bb, (size_t)nb, nb, perm);
    cb_perm_inner(cm->phi_R_pt, np6, nb, perm);
    cb_perm_inner(cm->dtm_static, np6, nb, perm);
    for (int b = 0; !bad && cm->ltm_static && b < cm->nltm; b++)
        bad = cb_perm_cols(cm->ltm_static[b],
                           (size_t)m->elemres[b].nitem *
                               (size_t)m->elemres[b].ncomp,
                           nb, perm);
    if (bad)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    gm_logf(st->log, GMSS_LOG_INFO,
            "Craig-Bampton spacecraft %s: multi-point b-set of %d DOFs at %d "
            "grids (%s; %d of them checked against the unit rows of %s); "
            "K_bb the boundary stiffness (free-free up to %.6g Hz)",
            c->spacecraft_cb_k, nb, st->ngrid,
            cm->labelled ? "from the DMIG labels"
                         : "the row list in the order of interface_grids",
            nchk, cm->dname, cb->kbb_hz);
    return GMSS_OK;
}

/* Session 13: [inputs] spacecraft_cb_geometry, the grid geometry of a CB
 * spacecraft with a multi-point b-set (any file gm_read_any reads with
 * grids: OP2 GEOM1 / BGPDT, MSC HDF5 GRID), for the resultant interface
 * force about interface_resultant_grid (the OTMs carry no positions).
 * Only the grids are kept (shapes and element results are not read). */
static int cb_geometry(run_state *st, gm_err *e)
{
    const char *path = st->c->spacecraft_cb_geometry;
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_shapes = 0;
    o.want_elements = 0;
    o.log = *st->log;
    gm_file g;
    int s = gm_read_any(path, &o, &g, e);
    if (s)
        return gm_err_prefix(e, "spacecraft_cb_geometry: ");
    if (g.ngrid < 1) {
        gm_file_free(&g);
        return gm_err_set(e, GMSS_E_FORMAT, "spacecraft_cb_geometry: %s "
                          "holds no grid geometry (GEOM1 / BGPDT, HDF5 "
                          "GRID)", path);
    }
    free(st->scf.grid);
    st->scf.grid = g.grid;
    st->scf.ngrid = g.ngrid;
    g.grid = NULL;
    g.ngrid = 0;
    gm_file_free(&g);
    gm_logf(st->log, GMSS_LOG_INFO, "Craig-Bampton spacecraft: grid "
            "geometry of %d grids from %s", st->scf.ngrid, path);
    return GMSS_OK;
}

static int spacecraft_cb(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    gm_cb_spec sp;
    memset(&sp, 0, sizeof sp);
    sp.k_path = c->spacecraft_cb_k;
    sp.m_path = c->spacecraft_cb_m;
    sp.bset = c->spacecraft_cb_bset;
    sp.dtm_path = c->spacecraft_otm_disp;
    sp.dtm_rows = c->spacecraft_otm_disp_rows;
    sp.ltm_path = c->spacecraft_otm_force;
    sp.ltm_rows = c->spacecraft_otm_force_rows;
    sp.keep_modes = c->spacecraft_cb_keep_modes;
    sp.atm_path = c->spacecraft_otm_accel;
    sp.atm_rows = c->spacecraft_otm_accel_rows;
    sp.log = *st->log;
    gm_cb_model cm;
    int s = gm_cb_load(&sp, &cm, e);
    if (s)
        return gm_err_prefix(e, "Craig-Bampton spacecraft: ");
    const gm_cb *cb = &cm.cb;
    int S = cb->S;
    int mp = st->ngrid > 1, n6 = st->n6;
    if (mp) {
        /* session 13: a multi-point b-set, the n_i interface DOFs of
           interface_grids (in any order), K_bb its boundary stiffness */
        if ((s = cb_bset_multipoint(st, &cm, e)))
            goto done;
    } else {
    if (cb->nb != 6) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "Craig-Bampton spacecraft %s: a b-set of %d rows: "
                       "the interface is one grid, its 6 DOFs T1..R3",
                       c->spacecraft_cb_k, cb->nb);
        goto done;
    }
    for (int i = 0; i < 6 && cm.labelled; i++)
        if (cm.b_grid[i] != c->interface_grid || cm.b_comp[i] != i + 1) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "Craig-Bampton spacecraft %s: b-set row %d is "
                           "grid %d component %d, not interface grid %d "
                           "component %d",
                           c->spacecraft_cb_k, cb->idof_b[i] + 1,
                           cm.b_grid[i], cm.b_comp[i], c->interface_grid,
                           i + 1);
            goto done;
        }
    double f1 = cb->omega[0] / TWO_PI;
    if (!(cb->kbb_hz <= RUN_CB_KBB_RATIO * f1)) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "Craig-Bampton spacecraft %s: the b-set is not a "
                       "statically determinate interface: %s (the lowest "
                       "CB mode is %.6g Hz)",
                       c->spacecraft_cb_k,
                       isnan(cb->kbb_hz)
                           ? "M_bb is not positive definite"
                           : "K_bb is not zero (free-free b-set frequencies "
                             "up to the value below)",
                       f1);
        if (!isnan(cb->kbb_hz))
            gm_err_prefix(e, "[K_bb free-free up to %.6g Hz] ", cb->kbb_hz);
        goto done;
    }
    }
    st->scf = cm.modes;
    gm_file_init(&cm.modes);
    if (c->spacecraft_cb_geometry && (s = cb_geometry(st, e)))
        goto done;
    gm_modeset *m = &st->scf.set[0];
    st->scm = m;
    st->S = S;
    st->omega_s = gm_calloc_array((size_t)S, sizeof(double));
    st->xi_s = gm_calloc_array((size_t)S, sizeof(double));
    st->m_si = gm_calloc_array((size_t)S * n6, sizeof(double));
    if (!st->omega_s || !st->xi_s || !st->m_si) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    /* one grid: n6 = 6 = n_b; several: n6 = n_i = n_b (b-set in the
       interface DOFs' order by now) */
    for (int k = 0; k < S; k++) {
        st->omega_s[k] = cb->omega[k];
        for (int i = 0; i < n6; i++)
            st->m_si[k + (size_t)S * i] = cb->m_si[k + (size_t)S * i];
    }
    for (int i = 0; i < n6 * n6; i++)
        st->M_ii[i] = cb->M_bb[i];
    if (mp) {
        free(st->K_bbs);
        st->K_bbs = gm_calloc_array((size_t)n6 * n6, sizeof(double));
        if (!st->K_bbs) {
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            goto done;
        }
        memcpy(st->K_bbs, cb->K_bb, (size_t)n6 * n6 * sizeof(double));
    }
    if (!c->spacecraft_table && (s = spacecraft_damping(st, e)))
        goto done;
    /* damping (and a check) from the table: mode k = row "mode" k+1 */
    double dmpf = 0, mbig = 0;
    st->have_tab_mpf = 0;
    if (c->spacecraft_table) {
        gm_file tf;
        if ((s = run_read_table(c->spacecraft_table, "spacecraft table", &tf, e)))
            goto done;
        const gm_table *t = &tf.series[0];
        int jm, jf, jz, jmi[RUN_MAX_NI];
        s = run_need_col(t, c->spacecraft_table, "mode", &jm, e);
        if (!s)
            s = run_need_col(t, c->spacecraft_table, "freq_hz", &jf, e);
        if (!s)
            s = run_need_col(t, c->spacecraft_table, "zeta", &jz, e);
        char mp0[48] = "m_T1", dn0[32];
        if (mp) /* the first DOF's column, m_101_T1 */
            snprintf(mp0, sizeof mp0, "m_%s",
                     run_dof_name(st, 0, dn0, sizeof dn0));
        if (!s && run_col_index(t, mp0) >= 0) {
            s = run_need_iface_mpf_cols(st, t, c->spacecraft_table, jmi, e);
            st->have_tab_mpf = !s;
        }
        for (int k = 0; k < S && !s; k++) {
            const double *row = NULL;
            for (int32_t r = 0; r < t->nrow && !row; r++)
                if ((int)t->data[(size_t)r * t->ncol + jm] == k + 1)
                    row = t->data + (size_t)r * t->ncol;
            double f = cb->omega[k] / TWO_PI;
            if (!row || !(fabs(row[jf] - f) <= 1e-5 * f)) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: %s for Craig-Bampton mode %d (%.9g Hz "
                               "from %s)",
                               c->spacecraft_table,
                               row ? "another frequency" : "no row", k + 1, f,
                               c->spacecraft_cb_k);
                if (row)
                    gm_err_prefix(e, "[the table says %.9g Hz] ", row[jf]);
                break;
            }
            st->xi_s[k] = row[jz];
            /* signs of modes are arbitrary: compare effective masses */
            for (int i = 0; i < n6 && st->have_tab_mpf; i++) {
                double a = st->m_si[k + (size_t)S * i], b = row[jmi[i]];
                dmpf = fmax(dmpf, fabs(a * a - b * b));
                mbig = fmax(mbig, b * b);
            }
        }
        gm_file_free(&tf);
        if (s)
            goto done;
    }
    st->have_tab_mass = c->spacecraft_rigid_mass != NULL;
    if (st->have_tab_mass) {
        double *Mt = gm_calloc_array(RUN_MAX_NI2, sizeof(double));
        if (!Mt) {
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            goto done;
        }
        s = mp ? run_read_iface_matrix(st, c->spacecraft_rigid_mass,
                                       "spacecraft rigid mass", Mt, e)
               : run_read_rigid_mass(c->spacecraft_rigid_mass,
                                     "spacecraft rigid mass", Mt, e);
        double mcb = run_iface_mass(st, st->M_ii), mt = run_iface_mass(st, Mt);
        free(Mt);
        if (s)
            goto done;
        if (mt > 0 && fabs(mcb / mt - 1) > 1e-3) {
            s = gm_err_set(e, GMSS_E_ARG,
                           "the mass from the Craig-Bampton M_bb (%.9g, %s) "
                           "and from %s (%.9g) differ by a factor %.6g: the "
                           "decks do not match (units or models)",
                           mcb, c->spacecraft_cb_m,
                           c->spacecraft_rigid_mass, mt, mcb / mt);
            goto done;
        }
    }
    st->phi_R_pt = cm.phi_R_pt;
    cm.phi_R_pt = NULL;
    st->phi_R_src = "CB OTM";
    if ((s = run_spacecraft_cb_static(st, &cm, e)))
        goto done;
    gm_logf(st->log, GMSS_LOG_INFO,
            "Craig-Bampton spacecraft (%s %s, %s %s; b-set %s): %d modes "
            "(q-set %s), mass %.9g, effective mass T1 %.6g%% of it; "
            "shapes %s at %d points, %d element-result blocks; vs the table's "
            "effective masses %.3g relative",
            c->spacecraft_cb_k, cm.kname, c->spacecraft_cb_m, cm.mname,
            cm.labelled ? "from the DMIG labels" : c->spacecraft_cb_bset, S,
            cb->q_modal ? "modal" : "not modal: solved",
            run_iface_mass(st, st->M_ii),
            100 * cb->effmass_frac[0], cm.dname, m->npoint, m->nelemres,
            st->have_tab_mpf ? dmpf / fmax(mbig, 1e-300) : NAN);
    json_t *jc = run_js_obj(st, st->js, "spacecraft_cb");
    run_js_set(st, jc, "modes", json_integer(S));
    run_js_set(st, jc, "q_set_modes", json_integer(cm.S_all));
    run_js_set(st, jc, "q_modal", json_integer(cb->q_modal));
    run_js_set(st, jc, "mass", run_js_num("%.12g", run_iface_mass(st, st->M_ii)));
    run_js_set(st, jc, "kbb_hz", run_js_num("%.6g", cb->kbb_hz));
    run_js_set(st, jc, "kbq_rel", run_js_num("%.3e", cb->kbq_rel));
    run_js_set(st, jc, "effmass_frac", run_js_nums("%.9g", cb->effmass_frac, n6));
    if (mp)
        run_js_set(st, jc, "bset_dofs", json_integer(cb->nb));
    run_js_set(st, jc, "force_otm_b_rel", run_js_num("%.3e", cm.ltm_b_rel));
    if (c->spacecraft_otm_accel) {
        run_js_set(st, jc, "accel_otm_rows", json_integer(cm.atm_rows));
        run_js_set(st, jc, "accel_otm_new_rows", json_integer(cm.atm_new_rows));
        run_js_set(st, jc, "accel_otm_dev", run_js_num("%.3e", cm.atm_dev));
    }
done:
    gm_cb_model_free(&cm);
    return s;
}

/* ---- issue 17 item 3: the spacecraft's tables from NASTRAN output ---- */

/* xi_s of every mode from [inputs] spacecraft_damping: one ratio, or the
 * CSV freq_hz,zeta linear in frequency at f_s = omega_s / 2 pi and
 * constant beyond its ends (as lv_damping). */
static int spacecraft_damping(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    if (!c->spacecraft_damping_table) {
        for (int k = 0; k < st->S; k++)
            st->xi_s[k] = c->spacecraft_damping;
        return GMSS_OK;
    }
    double *f = NULL, *z = NULL;
    int n = 0;
    int s = run_read_curve(c->spacecraft_damping_table,
                           "[inputs] spacecraft_damping", "freq_hz", "zeta", 0,
                           &n, &f, &z, e);
    for (int k = 0; !s && k < n; k++)
        if (!(z[k] >= 0 && z[k] < 1))
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "[inputs] spacecraft_damping: %s: row %d: zeta "
                           "%.9g outside [0, 1)",
                           c->spacecraft_damping_table, k + 1, z[k]);
    for (int k = 0; !s && k < st->S; k++) {
        double x = st->omega_s[k] / TWO_PI;
        double y = z[0];
        if (x >= f[n - 1])
            y = z[n - 1];
        else
            for (int r = 0; r + 1 < n; r++)
                if (x >= f[r] && x < f[r + 1]) {
                    y = z[r] + (z[r + 1] - z[r]) * (x - f[r]) / (f[r + 1] - f[r]);
                    break;
                }
        st->xi_s[k] = y;
    }
    if (!s)
        gm_logf(st->log, GMSS_LOG_INFO,
                "spacecraft damping: table %s (%d rows, %.4g .. %.4g Hz, "
                "linear, constant beyond its ends)",
                c->spacecraft_damping_table, n, f[0], f[n - 1]);
    free(f);
    free(z);
    return s;
}

/* Shape k of m and its modal element results scaled to unit modal mass
 * (generalized mass g): shapes and modal member forces scale together
 * (float element forces through their per-mode factor,
 * gm_elemres_scale_mode).  GMSS_E_NOMEM from that factor's array. */
static int spacecraft_unit_mass(gm_modeset *m, int k, double g, gm_err *e)
{
    if (!(fabs(g - 1.0) > 0))
        return GMSS_OK;
    double sc = 1.0 / sqrt(g);
    double *sh = m->shape + (size_t)k * m->npoint * 6;
    for (size_t j = 0; j < (size_t)m->npoint * 6; j++)
        sh[j] *= sc;
    for (int32_t b = 0; b < m->nelemres; b++) {
        int s = gm_elemres_scale_mode(&m->elemres[b], k, sc, e);
        if (s)
            return s;
    }
    return GMSS_OK;
}

/* The transformation T (io/meff.h) from the MEFFMASS reference point to
 * the interface grid: the reference point is PARAM,GRDPNT, from the
 * OP2's PVT0, else the OGPWG's reference point, else the basic origin with
 * a warning (gm_meff_ref_point).  Needs
 * the interface grid (and a reference grid) in the file's geometry in the
 * basic system and the interface grid's output system basic (MEFFMASS rows
 * are basic T1..R3).  Else an error saying what is missing. */
static int spacecraft_meff_T(run_state *st, const gm_modeset *m, double T[36],
                             gm_err *e)
{
    const gm_job *c = st->c;
    /* the unstated-reference-point warning once: when m_si came from
       MEFFMASS, its move gave it */
    int again = st->m_si_src && strcmp(st->m_si_src, "MEFFMASS MPFACS") == 0;
    int s = gm_meff_to_grid(&st->scf, m, c->spacecraft_modes,
                            c->interface_grid, T, again ? NULL : st->log, e);
    if (s)
        gm_err_prefix(e, "spacecraft modes: [give spacecraft_table and "
                      "spacecraft_rigid_mass, or spacecraft_k and "
                      "spacecraft_m] ");
    return s;
}

/* Largest relative misfit accepted between MEFFMASS's effective masses
 * MEFMASS and Gamma^2 m of its own participation factors: both are single
 * precision in NASTRAN's OP2 (7 digits); 1e-5 of the direction's largest
 * effective mass leaves room for their rounding and catches a table of
 * another run. */
#define RUN_MEFF_SELF_TOL 1e-5

/* Without spacecraft_table: frequency and generalized mass of every mode
 * from the modes file (LAMA; without LAMA the eigenvalue of the record
 * headers gives the frequency and the generalized mass is missing, an
 * error), xi_s from spacecraft_damping, m_si from MEFFMASS MPFACS moved to
 * the interface (m_si = Gamma_s sqrt(m_s), io/meff.h; method §1, J-9), or
 * from spacecraft_k / spacecraft_m (spacecraft_km, later). */
static int spacecraft_lama(run_state *st, gm_modeset *m, const gm_meff *mf,
                           gm_err *e)
{
    const gm_job *c = st->c;
    int S = st->S;
    int km = c->spacecraft_k && c->spacecraft_m;
    for (int k = 0; k < S; k++) {
        const gm_mode *md = &m->mode[k];
        double f = md->cycles > 0 ? md->cycles
                   : md->eigenvalue > 0 ? sqrt(md->eigenvalue) / TWO_PI
                                        : NAN;
        if (!(f > 0))
            return gm_err_set(e, GMSS_E_FORMAT,
                              "spacecraft modes %s: mode %d has no positive "
                              "frequency (cycles %g, eigenvalue %g; "
                              "cantilevered modes): without spacecraft_table "
                              "the frequencies come from the file's LAMA",
                              c->spacecraft_modes, md->id, md->cycles,
                              md->eigenvalue);
        double g = md->genmass;
        if (isnan(g) || !(g > 0))
            return gm_err_set(e, GMSS_E_FORMAT,
                              "spacecraft mode %d: generalized mass %s in %s "
                              "(no LAMA?) and no spacecraft_table: shapes are "
                              "never assumed unit-mass",
                              md->id, isnan(g) ? "missing" : "not positive",
                              c->spacecraft_modes);
        st->omega_s[k] = TWO_PI * f;
        if (mf->mpf)
            for (int i = 0; i < 6; i++)
                st->m_si[k + (size_t)S * i] = mf->mpf[i + 6 * k] * sqrt(g);
        /* MEFMASS = Gamma^2 m, when written, must agree */
        for (int i = 0; mf->mpf && mf->eff && i < 6; i++) {
            double big = 0;
            for (int q = 0; q < S; q++)
                big = fmax(big, fabs(mf->eff[i + 6 * q]));
            double want = mf->mpf[i + 6 * k] * mf->mpf[i + 6 * k] * g;
            if (fabs(mf->eff[i + 6 * k] - want) > RUN_MEFF_SELF_TOL * big)
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "spacecraft modes %s: MEFFMASS of mode %d "
                                  "%s: effective mass (MEFMASS) %.9g but "
                                  "participation factor (MPFACS) %.9g and "
                                  "generalized mass %.9g give %.9g (tolerance "
                                  "%g of the largest, %.9g): the tables are "
                                  "not of one run",
                                  c->spacecraft_modes, md->id,
                                  run_comp_names[i], mf->eff[i + 6 * k],
                                  mf->mpf[i + 6 * k], g, want,
                                  RUN_MEFF_SELF_TOL, big);
        }
        int su = spacecraft_unit_mass(m, k, g, e);
        if (su)
            return su;
    }
    if (mf->mpf) {
        double T[36];
        int s = spacecraft_meff_T(st, m, T, e);
        if (s)
            return s;
        for (int k = 0; k < S; k++) {
            double a[6], b[6];
            for (int i = 0; i < 6; i++)
                a[i] = st->m_si[k + (size_t)S * i];
            gm_meff_move_mpf(T, a, b);
            for (int i = 0; i < 6; i++)
                st->m_si[k + (size_t)S * i] = b[i];
        }
        st->have_tab_mpf = 1; /* K / M, when given, are compared with them */
        st->m_si_src = "MEFFMASS MPFACS";
    } else if (!km) {
        return gm_err_set(e, GMSS_E_FORMAT,
                          "spacecraft modes %s: no MEFFMASS participation "
                          "factors (matrix MPFACS; request MEFFMASS(PLOT) "
                          "with PARAM,POST) and no spacecraft_k / "
                          "spacecraft_m to compute m_si = phi_s^T M phi_R "
                          "from: give spacecraft_table",
                          c->spacecraft_modes);
    }
    return spacecraft_damping(st, e);
}

/* Largest difference accepted between two sources of M_ii (table, MEFFMASS
 * RBMASSS, OGPWG) before a warning: the 0.1 % of the OGPWG check. */
#define RUN_MII_SRC_TOL 1e-3

/* M_ii when spacecraft_rigid_mass is absent: MEFFMASS RBMASSS moved to the
 * interface, else the OGPWG moved there (times [job] wtmass), else none
 * here (K and M give it later, or an error).  With the table's M_ii and an
 * RBMASSS both, they are compared (issue 17 item 5: a warning with the
 * numbers above RUN_MII_SRC_TOL). */
static int spacecraft_mii(run_state *st, const gm_modeset *m,
                          const gm_meff *mf, gm_err *e)
{
    const gm_job *c = st->c;
    int km = c->spacecraft_k && c->spacecraft_m;
    double Mr[36];
    if (mf->have_rbmass) {
        double T[36];
        int s = spacecraft_meff_T(st, m, T, e);
        if (s)
            return s;
        gm_meff_move_mass(T, mf->rbmass, Mr);
    }
    if (st->have_tab_mass) {
        st->M_ii_src = c->spacecraft_rigid_mass;
        if (mf->have_rbmass) {
            int32_t ia = 0, ib = 0;
            double d = scm_rigid_mass_diff(Mr, st->M_ii, &ia, &ib);
            gm_logf(st->log, d <= RUN_MII_SRC_TOL ? GMSS_LOG_INFO
                                                  : GMSS_LOG_WARNING,
                    "the spacecraft's M_ii (%s) and the MEFFMASS rigid mass "
                    "(RBMASSS of %s, moved to grid %d) differ by %.3g of the "
                    "diagonal at %s,%s: %.9g vs %.9g (tolerance %g; mass "
                    "%.9g vs %.9g)%s",
                    c->spacecraft_rigid_mass, c->spacecraft_modes,
                    c->interface_grid, d, run_comp_names[ia],
                    run_comp_names[ib], st->M_ii[ia + 6 * ib],
                    Mr[ia + 6 * ib], RUN_MII_SRC_TOL, st->M_ii[0], Mr[0],
                    d <= RUN_MII_SRC_TOL ? "" : ": the decks may not match "
                    "(units, WTMASS, or another model)");
        }
        return GMSS_OK;
    }
    if (mf->have_rbmass) {
        memcpy(st->M_ii, Mr, sizeof Mr);
        st->have_tab_mass = 1; /* K / M, when given, are compared */
        st->M_ii_src = "MEFFMASS RBMASSS";
        return GMSS_OK;
    }
    if (km)
        return GMSS_OK;
    const gm_gpwg *g = &st->scf.gpwg;
    if (g->present) {
        double T[36], Mo[36];
        int s = spacecraft_meff_T(st, m, T, e);
        double wt = 1;
        if (!s)
            s = run_wtmass(st, &st->scf, c->spacecraft_modes, &wt, e);
        if (s)
            return gm_err_prefix(e, "M_ii from the OGPWG: ");
        /* OGPWG's MO is row-major; symmetric, so either order */
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++)
                Mo[i + 6 * j] = g->mo[6 * i + j] * wt;
        gm_meff_move_mass(T, Mo, st->M_ii);
        st->have_tab_mass = 1;
        st->M_ii_src = "OGPWG";
        gm_logf(st->log, GMSS_LOG_INFO,
                "the spacecraft's M_ii from the OGPWG of %s (reference point "
                "%d, times wtmass %g, moved to grid %d): mass %.9g",
                c->spacecraft_modes, (int)g->ref_point, wt,
                c->interface_grid, st->M_ii[0]);
        return GMSS_OK;
    }
    return gm_err_set(e, GMSS_E_FORMAT,
                      "the spacecraft's rigid mass M_ii: no "
                      "spacecraft_rigid_mass, no spacecraft_k / spacecraft_m, "
                      "and %s has neither a MEFFMASS rigid mass (RBMASSS) nor "
                      "a grid point weight generator (OGPWG)",
                      c->spacecraft_modes);
}

static int spacecraft_finish(run_state *st, gm_modeset *m, gm_err *e);
static int spacecraft_multipoint(run_state *st, gm_modeset *m, gm_err *e);
static int spacecraft_mass(run_state *st, gm_modeset *m, const gm_meff *mf,
                           gm_err *e);

/* rows of a streamed block read at a time by run_elem_hold (2048 x 300
 * modes: 2.4 MiB of floats) */
#define RUN_ELEM_BLOCK 2048

/* issue 20: [outputs] element_forces.  Whether the spacecraft OP2's modal
 * element forces are left in the file (gm_read_opts.elem_index) or held as
 * floats (elem_float): stream, or auto on a file of more than
 * JOB_ELEM_STREAM_AUTO 4-byte words (an upper bound of its values). */
static int elem_want_stream(const run_state *st)
{
    const gm_job *c = st->c;
    if (st->elem_hold || c->element_forces == JOB_ELEM_MEMORY)
        return 0;
    if (c->element_forces == JOB_ELEM_STREAM)
        return 1;
    struct stat sb;
    return stat(c->spacecraft_modes, &sb) == 0 &&
           (double)sb.st_size / 4 > JOB_ELEM_STREAM_AUTO;
}

/* The run's source: io/elemsrc's rows, refused when the OP2 changed (size
 * or modification time) since it was read and indexed -- a file rewritten
 * in place during a run would otherwise give other numbers silently. */
static int elem_rows_checked(void *ctx, int32_t b, size_t r0, size_t n,
                             float *dst, gm_err *e)
{
    const run_state *st = ctx;
    struct stat sb;
    if (fstat(st->elem_op2.fd, &sb) != 0 ||
        (int64_t)sb.st_size != st->elem_size ||
        (int64_t)sb.st_mtim.tv_sec != st->elem_mtime_s ||
        (int64_t)sb.st_mtim.tv_nsec != st->elem_mtime_ns)
        return gm_err_set(e, GMSS_E_IO, "%s: element forces: the file "
                          "changed since it was read (size or modification "
                          "time): streamed forces would not be the ones "
                          "checked; rerun", st->elem_op2.path);
    return st->elem_op2_src.rows(st->elem_op2_src.ctx, b, r0, n, dst, e);
}

/* After an elem_index read: open the source over m's indexed blocks (none:
 * the file's forces are held, e.g. not a 32-bit OP2). */
static int elem_open_stream(run_state *st, gm_modeset *m, gm_err *e)
{
    const gm_job *c = st->c;
    double nval = 0, nheld = 0;
    int nidx = 0;
    for (int32_t b = 0; b < m->nelemres; b++) {
        const gm_elemres *r = &m->elemres[b];
        double v = (double)r->nitem * r->ncomp * r->nmode;
        if (!r->value && !r->value32 && r->ext) {
            nidx++;
            nval += v;
        } else {
            nheld += v;
        }
    }
    if (nidx == 0) {
        if (c->element_forces == JOB_ELEM_STREAM && m->nelemres > 0)
            gm_logf(st->log, GMSS_LOG_NOTICE, "[outputs] element_forces = "
                    "stream: %s's element forces are held (%.6g values): "
                    "only a 32-bit OP2's modal results without a GRID word "
                    "are streamed", c->spacecraft_modes, nheld);
        return GMSS_OK;
    }
    int s = gm_elemsrc_op2_open(c->spacecraft_modes, m, &st->elem_op2,
                                &st->elem_op2_src, e);
    if (s)
        return gm_err_prefix(e, "spacecraft modes: element_forces = "
                             "stream: ");
    struct stat sb;
    if (fstat(st->elem_op2.fd, &sb) != 0) {
        gm_elemsrc_op2_close(&st->elem_op2);
        return gm_err_set(e, GMSS_E_IO, "spacecraft modes: %s: fstat: %s",
                          c->spacecraft_modes, strerror(errno));
    }
    st->elem_size = (int64_t)sb.st_size;
    st->elem_mtime_s = (int64_t)sb.st_mtim.tv_sec;
    st->elem_mtime_ns = (int64_t)sb.st_mtim.tv_nsec;
    st->elem_src.rows = elem_rows_checked;
    st->elem_src.ctx = st;
    st->elem_streamed = 1;
    gm_logf(st->log, GMSS_LOG_INFO, "spacecraft modes: element forces of %d "
            "of %d blocks (%.6g values, %.1f MiB as floats) left in %s, read "
            "a row block at a time ([outputs] element_forces = %s); %.6g "
            "values held", nidx, (int)m->nelemres, nval,
            nval * 4 / 1048576.0, c->spacecraft_modes,
            c->element_forces == JOB_ELEM_STREAM ? "stream" : "auto", nheld);
    return GMSS_OK;
}

int run_elem_rows(const run_state *st, int32_t b, size_t r0, size_t n,
                  double *dst, gm_err *e)
{
    const gm_modeset *m = st->scm;
    const gm_elemres *r = &m->elemres[b];
    size_t nrow = (size_t)r->nitem * (size_t)r->ncomp, S = (size_t)st->S;
    if (r0 + n > nrow || (size_t)r->nmode < S)
        return gm_err_set(e, GMSS_E_ARG, "element results %s %s: rows "
                          "%zu..%zu of %zu, %d modes of %zu", r->table,
                          r->etype, r0, r0 + n - 1, nrow, (int)r->nmode, S);
    if (r->value || r->value32) {
        for (size_t q = 0; q < S; q++)
            for (size_t k = 0; k < n; k++)
                dst[q * n + k] = gm_elemres_at(r, q * nrow + r0 + k);
        return GMSS_OK;
    }
    if (!st->elem_streamed || !st->elem_src.rows || (size_t)r->nmode != S)
        return gm_err_set(e, GMSS_E_ARG, "element results %s %s: no values "
                          "and no source of %zu modes", r->table, r->etype,
                          S);
    float *f = gm_calloc_array(S * n, sizeof *f);
    if (!f)
        return gm_err_set(e, GMSS_E_NOMEM, "element results %s %s: out of "
                          "memory for %zu rows", r->table, r->etype, n);
    int s = st->elem_src.rows(st->elem_src.ctx, b, r0, n, f, e);
    for (size_t q = 0; !s && q < S; q++) /* as gm_elemres_at */
        for (size_t k = 0; k < n; k++) {
            double v = (double)f[q * n + k];
            dst[q * n + k] = r->scale32 ? v * r->scale32[q] : v;
        }
    free(f);
    return s;
}

int run_elem_hold(run_state *st, gm_err *e)
{
    gm_modeset *m = st->scm;
    if (!st->elem_streamed || !m)
        return GMSS_OK;
    size_t S = (size_t)st->S;
    for (int32_t b = 0; b < m->nelemres; b++) {
        gm_elemres *r = &m->elemres[b];
        if (r->value || r->value32)
            continue;
        size_t nrow = (size_t)r->nitem * (size_t)r->ncomp;
        if ((size_t)r->nmode != S)
            return gm_err_set(e, GMSS_E_ARG, "element results %s %s: %d "
                              "modes, the spacecraft %zu", r->table,
                              r->etype, (int)r->nmode, S);
        float *v = gm_calloc_array(S * (nrow ? nrow : 1), sizeof *v);
        float *f = gm_calloc_array(S * RUN_ELEM_BLOCK, sizeof *f);
        int s = v && f ? GMSS_OK
                       : gm_err_set(e, GMSS_E_NOMEM, "element results %s "
                                    "%s: out of memory for %zu x %zu "
                                    "floats", r->table, r->etype, S, nrow);
        for (size_t r0 = 0; !s && r0 < nrow; r0 += RUN_ELEM_BLOCK) {
            size_t n = nrow - r0 < RUN_ELEM_BLOCK ? nrow - r0
                                                  : RUN_ELEM_BLOCK;
            s = st->elem_src.rows(st->elem_src.ctx, b, r0, n, f, e);
            for (size_t q = 0; !s && q < S; q++)
                memcpy(v + q * nrow + r0, f + q * n, n * sizeof *v);
        }
        free(f);
        if (s) {
            free(v);
            return s;
        }
        r->value32 = v; /* scale32 (the unit-modal-mass factors) stays */
    }
    run_elem_close(st);
    return GMSS_OK;
}

void run_elem_close(run_state *st)
{
    if (st->elem_streamed)
        gm_elemsrc_op2_close(&st->elem_op2);
    st->elem_streamed = 0;
    st->elem_src.rows = NULL;
}

int run_load_spacecraft(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    if (c->spacecraft_cb_k) {
        int s = spacecraft_cb(st, e);
        if (!s && st->ngrid > 1) /* session 13: a multi-point b-set */
            return spacecraft_multipoint(st, st->scm, e);
        return s ? s : spacecraft_finish(st, st->scm, e);
    }
    gm_read_opts o;
    gm_read_opts_default(&o);
    /* without the modal table: MEFFMASS's matrices (io/meff.h) */
    o.want_matrices = c->spacecraft_table == NULL;
    o.subcase = c->spacecraft_subcase;
    o.elem_float = 1; /* a 32-bit OP2's forces as floats: no double copy */
    o.elem_index = elem_want_stream(st); /* issue 20: or left in the file */
    o.log = *st->log;
    o.threads = st->threads;
    int s = gm_read_any(c->spacecraft_modes, &o, &st->scf, e);
    if (s)
        return gm_err_prefix(e, "spacecraft modes: ");
    gm_modeset *m = c->spacecraft_subcase
                        ? gm_file_find_set(&st->scf, c->spacecraft_subcase)
                        : (st->scf.nset ? &st->scf.set[0] : NULL);
    if (!m || m->nmode < 1 || !gm_modeset_has_shapes(m))
        return gm_err_set(e, GMSS_E_FORMAT,
                          "spacecraft modes: %s holds no mode shapes",
                          c->spacecraft_modes);
    if ((s = run_need_real_modes(m, "spacecraft modes", c->spacecraft_modes, e)))
        return s;
    /* scaled to unit modal mass in place below: double precision */
    if (gm_modeset_widen(m, e))
        return gm_err_prefix(e, "spacecraft modes: ");
    /* modal element forces that are exact floats (a 32-bit OP2) kept as
       floats, half the memory; the unit-modal-mass factor below goes into
       a per-mode factor, so every value read is the same double
       (doc/bounds.md "Element-force storage") */
    for (int32_t b = 0; b < m->nelemres; b++)
        gm_elemres_narrow(&m->elemres[b]);
    st->scm = m;
    if (o.elem_index && (s = elem_open_stream(st, m, e)))
        return s;
    int S = m->nmode;
    st->S = S;
    st->omega_s = gm_calloc_array((size_t)S, sizeof(double));
    st->xi_s = gm_calloc_array((size_t)S, sizeof(double));
    st->m_si = gm_calloc_array((size_t)S * st->n6, sizeof(double));
    if (!st->omega_s || !st->xi_s || !st->m_si)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");

    gm_meff mf;
    if ((s = gm_meff_get(&st->scf, c->spacecraft_modes, S, &mf, e)))
        return gm_err_prefix(e, "spacecraft modes: ");
    st->m_si_src = c->spacecraft_table;
    if (!c->spacecraft_table) {
        s = spacecraft_lama(st, m, &mf, e);
        if (!s)
            s = spacecraft_mass(st, m, &mf, e);
        gm_meff_free(&mf);
        return s;
    }
    gm_meff_free(&mf);
    gm_file tf;
    if ((s = run_read_table(c->spacecraft_table, "spacecraft table", &tf, e)))
        return s;
    const gm_table *t = &tf.series[0];
    int jm, jf, jz, jmi[RUN_MAX_NI];
    int jg = run_col_index(t, "genmass");
    s = run_need_col(t, c->spacecraft_table, "mode", &jm, e);
    if (!s)
        s = run_need_col(t, c->spacecraft_table, "freq_hz", &jf, e);
    if (!s)
        s = run_need_col(t, c->spacecraft_table, "zeta", &jz, e);
    /* with K and M the participation factors come from them (method
       §1); the table's, when present, are compared */
    int km = c->spacecraft_k && c->spacecraft_m;
    st->have_tab_mpf = 0;
    char mp0[48] = "m_T1", dn0[32];
    if (st->ngrid > 1) /* issue 17: the first DOF's column, m_101_T1 */
        snprintf(mp0, sizeof mp0, "m_%s", run_dof_name(st, 0, dn0, sizeof dn0));
    if (!s && (!km || run_col_index(t, mp0) >= 0)) {
        s = run_need_iface_mpf_cols(st, t, c->spacecraft_table, jmi, e);
        st->have_tab_mpf = !s;
    }
    for (int k = 0; k < S && !s; k++) {
        const double *row = NULL;
        for (int32_t r = 0; r < t->nrow && !row; r++)
            if ((int)t->data[(size_t)r * t->ncol + jm] == m->mode[k].id)
                row = t->data + (size_t)r * t->ncol;
        if (!row) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: no row for spacecraft mode %d",
                           c->spacecraft_table, m->mode[k].id);
            break;
        }
        double g = !isnan(m->mode[k].genmass) ? m->mode[k].genmass
                   : jg >= 0                   ? row[jg]
                                               : NAN;
        if (isnan(g) || !(g > 0)) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft mode %d: generalized mass %s (neither "
                           "%s nor %s gives one: shapes are never assumed "
                           "unit-mass)",
                           m->mode[k].id, isnan(g) ? "missing" : "not positive",
                           c->spacecraft_modes, c->spacecraft_table);
            break;
        }
        double f = row[jf];
        if (!(f > 0)) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: spacecraft mode %d frequency %g Hz must be "
                           "positive (cantilevered modes)",
                           c->spacecraft_table, m->mode[k].id, f);
            break;
        }
        double fm = m->mode[k].cycles;
        if (fm > 0 && fabs(fm - f) > 1e-5 * f) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft mode %d: %.9g Hz in %s but %.9g Hz in "
                           "%s",
                           m->mode[k].id, fm, c->spacecraft_modes, f,
                           c->spacecraft_table);
            break;
        }
        st->omega_s[k] = TWO_PI * f;
        st->xi_s[k] = row[jz];
        for (int i = 0; i < st->n6; i++)
            st->m_si[k + (size_t)S * i] = st->have_tab_mpf ? row[jmi[i]] : 0;
        if ((s = spacecraft_unit_mass(m, k, g, e)))
            break;
    }
    gm_file_free(&tf);
    if (s)
        return s;
    gm_meff none;
    memset(&none, 0, sizeof none);
    return spacecraft_mass(st, m, &none, e);
}

/* run_load_spacecraft of a modes file, after omega_s, xi_s, m_si: M_ii
 * (the table's, MEFFMASS's, the OGPWG's or K / M's), the interface
 * systems, K / M, phi_R, the finish. */
static int spacecraft_mass(run_state *st, gm_modeset *m, const gm_meff *mf,
                           gm_err *e)
{
    const gm_job *c = st->c;
    int s;
    int km = c->spacecraft_k && c->spacecraft_m;
    st->have_tab_mass = c->spacecraft_rigid_mass != NULL;
    if (st->have_tab_mass &&
        (s = run_read_iface_matrix(st, c->spacecraft_rigid_mass,
                                   "spacecraft rigid mass", st->M_ii, e)))
        return s;
    if (st->ngrid > 1) /* issue 17: a multi-point interface */
        return spacecraft_multipoint(st, m, e);
    if ((s = spacecraft_mii(st, m, mf, e)))
        return s;
    /* coordinate systems of the interface grid in the two decks (what the
       files say; -1 = the format does not say) */
    int pi = gm_modeset_point_index(m, c->interface_grid);
    if (pi >= 0 && m->point[pi].cd >= 0 && st->iface_cd_comp >= 0 &&
        m->point[pi].cd != st->iface_cd_comp)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "interface grid %d: output coordinate system %d in "
                          "%s but %d in %s: the decks do not match (give both "
                          "in the same system)",
                          c->interface_grid, m->point[pi].cd,
                          c->spacecraft_modes, st->iface_cd_comp,
                          c->composite_modes);
    if (km && (s = spacecraft_km(st, m, e)))
        return gm_err_prefix(e, "spacecraft from K and M (method §1): ");
    if (!st->phi_R_pt && (s = spacecraft_rigid_geometry(st, m, e)))
        return s;
    return spacecraft_finish(st, m, e);
}

/* issue 17: the rigid-body motions T_if (n_i x 6) of the interface DOFs
 * about the reference grid ([inputs] interface_resultant_grid, default the
 * first interface grid), from the spacecraft modes file's grid
 * geometry (OP2 GEOM1 / BGPDT, HDF5 GRID), for the resultant interface
 * force (core/iface.h).  Needs every interface grid in the geometry in the
 * basic system (cp 0) with its output system basic (cd 0), as the
 * one-grid geometric phi_R; otherwise no T_if, and the log says which
 * grid stopped it (the run then has no interface force bounds). */
static int spacecraft_iface_resultant(run_state *st, const gm_modeset *m,
                                      gm_err *e)
{
    const gm_job *c = st->c;
    /* a CB spacecraft has no modes file: its OTMs carry no geometry */
    const char *geo_src = c->spacecraft_modes ? c->spacecraft_modes
                                              : c->spacecraft_otm_disp;
    char why[240];
    why[0] = '\0';
    double xyz[RUN_MAX_NI * 3], ref[3] = {0, 0, 0};
    st->have_T_if = 0;
    st->if_ref_grid = c->interface_resultant_grid > 0
                          ? c->interface_resultant_grid
                          : st->dof_grid[0];
    const gm_grid *gr = NULL;
    for (int32_t k = 0; k < st->scf.ngrid && !gr; k++)
        if (st->scf.grid[k].id == st->if_ref_grid)
            gr = &st->scf.grid[k];
    if (!gr)
        snprintf(why, sizeof why, "the reference grid %d "
                 "(interface_resultant_grid) is not in its grid geometry",
                 st->if_ref_grid);
    else if (gr->cp != 0)
        snprintf(why, sizeof why, "the reference grid %d is given in "
                 "coordinate system %d (only the basic system is supported)",
                 gr->id, gr->cp);
    else
        memcpy(ref, gr->x, sizeof ref);
    for (int a = 0; a < st->ni && !why[0]; a++) {
        const gm_grid *g = NULL;
        for (int32_t k = 0; k < st->scf.ngrid && !g; k++)
            if (st->scf.grid[k].id == st->dof_grid[a])
                g = &st->scf.grid[k];
        int pi = gm_modeset_point_index(m, st->dof_grid[a]);
        int cd = pi >= 0 && m->point[pi].cd >= 0 ? m->point[pi].cd
                 : g                             ? g->cd
                                                 : 0;
        if (!g)
            snprintf(why, sizeof why, "interface grid %d is not in its "
                     "grid geometry", st->dof_grid[a]);
        else if (g->cp != 0 || cd != 0 || st->dof_cd[a] > 0)
            snprintf(why, sizeof why, "interface grid %d uses coordinate "
                     "systems cp %d / cd %d (%d in %s; only the basic "
                     "system is supported)", g->id, g->cp, cd,
                     st->dof_cd[a], c->composite_modes);
        else
            memcpy(xyz + 3 * a, g->x, sizeof g->x);
    }
    gm_err e2;
    gm_err_clear(&e2);
    if (!why[0] && iface_rigid_transform(st->ni, xyz, st->dof_comp, ref,
                                         st->T_if, &e2))
        snprintf(why, sizeof why, "%s", e2.msg);
    if (why[0] && c->line[JOB_K_INTERFACE_RESULTANT_GRID])
        return gm_err_set(e, GMSS_E_ARG, "[inputs] interface_resultant_grid "
                          "= %d (line %d): the resultant about it needs the "
                          "grids' positions from %s: %s", st->if_ref_grid,
                          c->line[JOB_K_INTERFACE_RESULTANT_GRID],
                          geo_src, why);
    if (why[0]) {
        gm_logf(st->log, GMSS_LOG_WARNING, "multi-point interface (%d "
                "grids): no interface force bounds: the resultant about grid "
                "%d needs the interface grids' positions from %s: %s",
                st->ngrid, st->if_ref_grid, geo_src, why);
        return GMSS_OK;
    }
    st->have_T_if = 1;
    gm_logf(st->log, GMSS_LOG_INFO, "multi-point interface (%d grids): the "
            "interface force is bounded as its resultant force and moment "
            "about grid %d (grid geometry of %s; doc/recovery.md)",
            st->ngrid, st->if_ref_grid, geo_src);
    return GMSS_OK;
}

/* issue 17, a multi-point interface: the grids' output systems against
 * the composite's, the boundary stiffness K_bb.  Modal-table route: K_bb
 * from spacecraft_boundary_stiffness, no truncation data (phi_R at every
 * point is not a rigid-body motion there and the tables have none).  K/M
 * route (spacecraft_k / spacecraft_m): M_ii, m_si, K_bb, phi_R at every
 * point and DTM_static from the matrices (spacecraft_km), the tables
 * compared when given. */
static int spacecraft_multipoint(run_state *st, gm_modeset *m, gm_err *e)
{
    const gm_job *c = st->c;
    int km = c->spacecraft_k && c->spacecraft_m;
    for (int a = 0; a < st->ni; a++) {
        int pi = gm_modeset_point_index(m, st->dof_grid[a]);
        if (pi >= 0 && m->point[pi].cd >= 0 && st->dof_cd[a] >= 0 &&
            m->point[pi].cd != st->dof_cd[a])
            return gm_err_set(e, GMSS_E_FORMAT,
                              "interface grid %d: output coordinate system "
                              "%d in %s but %d in %s: the decks do not match "
                              "(give both in the same system)",
                              st->dof_grid[a], m->point[pi].cd,
                              c->spacecraft_modes ? c->spacecraft_modes
                                                  : c->spacecraft_otm_disp,
                              st->dof_cd[a],
                              c->composite_modes);
    }
    int s = GMSS_OK;
    int cbm = c->spacecraft_cb_k != NULL; /* K_bb from the CB matrices */
    if (cbm && c->spacecraft_boundary_stiffness) {
        /* session 13: the table is compared with the CB K_bb, as the K/M
           route compares it (RUN_KM_TAB_TOL) */
        double *Kt = gm_calloc_array((size_t)st->ni * st->ni, sizeof *Kt);
        if (!Kt)
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        s = run_read_iface_matrix(st, c->spacecraft_boundary_stiffness,
                                  "spacecraft boundary stiffness", Kt, e);
        double dK = 0, Kbig = 0;
        for (int k = 0; !s && k < st->ni * st->ni; k++) {
            dK = fmax(dK, fabs(Kt[k] - st->K_bbs[k]));
            Kbig = fmax(Kbig, fabs(st->K_bbs[k]));
        }
        free(Kt);
        if (s)
            return s;
        double rK = dK / fmax(Kbig, 1e-300);
        gm_logf(st->log, rK > RUN_KM_TAB_TOL ? GMSS_LOG_WARNING
                                             : GMSS_LOG_INFO,
                "Craig-Bampton spacecraft: K_bb of %s and %s differ by %.3g "
                "of the largest entry (tolerance %g): the CB K_bb is used",
                c->spacecraft_cb_k, c->spacecraft_boundary_stiffness, rK,
                RUN_KM_TAB_TOL);
        run_js_set(st, run_js_obj(st, st->js, "spacecraft_cb"),
                   "K_bb_vs_table", run_js_num("%.3e", rK));
    } else if (c->spacecraft_boundary_stiffness) {
        st->K_bbs = gm_calloc_array((size_t)st->ni * st->ni, sizeof(double));
        if (!st->K_bbs)
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        s = run_read_iface_matrix(st, c->spacecraft_boundary_stiffness,
                                  "spacecraft boundary stiffness", st->K_bbs,
                                  e);
        if (s)
            return s;
    }
    if (km && (s = spacecraft_km(st, m, e)))
        return gm_err_prefix(e, "spacecraft from K and M (method §1, %d "
                             "grids): ", st->ngrid);
    if ((s = spacecraft_iface_resultant(st, m, e)))
        return s;
    if (!st->K_bbs) /* job_check_multipoint requires one or the other */
        return gm_err_set(e, GMSS_E_ARG, "multi-point interface: no "
                          "boundary stiffness of the new spacecraft");
    /* session 13: a redundant interface strains the spacecraft (K_bb u_b):
       the member loads of u_b are not in the method's item */
    if (m->nelemres > 0)
        gm_logf(st->log, GMSS_LOG_WARNING,
                "multi-point interface (%d grids): the member loads are "
                "sum_s C phi_s q_s, relative to the interface motion; they "
                "omit C phi_R u_b, the loads of the interface's own "
                "deformation (u_b, not bounded by the method; gmss verify "
                "omits it too): on the multi-point sample up to 11 %% of the "
                "largest member load (doc/recovery.md \"LTM_static with "
                "several grids\")", st->ngrid);
    if (!st->phi_R_pt && c->spacecraft_ltm && !km) /* session 13 */
        gm_logf(st->log, GMSS_LOG_WARNING,
                "multi-point interface (%d grids, n_i = %d): no acceleration "
                "truncation correction (the new spacecraft's constraint modes "
                "phi_R at every point are not in the modal-table route: give "
                "spacecraft_k / spacecraft_m); grid accelerations are "
                "relative to the interface motion; the displacement and "
                "member-load corrections come from spacecraft_ltm %s",
                st->ngrid, st->ni, c->spacecraft_ltm);
    else if (!st->phi_R_pt)
        gm_logf(st->log, GMSS_LOG_WARNING,
                "multi-point interface (%d grids, n_i = %d): no truncation "
                "corrections (%s); grid accelerations are relative to the "
                "interface motion", st->ngrid, st->ni,
                km ? "phi_R from K and M not complete: see above"
                   : "the new spacecraft's constraint modes phi_R at every "
                     "point are not in the modal-table route: give "
                     "spacecraft_k / spacecraft_m");
    else if (cbm)
        gm_logf(st->log, GMSS_LOG_INFO,
                "multi-point interface (%d grids, n_i = %d): truncation data "
                "from the Craig-Bampton model: phi_R (the displacement OTM's "
                "b-set columns), DTM_static and LTM_static (its q-set "
                "static responses) at every point of %s", st->ngrid, st->ni,
                c->spacecraft_otm_disp);
    else
        gm_logf(st->log, GMSS_LOG_INFO,
                "multi-point interface (%d grids, n_i = %d): truncation data "
                "from K and M: phi_R (Guyan constraint modes) and DTM_static "
                "at every point of %s", st->ngrid, st->ni,
                c->spacecraft_modes);
    return spacecraft_finish(st, m, e);
}

/* run_load_spacecraft's end, for both routes: the LTM run, the OGPWG
 * check, the summary. */
static int spacecraft_finish(run_state *st, gm_modeset *m, gm_err *e)
{
    const gm_job *c = st->c;
    int s, S = st->S;
    if (c->spacecraft_ltm && (s = run_spacecraft_ltm(st, m, e)))
        return s;
    if ((s = spacecraft_gpwg(st, m, e)))
        return s;
    json_t *jt = run_js_obj(st, st->js, "truncation_data");
    run_js_set(st, jt, "phi_R",
               run_js_str(st->phi_R_src ? st->phi_R_src : "none"));
    if (st->ltm_i) {
        /* a CB spacecraft's come from its matrices (spacecraft_cb_static) */
        run_js_set(st, jt, "ltm_static",
                   run_js_str(c->spacecraft_ltm ? c->spacecraft_ltm
                                                : "Craig-Bampton"));
        json_t *ju = run_js_arr(st, jt, "ltm_subcases");
        for (int a = 0; a < st->ni && c->spacecraft_ltm; a++)
            run_js_add(st, ju, json_integer(c->ltm_subcases[a]));
        run_js_set(st, jt, "ltm_accel", run_js_num("%.9g", c->ltm_accel));
        run_js_set(st, jt, "ltm_blocks", json_integer(st->ltm_nblk));
        run_js_set(st, jt, "ltm_blocks_missing", json_integer(st->ltm_nmiss));
        run_js_set(st, jt, "dtm_static", json_boolean(st->dtm_i != NULL));
    } else {
        run_js_set(st, jt, "ltm_static", run_js_str("none"));
    }
    int nblk = m->nelemres;
    gm_logf(st->log, GMSS_LOG_INFO,
            "new spacecraft: %d cantilevered modes (%.4g .. %.4g Hz), %d "
            "points, %d element-result blocks, mass %.6g",
            S, st->omega_s[0] / TWO_PI, st->omega_s[S - 1] / TWO_PI,
            m->npoint, nblk, run_iface_mass(st, st->M_ii));
    json_t *js = run_js_obj(st, st->js, "spacecraft");
    run_js_set(st, js, "modes", json_integer(S));
    run_js_set(st, js, "points", json_integer(m->npoint));
    run_js_set(st, js, "element_blocks", json_integer(nblk));
    run_js_set(st, js, "mass", run_js_num("%.9g", run_iface_mass(st, st->M_ii)));
    /* issue 17: where m_si came from (the table's path, "MEFFMASS
       MPFACS", K/M or the Craig-Bampton matrices) */
    run_js_set(st, js, "m_si_from",
               run_js_str(c->spacecraft_cb_k ? "Craig-Bampton"
                          : c->spacecraft_k && c->spacecraft_m ? "K/M"
                          : st->m_si_src ? st->m_si_src
                                         : "table"));
    return GMSS_OK;
}

/* Bound cases: forms x LV rules x SC rules, the job's tuning. */
