// run_cmd.h - run a shell command in the tests: exit status, stdout, stderr.
#ifndef DRAGON_TESTS_RUN_CMD_H
#define DRAGON_TESTS_RUN_CMD_H
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

struct Run { int status; std::string out, err; };

inline Run run_shell(const std::string &cmd)
{
    std::string errf = "/tmp/dragon_test_" + std::to_string(getpid()) + ".err";
    FILE *p = popen((cmd + " 2>" + errf).c_str(), "r");
    Run r{-1, "", ""};
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    int st = pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    std::ifstream e(errf);
    std::stringstream ss;
    ss << e.rdbuf();
    r.err = ss.str();
    std::remove(errf.c_str());
    return r;
}
#endif
