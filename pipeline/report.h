/* railwear pipeline — `railwear report DIR`: report.html of a run directory (issue 7).
 *
 * A report is built from sections, one per run kind (sim, campaign, gap). rw_report_run
 * detects the kind from the files in DIR (table `kinds` in report.c: a detect function and a
 * build function per kind), lets the
 * kind's builder add summary rows, headlines, notes and figures, and writes DIR/report.html
 * atomically: self-contained (inline SVG and CSS, no script, no network), the summary table first,
 * then the headlines, then the figures. Every figure is also saved as DIR/plots/NAME.svg, .png and
 * .csv (its data). Errors: DYN_EINPUT (not a run directory, unreadable run file: message names it),
 * DYN_EIO, DYN_ENOMEM. */
#ifndef RW_REPORT_H
#define RW_REPORT_H

#include "plot.h"

#include <stddef.h>

typedef struct rw_report rw_report;

/* Directory of the run (where report.html and plots/ go). */
const char *rw_report_dir(const rw_report *r);
/* Summary table row (value may contain no markup; it is escaped). */
int rw_report_row(rw_report *r, const char *key, const char *value);
int rw_report_rowf(rw_report *r, const char *key, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* Headline sentence shown in bold under the table (escaped). */
int rw_report_headline(rw_report *r, const char *text);
/* Paragraph (escaped) placed at the current position among the figures. */
int rw_report_note(rw_report *r, const char *text);
/* Saves f as DIR/plots/<name>.{svg,png,csv} and places its SVG inline with a caption; name is the
 * element id ("fig-<name>") and must be [a-z0-9_-]. Takes ownership of f (freed, also on error). */
int rw_report_figure(rw_report *r, rw_figure *f, const char *name, const char *caption);

/* Run kinds. detect returns 1 if dir holds that kind of run. build fills the report. */
typedef struct {
    const char *name;
    int (*detect)(const char *dir);
    int (*build)(rw_report *r, const char *dir);
} rw_report_kind;

int rw_report_detect_campaign(const char *dir);
int rw_report_build_campaign(rw_report *r, const char *dir);
int rw_report_detect_gap(const char *dir);
int rw_report_build_gap(rw_report *r, const char *dir);
int rw_report_detect_sim(const char *dir);
/* Campaign: wear rate over the leading wheels' profiles by curve class, from the newest
 * profiles/stepNNNN_wear_rates.csv.gz up to last_step (a note if there is none). */
/* Sim and campaign: contact points vs lateral shift and delta-r / conicity vs amplitude from
 * contact_geometry.csv and conicity.csv (a note if absent); figures named PREFIX_contact_points and
 * PREFIX_conicity; what names the wheelset in titles ("leading wheelset"). */
int rw_report_contact_figures(rw_report *r, const char *dir, const char *prefix, const char *what);
int rw_report_wear_rates_figure(rw_report *r, const char *dir, int last_step, double last_km);
int rw_report_build_sim(rw_report *r, const char *dir);

/* Detects the kind of dir, builds and writes dir/report.html; *kind (may be NULL) gets the kind name.
 * DYN_EINPUT "DIR: not a railwear run directory ..." if no kind matches. */
int rw_report_run(const char *dir, const char **kind);

/* ---- helpers for the section builders ---- */

/* A CSV table read whole: header names and, per column, numbers (NaN where a field is not a number)
 * and the raw text. Reads plain or gzip files (zlib). */
typedef struct {
    size_t ncol, nrow;
    char **names;
    double **num;   /* num[col][row] */
    char ***text;   /* text[col][row] */
} rw_table;

int rw_table_read(rw_table *t, const char *path);
void rw_table_free(rw_table *t);
/* Column index by name, -1 if absent. */
int rw_table_col(const rw_table *t, const char *name);

/* summary.json flattened to "key" / "a.b" / "list[0].c" = scalar text (strings unquoted). */
typedef struct {
    size_t n;
    char **key, **value;
} rw_kv;

int rw_kv_read_json(rw_kv *kv, const char *path);
void rw_kv_free(rw_kv *kv);
/* Value of key, NULL if absent. */
const char *rw_kv_get(const rw_kv *kv, const char *key);
/* Value of key as a number; def if absent or not a number. */
double rw_kv_num(const rw_kv *kv, const char *key, double def);

/* 1 if dir/name exists as a regular file. */
int rw_report_has_file(const char *dir, const char *name);

#endif
