/* No NaN/Inf in an output file (issue 8, numerical hygiene): every writer refuses a non-finite value
 * with DYN_ENUMERIC and a message naming the file and the column/key, and writes nothing (an earlier
 * version of the file stays byte for byte; no temporary is left). Provoked here in the profile
 * writers (.prw, .csv), the checkpoint writer, the history writer (rw_csv_write_rows), the gzip CSV
 * and JSON writers; and the checkpoint reader refuses "nan" that sscanf would accept. */
#include "../pipeline/checkpoint.c"
#include "../pipeline/output_files.c"

#include "dyn/profile_builtin.h"
#include "dyn/profile_io.h"
#include "testing.h"

#include <dirent.h>
#include <string.h>

static char g_dir[256];

static const char *path_in(const char *name)
{
    static char p[512];
    snprintf(p, sizeof p, "%s/%s", g_dir, name);
    return p;
}

/* whole file into a static buffer; length or -1 */
static long slurp(const char *path, char *buf, size_t cap)
{
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    size_t n = fread(buf, 1, cap, f);
    fclose(f);
    return (long)n;
}

/* number of entries in g_dir (temporaries would show up here) */
static int dir_entries(void)
{
    DIR *d = opendir(g_dir);
    int n = 0;
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) n++;
    if (d) closedir(d);
    return n;
}

static int msg_has(const char *s) { return strstr(dyn_error_message(), s) != NULL; }

/* The profile model checks points on creation, so a NaN can only reach the writer through a bug;
 * the test puts one there by writing through the const pointer. */
static void poke(const dyn_profile *p, size_t i, int z, double v)
{
    double *a = (double *)(z ? dyn_profile_z(p) : dyn_profile_y(p));
    a[i] = v;
}

static void test_profile_writer(void)
{
    static char before[1 << 20], after[1 << 20];
    dyn_profile *p = NULL;
    CHECK_OK(dyn_profile_builtin(&p, "s1002", 0.0, 0.0));
    const char *exts[] = {"w.prw", "w.csv", "w.csv.gz"};
    for (int e = 0; e < 3; e++) {
        char path[512];
        snprintf(path, sizeof path, "%s", path_in(exts[e]));
        CHECK_OK(dyn_profile_write(p, path));
        long nb = slurp(path, before, sizeof before);
        CHECK(nb > 0);
        int n0 = dir_entries();
        poke(p, 7, e == 1, NAN);
        int rc = dyn_profile_write(p, path);
        CHECK_MSG(rc == DYN_ENUMERIC, "%s: rc %d", exts[e], rc);
        CHECK_MSG(msg_has(path) && msg_has(e == 1 ? "column 'z'" : "column 'y'") && msg_has("point 8"), "%s",
                  dyn_error_message());
        CHECK(slurp(path, after, sizeof after) == nb && memcmp(before, after, (size_t)nb) == 0);
        CHECK(dir_entries() == n0);
        poke(p, 7, e == 1, INFINITY);
        CHECK(dyn_profile_write(p, path) == DYN_ENUMERIC);
        poke(p, 7, e == 1, e == 1 ? dyn_profile_z(p)[6] : dyn_profile_y(p)[6]); /* finite again */
    }
    /* a new file that is refused is not created at all */
    poke(p, 0, 0, NAN);
    CHECK(dyn_profile_write(p, path_in("new.prw")) == DYN_ENUMERIC);
    CHECK(slurp(path_in("new.prw"), before, sizeof before) < 0);
    dyn_profile_free(p);
}

static void fill_checkpoint(rw_checkpoint *c)
{
    memset(c, 0, sizeof *c);
    c->mission_crc = 0x1234abcd;
    c->step = 2;
    c->distance_km = 12.5;
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) CHECK_OK(dyn_profile_builtin(&c->wheel[k][s], "s1002", 0.5, 0.0));
    c->n_rails = 1;
    CHECK_OK(dyn_profile_builtin(&c->rail[0], "60e1", 0.5, 0.025));
    CHECK_OK(rw_checkpoint_add_row(c, "0,0.000000,0.000000,start,28.0000"));
    CHECK_OK(rw_checkpoint_add_row(c, "1,12.500000,12.500000,wheel,28.0100"));
}

