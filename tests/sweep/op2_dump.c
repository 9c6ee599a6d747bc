/* op2_dump.c — gmss's reading of one result file as JSON, for
 * tests/sweep/op2_sweep.py: per mode set the subcase, source table, mode
 * ids, eigenvalues, cycles, generalized masses, point ids and kinds and
 * every shape component; the grids (id, cp, x1 x2 x3, cd).
 *
 *   op2_dump FILE OUT.json      (a failed read: {"ok": false}, message on
 *                                stderr; exit status 0 either way)
 */
#include "io/detect.h"
#include "core/modeset.h"
#include <stdio.h>
#include <math.h>
static void num(FILE *o, double x) { if (isfinite(x)) fprintf(o, "%.17g", x); else fprintf(o, "null"); }
int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: op2_dump FILE OUT.json\n");
        return 2;
    }
    gm_read_opts ro; gm_read_opts_default(&ro);
    ro.want_elements = 0; ro.want_matrices = 0;
    gm_file f; gm_err e; gm_err_clear(&e);
    FILE *o = fopen(argv[2], "w");
    if (!o) {
        perror(argv[2]);
        return 1;
    }
    int rc = gm_read_any(argv[1], &ro, &f, &e);
    if (rc) {
        fprintf(o, "{\"ok\": false, \"error\": \"%d\"}\n", rc);
        fprintf(stderr, "%s\n", e.msg);
        fclose(o);
        return 0;
    }
    fprintf(o, "{\"ok\": true, \"sets\": [");
    for (int s = 0; s < f.nset; s++) {
        gm_modeset *m = &f.set[s];
        fprintf(o, "%s{\"subcase\": %d, \"table\": \"%s\", \"modes\": [", s ? "," : "", m->subcase, m->source_table);
        for (int k = 0; k < m->nmode; k++) fprintf(o, "%s%d", k ? "," : "", m->mode[k].id);
        fprintf(o, "], \"eig\": [");
        for (int k = 0; k < m->nmode; k++) { if (k) fputc(',', o); num(o, m->mode[k].eigenvalue); }
        fprintf(o, "], \"cycles\": [");
        for (int k = 0; k < m->nmode; k++) { if (k) fputc(',', o); num(o, m->mode[k].cycles); }
        fprintf(o, "], \"genmass\": [");
        for (int k = 0; k < m->nmode; k++) { if (k) fputc(',', o); num(o, m->mode[k].genmass); }
        fprintf(o, "], \"nodes\": [");
        for (int p = 0; p < m->npoint; p++) fprintf(o, "%s%d", p ? "," : "", m->point[p].id);
        fprintf(o, "], \"kind\": [");
        for (int p = 0; p < m->npoint; p++) fprintf(o, "%s%d", p ? "," : "", m->point[p].kind);
        fprintf(o, "], \"data\": [");
        for (int k = 0; gm_modeset_has_shapes(m) && k < m->nmode; k++) {
            fprintf(o, "%s[", k ? "," : "");
            for (int p = 0; p < m->npoint; p++) {
                fprintf(o, "%s[", p ? "," : "");
                for (int c = 0; c < 6; c++) { if (c) fputc(',', o); num(o, gm_shape_at(m, ((size_t)k * m->npoint + p) * 6 + c)); }
                fputc(']', o);
            }
            fputc(']', o);
        }
        fprintf(o, "]}");
    }
    fprintf(o, "], \"grid\": {");
    for (int g = 0; g < f.ngrid; g++) {
        fprintf(o, "%s\"%d\": [%d,", g ? "," : "", f.grid[g].id, f.grid[g].cp);
        for (int c = 0; c < 3; c++) { num(o, f.grid[g].x[c]); fputc(',', o); }
        fprintf(o, "%d]", f.grid[g].cd);
    }
    fprintf(o, "}}\n");
    fclose(o);
    gm_file_free(&f);
    return 0;
}
