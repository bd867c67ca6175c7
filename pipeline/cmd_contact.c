/* railwear contact — rigid contact table of a wheel/rail pair over lateral shifts, as CSV with one
 * row per shift and contact point. */
#include "cli.h"

#include "dyn/contact_table.h"
#include "dyn/error.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static const char usage[] =
    "usage: railwear contact --wheel W --rail R [geometry options] [--y MIN:MAX:STEP] [--yaw RAD]\n"
    "                        [--gap-max MM] [--level] --out table.csv\n"
    "Rigid contact of a wheelset (same wheel and rail profile left and right) for each lateral shift\n"
    "y (+ to the right; default -10:10:0.1 mm): wheelset roll and axle height, and every contact\n"
    "point with a gap up to --gap-max (default 1 mm). Contact jumps get extra rows on both sides.\n"
    "--level holds the wheelset level (roll 0) with each wheel on its own rail.\n"
    "geometry options:\n";

static const char header[] =
    "y_mm,yaw_rad,roll_rad,z_axle_mm,dr_mm,side,point,primary,gap_mm,x_track_mm,y_track_mm,z_track_mm,"
    "y_wheel_mm,z_wheel_mm,y_rail_mm,z_rail_mm,rolling_radius_mm,contact_angle_rad,curv_wheel_per_mm,"
    "curv_rail_per_mm,A_per_mm,B_per_mm\n";

/* The numbers of one CSV row in header order (side, point and primary are not doubles: NAN_SKIP). */
#define NAN_SKIP 0.0
static int check_finite_table(const dyn_contact_table *t, const char *path)
{
    static const char *const cols[] = {"y_mm", "yaw_rad", "roll_rad", "z_axle_mm", "dr_mm", "side", "point",
                                       "primary", "gap_mm", "x_track_mm", "y_track_mm", "z_track_mm",
                                       "y_wheel_mm", "z_wheel_mm", "y_rail_mm", "z_rail_mm", "rolling_radius_mm",
                                       "contact_angle_rad", "curv_wheel_per_mm", "curv_rail_per_mm", "A_per_mm",
                                       "B_per_mm"};
    for (size_t i = 0; i < dyn_contact_table_size(t); i++) {
        const dyn_contact_row *r = dyn_contact_table_row(t, i);
        for (int s = 0; s < 2; s++)
            for (int k = 0; k < r->side[s].n; k++) {
                const dyn_contact_point *p = &r->side[s].pt[k];
                const double v[] = {r->y_mm, r->pose.yaw_rad, r->pose.roll_rad, r->pose.z_axle_mm, r->dr_mm,
                                    NAN_SKIP, NAN_SKIP, NAN_SKIP, p->gap_mm, p->x_track, p->y_track, p->z_track,
                                    p->y_wheel, p->z_wheel, p->y_rail, p->z_rail, p->rolling_radius_mm,
                                    p->contact_angle_rad, p->curv_wheel_lat, p->curv_rail_lat, p->A, p->B};
                for (size_t c = 0; c < sizeof v / sizeof v[0]; c++)
                    if (!isfinite(v[c]))
                        return dyn_error_set(DYN_ENUMERIC, path, 0, "refusing to write a non-finite value (%g) in "
                                             "column '%s' (y = %g mm): table not written", v[c], cols[c], r->y_mm);
            }
    }
    return 0;
}

static int write_table(const dyn_contact_table *t, const char *path)
{
    /* checked before the file is created, so that a refused table leaves nothing behind */
    int frc = check_finite_table(t, path);
    if (frc) return frc;
    char tmp[4096];
    if (snprintf(tmp, sizeof tmp, "%s.tmp", path) >= (int)sizeof tmp)
        return dyn_error_set(DYN_EINVAL, path, 0, "path too long");
    FILE *f = fopen(tmp, "w");
    if (!f) return dyn_error_set(DYN_EIO, path, 0, "cannot write: %s", strerror(errno));
    fputs(header, f);
    for (size_t i = 0; i < dyn_contact_table_size(t); i++) {
        const dyn_contact_row *r = dyn_contact_table_row(t, i);
        for (int s = 0; s < 2; s++)
            for (int k = 0; k < r->side[s].n; k++) {
                const dyn_contact_point *p = &r->side[s].pt[k];
                fprintf(f, "%.6f,%.6g,%.9g,%.6f,%.6f,%s,%d,%d,%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.6f,"
                        "%.6g,%.6g,%.6g,%.6g\n",
                        r->y_mm, r->pose.yaw_rad, r->pose.roll_rad, r->pose.z_axle_mm, r->dr_mm, s ? "right" : "left",
                        k, k == r->side[s].primary, p->gap_mm, p->x_track, p->y_track, p->z_track, p->y_wheel,
                        p->z_wheel, p->y_rail, p->z_rail, p->rolling_radius_mm, p->contact_angle_rad,
                        p->curv_wheel_lat, p->curv_rail_lat, p->A, p->B);
            }
    }
    int bad = ferror(f);
    if (fclose(f) || bad || rename(tmp, path)) {
        remove(tmp);
        return dyn_error_set(DYN_EIO, path, 0, "write failed: %s", strerror(errno));
    }
    return 0;
}

int rw_cmd_contact(int argc, char **argv)
{
    rw_geometry_args geo;
    rw_geometry_args_init(&geo);
    double ymin = -10, ymax = 10, step = 0.1, yaw = 0, gap_max = 1.0;
    const char *out = NULL;
    int level = 0;
    if (rw_wants_help(argc, argv)) {
        printf("%s%s", usage, rw_geometry_help);
        return 0;
    }
    for (int i = 1; i < argc;) {
        int g = rw_geometry_option("contact", argc, argv, &i, &geo);
        if (g < 0) return RW_EXIT_INPUT;
        if (g > 0) continue;
        const char *o = argv[i];
        if (!strcmp(o, "--level")) {
            level = 1, i++;
            continue;
        }
        if (i + 1 >= argc) return rw_usage_error("contact", "unknown option or missing value: '%s'", o);
        const char *v = argv[i + 1];
        if (!strcmp(o, "--y")) {
            if (rw_parse_range(v, &ymin, &ymax, &step))
                return rw_usage_error("contact", "--y expects MIN:MAX:STEP in mm, got '%s'", v);
        } else if (!strcmp(o, "--yaw")) {
            if (rw_parse_double(v, &yaw)) return rw_usage_error("contact", "--yaw expects rad, got '%s'", v);
        } else if (!strcmp(o, "--gap-max")) {
            if (rw_parse_double(v, &gap_max) || !(gap_max > 0))
                return rw_usage_error("contact", "--gap-max expects mm > 0, got '%s'", v);
        } else if (!strcmp(o, "--out")) {
            out = v;
        } else {
            return rw_usage_error("contact", "unknown option '%s' (see --help)", o);
        }
        i += 2;
    }
    if (!out) return rw_usage_error("contact", "--out FILE is required");
    dyn_contact_geom *g = NULL;
    int ec = rw_geometry_build("contact", &geo, &g);
    if (ec) return ec;
    dyn_contact_table *t = NULL;
    int rc = dyn_contact_table_build(&t, g, ymin, ymax, step, yaw, gap_max, level ? DYN_TABLE_LEVEL : DYN_TABLE_ROLL_FREE);
    if (rc == 0) rc = write_table(t, out);
    dyn_contact_table_free(t);
    dyn_contact_geom_free(g);
    return rc ? rw_report_error("contact", rc) : 0;
}
