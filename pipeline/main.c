/* railwear — command-line entry point: dispatches to pipeline/cmd_*.c. */
#include "cli.h"

#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <string.h>

int rw_cmd_profile(int argc, char **argv);
int rw_cmd_demo(int argc, char **argv);
int rw_cmd_contact(int argc, char **argv);
int rw_cmd_patch(int argc, char **argv);
int rw_cmd_conicity(int argc, char **argv);
int rw_cmd_campaign(int argc, char **argv);
int rw_cmd_sim(int argc, char **argv);
int rw_cmd_report(int argc, char **argv);
int rw_cmd_gap(int argc, char **argv);
int rw_cmd_plot(int argc, char **argv);

static const rw_command commands[] = {
    {"profile", "profile info FILE [--ref FILE] [--json] | profile gen NAME --out FILE", rw_cmd_profile},
    {"contact", "contact table of a wheel on a rail over lateral shifts (CSV)", rw_cmd_contact},
    {"conicity", "equivalent conicity (EN 15302) from profiles or a delta-r file", rw_cmd_conicity},
    {"patch", "contact patches and forces of a wheelset in quasi-static contact", rw_cmd_patch},
    {"sim", "one vehicle-track dynamics run of a case: time series, contacts, summary", rw_cmd_sim},
    {"campaign", "wear campaign of a mission: reprofiling interval, history, profiles", rw_cmd_campaign},
    {"gap", "sim-to-real gap: where measured data depart, which effect explains it, how far", rw_cmd_gap},
    {"report", "report.html with plots of a run directory (sim, campaign, gap)", rw_cmd_report},
    {"plot", "render plot data (the CSV beside every plot) to SVG and PNG", rw_cmd_plot},
    {"demo", "run the shipped default job", rw_cmd_demo},
};

static void print_commands(FILE *f)
{
    fprintf(f, "railwear %s — railway wheel and rail wear prediction\n\nusage: railwear <command> "
               "[options]   (railwear <command> --help for details)\n\ncommands:\n",
            RAILWEAR_VERSION);
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off(); /* libraries report GSL failures as return codes, never abort */
    if (argc < 2) {
        print_commands(stdout);
        return 0;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
        print_commands(stdout);
        return 0;
    }
    if (!strcmp(argv[1], "--version")) {
        printf("railwear %s\n", RAILWEAR_VERSION);
        return 0;
    }
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (!strcmp(argv[1], commands[i].name)) return commands[i].run(argc - 1, argv + 1);
    fprintf(stderr, "railwear: unknown command '%s'\n\n", argv[1]);
    print_commands(stderr);
    return 2;
}