static void test_checkpoint_writer(void)
{
    static char before[1 << 20], after[1 << 20];
    char path[512];
    snprintf(path, sizeof path, "%s", path_in("checkpoint.txt"));
    rw_checkpoint c;
    fill_checkpoint(&c);
    CHECK_OK(rw_checkpoint_write(path, &c));
    long nb = slurp(path, before, sizeof before);
    CHECK(nb > 0);
    int n0 = dir_entries();
    struct {
        const char *what, *msg;
    } cases[] = {{"distance", "'distance_km'"}, {"interval", "'interval'"}, {"wheel", "wheel 2 1 profile"},
                 {"rail", "rail 0 profile"}, {"row", "history row 2"}};
    for (int t = 0; t < 5; t++) {
        rw_checkpoint d;
        fill_checkpoint(&d);
        if (t == 0) d.distance_km = NAN;
        if (t == 1) d.interval_km = -INFINITY;
        if (t == 2) poke(d.wheel[2][1], 3, 1, NAN);
        if (t == 3) poke(d.rail[0], 5, 0, INFINITY);
        if (t == 4) {
            free(d.rows[1]);
            d.rows[1] = strdup("1,12.500000,12.500000,wheel,-nan");
        }
        int rc = rw_checkpoint_write(path, &d);
        CHECK_MSG(rc == DYN_ENUMERIC, "%s: rc %d", cases[t].what, rc);
        CHECK_MSG(msg_has(path) && msg_has(cases[t].msg) && msg_has("not written"), "%s: %s", cases[t].what,
                  dyn_error_message());
        CHECK_MSG(slurp(path, after, sizeof after) == nb && memcmp(before, after, (size_t)nb) == 0,
                  "%s: the previous checkpoint changed", cases[t].what);
        CHECK(dir_entries() == n0);
        rw_checkpoint_clear(&d);
    }
    /* the previous checkpoint still reads */
    rw_checkpoint r;
    CHECK_OK(rw_checkpoint_read(path, &r));
    CHECK(r.step == 2 && r.distance_km == 12.5 && r.n_rows == 2 && r.n_rails == 1);
    rw_checkpoint_clear(&r);
    rw_checkpoint_clear(&c);
}

/* "nan" with a correct checksum: sscanf accepts it, the reader must not */
static void test_checkpoint_reader_nan(void)
{
    static char text[1 << 20];
    char path[512];
    snprintf(path, sizeof path, "%s", path_in("checkpoint.txt"));
    long n = slurp(path, text, sizeof text - 64);
    CHECK(n > 0);
    text[n] = '\0';
    const char *subs[][2] = {{"distance_km 12.5\n", "distance_km nan\n"},
                             {"wheel,28.0100", "wheel,inf"},
                             {"step 2\n", "step -3\n"}};
    for (int t = 0; t < 3; t++) {
        static char mod[1 << 20];
        char *at = strstr(text, subs[t][0]);
        CHECK(at != NULL);
        if (!at) continue;
        size_t pre = (size_t)(at - text);
        char *crc = strstr(text, "crc32 ");
        size_t body_end = (size_t)(crc - text);
        size_t m = 0;
        memcpy(mod, text, pre), m = pre;
        m += (size_t)sprintf(mod + m, "%s", subs[t][1]);
        size_t rest = pre + strlen(subs[t][0]);
        memcpy(mod + m, text + rest, body_end - rest), m += body_end - rest;
        m += (size_t)sprintf(mod + m, "crc32 %08lx\n", crc32(crc32(0L, Z_NULL, 0), (const Bytef *)mod, (uInt)m));
        char p2[512];
        snprintf(p2, sizeof p2, "%s", path_in("bad-checkpoint.txt"));
        CHECK_OK(rw_atomic_write(p2, mod, m));
        rw_checkpoint r;
        int rc = rw_checkpoint_read(p2, &r);
        CHECK_MSG(rc == DYN_EINPUT && msg_has("damaged checkpoint"), "case %d: rc %d %s", t, rc, dyn_error_message());
        CHECK(r.n_rows == 0 && !r.wheel[0][0]);
        unlink(p2);
    }
}

