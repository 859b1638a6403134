/* cli.h - the subcommands of the `dragon` command (exit 0 ok, 1 failed computation,
 * 2 bad input) and the option handling they share (cli_common.c). */
#ifndef DRAGON_CLI_H
#define DRAGON_CLI_H
#include <stdio.h>
#include <dragon.h>

int dragon_cli_trace(int argc, char **argv);
int dragon_cli_collide(int argc, char **argv);
int dragon_cli_pitch(int argc, char **argv);
int dragon_cli_solve(int argc, char **argv);
int dragon_cli_uturn(int argc, char **argv);
int dragon_cli_maxspeed(int argc, char **argv);
int dragon_cli_draw(int argc, char **argv);
int dragon_cli_plot(int argc, char **argv);
int dragon_cli_animate(int argc, char **argv);

int dragon_cli_view(int argc, char **argv);

/* ---- shared by the subcommands (cli_common.c) ---- */
typedef struct opts {
    const char *cmd;
    dragon_model_t model;
    int bad;       /* set once an error was printed */
    int pitch_set; /* --pitch or --case gave the pitch */
} opts;

/* v with a fixed number of decimals and never "-0.000": the one way the commands print
   a coordinate or a speed. Returns one of 16 rotating buffers (the command's thread only). */
const char *cli_fixed(double v, int decimals);
/* An instant as the user wrote it: the shortest decimal that reads back as t. */
const char *cli_instant(double t);
/* The decimal text of from + j * step, exactly (from and step decimal texts of at
   most 18 significant digits and exponents within +-18); 0 when it cannot be formed
   exactly (then the caller steps in doubles). */
int cli_decimal_step(const char *from, const char *step, long j, char *out, size_t len);

/* Print "dragon CMD: error: " + fmt(a, b); returns 2. */
int cli_bad_input(opts *o, const char *fmt, const char *a, const char *b);
int cli_parse_double(opts *o, const char *name, const char *s, double *out);
int cli_parse_int(opts *o, const char *name, const char *s, int lo, int hi, int *out);
/* Model options (--pitch, --speed, --benches, --start-turn, --case); 1 if argv[*i] was one. */
int cli_model_option(opts *o, int argc, char **argv, int *i, int *rc);
/* Default model, then the model of --case FILE if given. */
int cli_prescan_case(opts *o, int argc, char **argv);
int cli_check_model(opts *o);
/** Bad input (2) when the model of --case has a path: @p what ("the spiral's pitch") is a question
 *  about the spiral or the U-turn only. */
int cli_no_path(opts *o, const char *what);
int cli_wants_help(int argc, char **argv);
int cli_failed(opts *o, const char *what, dragon_status s);
extern const char CLI_MODEL_HELP[];
/* Build the U-turn path for the model's pitch, checking --radius / --ratio; 2 on bad input. */
int cli_uturn_path(opts *o, double radius, double ratio, dragon_uturn_t *u);

/* A stream output by dragon/output.h's rules ("-" or no path: standard output). */
typedef struct outfile {
    FILE *f;
    dragon_output_t out;
} outfile;
int cli_out_open(opts *o, outfile *of, const char *path);
/* Close; commit if ok, else remove the temporary. Returns 1 on a write failure (said). */
int cli_out_close(opts *o, outfile *of, int ok);
/* Before long work: can @p path be written (dragon/output.h's rules)? 2 with a message if not. */
int cli_out_check(opts *o, const char *path);
/* An output folder: created (as mkdir -p, and said on stderr) when missing; 2 if it cannot be. */
int cli_out_dir(opts *o, const char *dir);

/* ---- the picture commands' shared options (cli_draw.c) ---- */
typedef struct pic {
    int uturn;
    double radius, ratio;
    const char *out;
    dragon_format format;  /* --format, else by the extension; a stream gets the command's default */
    int to_stream;         /* -o names standard output, a device or a FIFO: no "wrote" line on stdout */
} pic;
/* --path, --radius, --ratio, -o, --format and the model options; 1 if argv[*i] was one. */
int cli_pic_option(opts *o, pic *p, int argc, char **argv, int *i, int *rc);
/* After parsing: model check, U-turn path, output name and format. want: the formats
   the command writes (a mask of 1 << DRAGON_FORMAT_*), 0 for a folder (animate);
   dflt: the format for "-", /dev/stdout, a device or a FIFO when --format is not given. */
int cli_pic_finish(opts *o, pic *p, dragon_uturn_t *u, unsigned want, dragon_format dflt);
/* -o names standard output, a character or block device or a FIFO (written into directly). */
int cli_is_stream(const char *path);
/* A dragon-verify --certificates file's geometry witness: 0 ok, 1 none in it, 2 unreadable (said). */
int cli_read_certificate(const char *file, dragon_cert_t *c, int *uturn);
#endif
