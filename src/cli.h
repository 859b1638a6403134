/* cli.h - the subcommands of the `dragon` command (exit 0 ok, 1 failed computation, 2 bad input). */
#ifndef DRAGON_CLI_H
#define DRAGON_CLI_H
int dragon_cli_trace(int argc, char **argv);
int dragon_cli_collide(int argc, char **argv);
int dragon_cli_pitch(int argc, char **argv);
int dragon_cli_solve(int argc, char **argv);
#endif