static void test_history_writer(void)
{
    static char before[1 << 16], after[1 << 16];
    char path[512];
    snprintf(path, sizeof path, "%s", path_in("history.csv"));
    const char *header = "step,distance_km,step_km,limited_by,ws1_left_Sh_mm,ws1_left_qR_mm";
    const char *good[] = {"0,0.000000,0.000000,start,28.0000,10.7937", "1,1.5,1.5,wheel,28.0100,10.7000"};
    CHECK_OK(rw_csv_write_rows(path, header, good, 2));
    long nb = slurp(path, before, sizeof before);
    CHECK(nb == (long)(strlen(header) + strlen(good[0]) + strlen(good[1]) + 3));
    int n0 = dir_entries();
    const char *bad[][2] = {{"1,1.5,1.5,wheel,nan,10.7000", "column 'ws1_left_Sh_mm', row 2"},
                            {"1,1.5,1.5,wheel,28.0100,-inf", "column 'ws1_left_qR_mm', row 2"},
                            {"1,1e999,1.5,wheel,28.0100,10.7", "column 'distance_km', row 2"}};
    for (int t = 0; t < 3; t++) {
        const char *rows[] = {good[0], bad[t][0]};
        int rc = rw_csv_write_rows(path, header, rows, 2);
        CHECK_MSG(rc == DYN_ENUMERIC && msg_has(path) && msg_has(bad[t][1]), "rc %d: %s", rc, dyn_error_message());
        CHECK(slurp(path, after, sizeof after) == nb && memcmp(before, after, (size_t)nb) == 0);
        CHECK(dir_entries() == n0);
    }
    /* words are not numbers: "start", "wheel", "infix" pass */
    CHECK(rw_csv_nonfinite_field("0,start,wheel,infix,nano") == 0);
    CHECK(rw_csv_nonfinite_field("0,NaN") == 2);
    CHECK(rw_csv_nonfinite_field("INFINITY,1") == 1);
}

static void test_csvgz_json(void)
{
    char path[512];
    snprintf(path, sizeof path, "%s", path_in("t.csv.gz"));
    const char *cols[] = {"a", "b"};
    rw_csvgz *w = NULL;
    int n0 = dir_entries();
    CHECK_OK(rw_csvgz_open(&w, path, cols, 2));
    CHECK_OK(rw_csvgz_num(w, 1.0));
    int rc = rw_csvgz_num(w, NAN);
    CHECK_MSG(rc == DYN_ENUMERIC && msg_has(path) && msg_has("column 'b'"), "%s", dyn_error_message());
    CHECK(rw_csvgz_close(w, 1) != 0);
    CHECK(dir_entries() == n0); /* neither the file nor its temporary */

    rw_json *j = NULL;
    CHECK_OK(rw_json_create(&j));
    rw_json_begin_object(j);
    rw_json_key(j, "ok"), rw_json_num(j, 1.0);
    rw_json_key(j, "max_YQ"), rw_json_num(j, INFINITY);
    rw_json_end_object(j);
    snprintf(path, sizeof path, "%s", path_in("summary.json"));
    rc = rw_json_write_file(j, path, 1);
    CHECK_MSG(rc == DYN_ENUMERIC && msg_has(path) && msg_has("'max_YQ'") && msg_has("not written"), "%s",
              dyn_error_message());
    CHECK(dir_entries() == n0);
    rw_json_free(j);
}

int main(void)
{
    snprintf(g_dir, sizeof g_dir, "/tmp/rw_hygiene_XXXXXX");
    if (!mkdtemp(g_dir)) return 2;
    test_profile_writer();
    test_checkpoint_writer();
    test_checkpoint_reader_nan();
    test_history_writer();
    test_csvgz_json();
    /* clean up */
    DIR *d = opendir(g_dir);
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) unlink(path_in(e->d_name));
    if (d) closedir(d);
    rmdir(g_dir);
    TEST_MAIN_END();
}
