/* railwear pipeline — contact_geometry.csv and conicity.csv of a run (see contact_geometry.h). */
#define _POSIX_C_SOURCE 200809L
#include "contact_geometry.h"

#include "dyn/conicity.h"
#include "dyn/error.h"
#include "output_files.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define Y_MAX_MM 10.0      /* lateral shifts written: -10..10 mm, the range of `railwear contact` */
#define Y_STEP_MM 0.1
#define GAP_MAX_MM 0.5     /* contact candidates written: within 0.5 mm of touching */
#define DR_SAMPLE_MM 0.01  /* Δr resampling for the conicity, as `railwear conicity` */
#define AMP_STEP_MM 0.25   /* conicity table step */
#define AMP_MAX_MM 8.0

dyn_track_geom rw_vehicle_track_geom(const dyn_vehicle *v, double gauge_mm)
{
    dyn_track_geom g = DYN_TRACK_GEOM_INIT;
    g.gauge_mm = gauge_mm;
    g.b2b_mm = v->b2b_mm;
    g.flange_back_y_mm = v->flange_back_y_mm;
    g.r0_mm = v->r0_mm;
    return g;
}

int rw_mounted_rail(const dyn_profile *upright, double incline_rad, dyn_profile **out)
{
    int rc = dyn_profile_copy(out, upright);
    if (rc == 0 && incline_rad != 0) rc = dyn_profile_rotate(*out, incline_rad);
    if (rc) {
        dyn_profile_free(*out);
        *out = NULL;
    }
    return rc;
}

int rw_dr_sample(const dyn_contact_table *t, double y_max_mm, double sample_mm, double **y_out, double **dr_out,
                 size_t *n_out, double *e_mm)
{
    size_t n = (size_t)lround(2 * y_max_mm / sample_mm) + 1;
    double *y = malloc(n * sizeof *y), *dr = malloc(n * sizeof *dr);
    int rc = (!y || !dr) ? dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory") : 0;
    for (size_t i = 0; rc == 0 && i < n; i++) {
        dyn_contact_row row;
        y[i] = i + 1 == n ? y_max_mm : -y_max_mm + (double)i * sample_mm;
        rc = dyn_contact_table_eval(t, y[i], &row);
        dr[i] = row.dr_mm;
        if (rc == 0 && fabs(y[i]) < 0.5 * sample_mm) {
            const dyn_contact_point *l = &row.side[0].pt[row.side[0].primary];
            const dyn_contact_point *r = &row.side[1].pt[row.side[1].primary];
            *e_mm = 0.5 * (r->y_track - l->y_track);
        }
    }
    if (rc) {
        free(y), free(dr);
        return rc;
    }
    *y_out = y, *dr_out = dr, *n_out = n;
    return 0;
}

/* Every number written must be finite (output hygiene): the first that is not aborts the file. */
static int put(FILE *f, const char *path, const char *col, double v, const char *fmt)
{
    if (!isfinite(v))
        return dyn_error_set(DYN_ENUMERIC, path, 0, "refusing to write a non-finite value in column '%s'", col);
    fprintf(f, fmt, v);
    return 0;
}

static int table_rows(FILE *f, const char *path, const char *label, const dyn_contact_table *t)
{
    int rc = 0;
    for (size_t i = 0; rc == 0 && i < dyn_contact_table_size(t); i++) {
        const dyn_contact_row *r = dyn_contact_table_row(t, i);
        for (int s = 0; rc == 0 && s < 2; s++)
            for (int k = 0; rc == 0 && k < r->side[s].n; k++) {
                const dyn_contact_point *p = &r->side[s].pt[k];
                if (p->gap_mm > GAP_MAX_MM) continue;
                fprintf(f, "%s,", label);
                rc = put(f, path, "y_mm", r->y_mm, "%.4f,");
                if (rc == 0) rc = put(f, path, "roll_rad", r->pose.roll_rad, "%.6e,");
                if (rc == 0) rc = put(f, path, "dr_mm", r->dr_mm, "%.5f,");
                fprintf(f, "%s,%d,", s ? "right" : "left", k == r->side[s].primary);
                if (rc == 0) rc = put(f, path, "gap_mm", p->gap_mm, "%.5f,");
                if (rc == 0) rc = put(f, path, "y_wheel_mm", p->y_wheel, "%.4f,");
                if (rc == 0) rc = put(f, path, "y_rail_mm", p->y_rail, "%.4f,");
                if (rc == 0) rc = put(f, path, "y_track_mm", p->y_track, "%.4f,");
                if (rc == 0) rc = put(f, path, "contact_angle_rad", p->contact_angle_rad, "%.6f,");
                if (rc == 0) rc = put(f, path, "rolling_radius_mm", p->rolling_radius_mm, "%.4f\n");
            }
    }
    return rc;
}

