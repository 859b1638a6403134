/* main.c - `dragon`: the double-precision solver's command line. */
#include <stdio.h>
#include <string.h>
#include "cli.h"

static void usage(FILE *f)
{
    fprintf(f,
            "usage: dragon <command> [options]\n"
            "  trace    positions and exact speeds of every handle over time (CSV or JSON)\n"
            "  collide  first collision instant between two benches, as a bracket\n"
            "  pitch    minimum pitch that lets the head reach the U-turn circle\n"
            "  uturn    the U-turn path: arc radii, centres, joint and length\n"
            "  maxspeed largest head speed on the U-turn with no handle above a limit\n"
            "  draw     picture of the troupe at an instant (PNG, SVG or PDF)\n"
            "  plot     margin against time or radius; speeds along the chain; the U-turn speed peak\n"
            "  animate  frames of the troupe and an HTML page that plays them\n"
            "  view     one self-contained HTML page to explore the motion in a browser\n"
            "  solve    write the competition's result files and print the answers\n"
            "Run 'dragon <command> --help' for the options of each command.\n"
            "Exit status: 0 ok, 1 failed computation, 2 bad input. 'dragon --version' prints the version.\n"
            "Output files (-o): a regular or new file is replaced atomically; a device, FIFO or '-'\n"
            "(standard output) is written into; a symbolic link is followed. See dragon(1).\n");
}

int main(int argc, char **argv)
{
    if (argc < 2) { usage(stderr); return 2; }
    const char *c = argv[1];
    if (!strcmp(c, "--help") || !strcmp(c, "-h") || !strcmp(c, "help")) { usage(stdout); return 0; }
    if (!strcmp(c, "--version")) {
        printf("dragon %s\n", dragon_version());
        return 0;
    }
    dragon_output_cleanup_on_signals();  /* SIGINT/SIGTERM remove half-written temporaries */
    if (!strcmp(c, "trace")) return dragon_cli_trace(argc - 1, argv + 1);
    if (!strcmp(c, "collide")) return dragon_cli_collide(argc - 1, argv + 1);
    if (!strcmp(c, "pitch")) return dragon_cli_pitch(argc - 1, argv + 1);
    if (!strcmp(c, "solve")) return dragon_cli_solve(argc - 1, argv + 1);
    if (!strcmp(c, "uturn")) return dragon_cli_uturn(argc - 1, argv + 1);
    if (!strcmp(c, "draw")) return dragon_cli_draw(argc - 1, argv + 1);
    if (!strcmp(c, "plot")) return dragon_cli_plot(argc - 1, argv + 1);
    if (!strcmp(c, "animate")) return dragon_cli_animate(argc - 1, argv + 1);
    if (!strcmp(c, "maxspeed")) return dragon_cli_maxspeed(argc - 1, argv + 1);
    if (!strcmp(c, "view")) return dragon_cli_view(argc - 1, argv + 1);
    fprintf(stderr, "dragon: error: unknown command '%s'\n", c);
    usage(stderr);
    return 2;
}
