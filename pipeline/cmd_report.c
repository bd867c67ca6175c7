/* railwear report DIR — report.html with plots of a run directory (issue 7; see report.h). */
#include "cli.h"
#include "report.h"

#include "dyn/error.h"

#include <stdio.h>
#include <string.h>

static const char help[] =
    "usage: railwear report DIR\n"
    "\n"
    "Writes DIR/report.html for a run directory: the summary table first, then the plots (inline SVG,\n"
    "self-contained: no script, no network). The kind of run is detected from DIR's files:\n"
    "  campaign  (summary.json + history.csv + profiles/): Sh/Sd/qR vs distance with their limits and\n"
    "            the reprofiling interval, where the wheels wore (flange vs tread), wheel and rail\n"
    "            profiles new vs worn with the wear depth, wear rate per curve class, contact points\n"
    "            vs lateral shift and delta-r / conicity vs amplitude (new vs worn)\n"
    "  sim       (summary.json + timeseries.csv.gz): Y, Q, Y/Q of the leading wheelset along the track,\n"
    "            contact position on the wheel, dynamic gauge (flexible track), contact geometry\n"
    "  gap       (summary.json + traces.csv.gz): verdict, ranking of the effects with held-out shrink,\n"
    "            where the residual lies (zones, channels), measured/baseline/corrected traces\n"
    "Every plot is also written to DIR/plots/NAME.svg and NAME.png, with its data in NAME.csv.\n"
    "exit: 0 ok, 1 runtime failure, 2 DIR is not a run directory or a run file is unreadable\n";

int rw_cmd_report(int argc, char **argv)
{
    if (rw_wants_help(argc, argv)) {
        fputs(help, stdout);
        return RW_EXIT_OK;
    }
    const char *dir = NULL;
    for (int i = 1; i < argc; i++) {
        if (argv[i][0] == '-' && argv[i][1]) return rw_usage_error("report", "unknown option '%s' (see --help)", argv[i]);
        if (dir) return rw_usage_error("report", "one run directory expected, got '%s' and '%s'", dir, argv[i]);
        dir = argv[i];
    }
    if (!dir) return rw_usage_error("report", "missing run directory (usage: railwear report DIR)");
    const char *kind = NULL;
    int rc = rw_report_run(dir, &kind);
    if (rc) return rw_report_error("report", rc);
    printf("%s report: %s/report.html\n", kind, dir);
    return RW_EXIT_OK;
}