static int conicity_rows(FILE *f, const char *path, const char *label, const dyn_contact_table *t, double r0_mm)
{
    double *y = NULL, *dr = NULL, e = 750.0;
    size_t n = 0;
    int rc = rw_dr_sample(t, Y_MAX_MM, DR_SAMPLE_MM, &y, &dr, &n, &e);
    if (rc) return rc;
    dyn_conicity_opts o = DYN_CONICITY_OPTS_INIT;
    o.e_r0 = e * r0_mm;
    dyn_conicity *c = NULL;
    if (dyn_conicity_create(&c, y, dr, n, &o)) {
        /* e.g. a worn wheelset whose Δr has no stable zero: a fact about the profiles, not an error */
        fprintf(f, "# %s: no equivalent conicity (%s)\n", label, dyn_error_message());
        free(y), free(dr);
        return 0;
    }
    double amax = fmin(AMP_MAX_MM, dyn_conicity_max_amplitude(c));
    for (int i = 1; rc == 0 && i * AMP_STEP_MM <= amax + 1e-9; i++) {
        dyn_conicity_result res;
        if (dyn_conicity_eval(c, i * AMP_STEP_MM, NULL, &res)) break; /* beyond the reachable amplitudes */
        fprintf(f, "%s,", label);
        rc = put(f, path, "amplitude_mm", i * AMP_STEP_MM, "%.2f,");
        if (rc == 0) rc = put(f, path, "tan_gamma_e", res.tan_gamma_e, "%.6f,");
        if (rc == 0) rc = put(f, path, "y0_mm", res.y0, "%.4f,");
        /* an infinite wavelength (tanγe = 0 on a flat Δr) is written as an empty field */
        if (rc == 0 && isfinite(res.wavelength_mm)) fprintf(f, "%.3f\n", res.wavelength_mm / 1000.0);
        else if (rc == 0) fputc('\n', f);
    }
    dyn_conicity_free(c);
    free(y), free(dr);
    return rc;
}

/* One set's rows of both files, in memory: a campaign keeps the new wheelset's from step to step. */
struct rw_geometry_rows {
    char *g, *c;
    size_t gl, cl;
};

int rw_geometry_rows_build(const rw_geometry_set *set, const dyn_track_geom *track, const char *geometry_path,
                           const char *conicity_path, rw_geometry_rows **out)
{
    rw_geometry_rows *r = *out = calloc(1, sizeof *r);
    if (!r) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    FILE *g = open_memstream(&r->g, &r->gl), *c = open_memstream(&r->c, &r->cl);
    dyn_contact_geom *geo = NULL;
    dyn_contact_table *t = NULL;
    int rc = (!g || !c) ? dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory") : 0;
    if (rc == 0) rc = dyn_contact_geom_create(&geo, set->wheel[0], set->wheel[1], set->rail[0], set->rail[1], track);
    if (rc == 0) rc = dyn_contact_table_build(&t, geo, -Y_MAX_MM, Y_MAX_MM, Y_STEP_MM, 0.0, 1.0, DYN_TABLE_ROLL_FREE);
    if (rc == 0) rc = table_rows(g, geometry_path, set->label, t);
    if (rc == 0) rc = conicity_rows(c, conicity_path, set->label, t, track->r0_mm);
    dyn_contact_table_free(t);
    dyn_contact_geom_free(geo);
    if (g) fclose(g);
    if (c) fclose(c);
    if (rc) {
        rw_geometry_rows_free(r);
        *out = NULL;
    }
    return rc;
}

void rw_geometry_rows_free(rw_geometry_rows *r)
{
    if (!r) return;
    free(r->g), free(r->c);
    free(r);
}

int rw_contact_geometry_write_rows(const char *geometry_path, const char *conicity_path,
                                   const rw_geometry_rows *const *rows, size_t n)
{
    char *gb = NULL, *cb = NULL;
    size_t gl = 0, cl = 0;
    FILE *g = open_memstream(&gb, &gl), *c = open_memstream(&cb, &cl);
    int rc = (!g || !c) ? dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory") : 0;
    if (rc == 0) {
        fprintf(g, "set,y_mm,roll_rad,dr_mm,side,primary,gap_mm,y_wheel_mm,y_rail_mm,y_track_mm,contact_angle_rad,"
                   "rolling_radius_mm\n");
        fprintf(c, "# equivalent conicity, EN 15302 integration method, rigid wheelset free to roll\n"
                   "set,amplitude_mm,tan_gamma_e,y0_mm,wavelength_m\n");
        for (size_t k = 0; k < n; k++) fwrite(rows[k]->g, 1, rows[k]->gl, g), fwrite(rows[k]->c, 1, rows[k]->cl, c);
    }
    if (g) fclose(g);
    if (c) fclose(c);
    if (rc == 0) rc = rw_atomic_write(geometry_path, gb, gl);
    if (rc == 0) rc = rw_atomic_write(conicity_path, cb, cl);
    free(gb), free(cb);
    return rc;
}

int rw_contact_geometry_write(const char *geometry_path, const char *conicity_path, const rw_geometry_set *sets,
                              size_t n, const dyn_track_geom *track)
{
    rw_geometry_rows **rows = calloc(n ? n : 1, sizeof *rows);
    if (!rows) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    int rc = 0;
    for (size_t k = 0; rc == 0 && k < n; k++)
        rc = rw_geometry_rows_build(&sets[k], track, geometry_path, conicity_path, &rows[k]);
    if (rc == 0)
        rc = rw_contact_geometry_write_rows(geometry_path, conicity_path, (const rw_geometry_rows *const *)rows, n);
    for (size_t k = 0; k < n; k++) rw_geometry_rows_free(rows[k]);
    free(rows);
    return rc;
}
