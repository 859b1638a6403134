// Output files (dragon/output.h, issue #15): what happens for each kind of
// target, through the library and through every command that takes -o. Device
// nodes are made with mknod in a private folder, never the real /dev/null.
#define BOOST_TEST_MODULE output
#include <boost/test/unit_test.hpp>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <dragon.h>
#include "run_cmd.h"

namespace {
struct TmpDir {
    std::string path;
    TmpDir()
    {
        char t[] = "/tmp/dragon_out_XXXXXX";
        BOOST_REQUIRE(mkdtemp(t));
        path = t;
    }
    ~TmpDir() { run_shell("rm -rf '" + path + "'"); }
    std::string operator/(const std::string &n) const { return path + "/" + n; }
    // names in the folder that look like our temporaries (".name.XXXXXX")
    int temporaries() const
    {
        int n = 0;
        DIR *d = opendir(path.c_str());
        while (dirent *e = d ? readdir(d) : nullptr)
            if (e->d_name[0] == '.' && strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) ++n;
        if (d) closedir(d);
        return n;
    }
};
std::string slurp(const std::string &p)
{
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
void spit(const std::string &p, const std::string &s) { std::ofstream(p, std::ios::binary) << s; }
mode_t mode_of(const std::string &p)
{
    struct stat sb;
    return stat(p.c_str(), &sb) == 0 ? (sb.st_mode & 07777) : 0;
}
bool is_chr(const std::string &p)
{
    struct stat sb;
    return lstat(p.c_str(), &sb) == 0 && S_ISCHR(sb.st_mode);
}
bool is_link(const std::string &p)
{
    struct stat sb;
    return lstat(p.c_str(), &sb) == 0 && S_ISLNK(sb.st_mode);
}
// a private character device equal to /dev/null; false (test skipped) where mknod is not allowed
bool make_null(const std::string &p)
{
    if (mknod(p.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
        BOOST_TEST_MESSAGE("skipped: mknod not allowed here (" << strerror(errno) << ")");
        return false;
    }
    return true;
}
dragon_status write_text(const std::string &path, const std::string &text, std::string *why = nullptr)
{
    char w[512] = "";
    dragon_status s = dragon_output_write_all(path.c_str(), text.data(), text.size(), w, sizeof w);
    if (why) *why = w;
    return s;
}
const std::string D = DRAGON_BIN;
}  // namespace

BOOST_AUTO_TEST_CASE(regular_and_new_files_are_replaced_atomically_keeping_the_mode)
{
    TmpDir t;
    BOOST_REQUIRE_EQUAL(write_text(t / "new.txt", "one"), DRAGON_OK);
    BOOST_CHECK_EQUAL(slurp(t / "new.txt"), "one");
    mode_t um = umask(0);
    umask(um);
    BOOST_CHECK_EQUAL(mode_of(t / "new.txt"), 0666 & ~um);
    chmod((t / "new.txt").c_str(), 0640);
    BOOST_REQUIRE_EQUAL(write_text(t / "new.txt", "two"), DRAGON_OK);
    BOOST_CHECK_EQUAL(slurp(t / "new.txt"), "two");
    BOOST_CHECK_EQUAL(mode_of(t / "new.txt"), 0640);
    BOOST_CHECK_EQUAL(t.temporaries(), 0);
}

BOOST_AUTO_TEST_CASE(a_symlink_stays_a_link_and_its_target_gets_the_content)
{
    TmpDir t;
    spit(t / "real.csv", "old");
    BOOST_REQUIRE(symlink("real.csv", (t / "link.csv").c_str()) == 0);
    BOOST_REQUIRE_EQUAL(write_text(t / "link.csv", "new"), DRAGON_OK);
    BOOST_CHECK(is_link(t / "link.csv"));
    BOOST_CHECK_EQUAL(slurp(t / "real.csv"), "new");
    // a dangling link: its target is created, the link kept
    BOOST_REQUIRE(symlink("later.csv", (t / "dangling.csv").c_str()) == 0);
    BOOST_REQUIRE_EQUAL(write_text(t / "dangling.csv", "x"), DRAGON_OK);
    BOOST_CHECK(is_link(t / "dangling.csv"));
    BOOST_CHECK_EQUAL(slurp(t / "later.csv"), "x");
    // a loop is an error, not a hang
    BOOST_REQUIRE(symlink("loop2", (t / "loop1").c_str()) == 0);
    BOOST_REQUIRE(symlink("loop1", (t / "loop2").c_str()) == 0);
    std::string why;
    BOOST_CHECK_EQUAL(write_text(t / "loop1", "x", &why), DRAGON_E_IO);
    BOOST_CHECK(why.find("symbolic links") != std::string::npos);
    BOOST_CHECK_EQUAL(t.temporaries(), 0);
}

BOOST_AUTO_TEST_CASE(devices_and_fifos_are_written_into_never_replaced)
{
    TmpDir t;
    if (make_null(t / "null")) {
        BOOST_REQUIRE_EQUAL(write_text(t / "null", std::string(100000, 'x')), DRAGON_OK);
        BOOST_CHECK(is_chr(t / "null"));
        // through a symlink to the device, too
        BOOST_REQUIRE(symlink("null", (t / "to-null").c_str()) == 0);
        BOOST_REQUIRE_EQUAL(write_text(t / "to-null", "y"), DRAGON_OK);
        BOOST_CHECK(is_chr(t / "null"));
        BOOST_CHECK(is_link(t / "to-null"));
    }
    // a FIFO: the reader gets the content, the FIFO stays one
    BOOST_REQUIRE(mkfifo((t / "fifo").c_str(), 0600) == 0);
    Run r{0, "", ""};
    pid_t pid = fork();
    if (pid == 0) {
        _exit(write_text(t / "fifo", "through the pipe") == DRAGON_OK ? 0 : 1);
    }
    std::string got = slurp(t / "fifo");
    int st = 0;
    waitpid(pid, &st, 0);
    BOOST_CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    BOOST_CHECK_EQUAL(got, "through the pipe");
    struct stat sb;
    BOOST_CHECK(lstat((t / "fifo").c_str(), &sb) == 0 && S_ISFIFO(sb.st_mode));
    (void)r;
}

BOOST_AUTO_TEST_CASE(folders_missing_parents_and_no_permission_are_errors_with_nothing_left)
{
    TmpDir t;
    std::string why;
    BOOST_CHECK_EQUAL(write_text(t.path, "x", &why), DRAGON_E_IO);
    BOOST_CHECK_EQUAL(why, t.path + ": is a folder, not a file");
    BOOST_CHECK_EQUAL(write_text(t / "no/such/x.csv", "x", &why), DRAGON_E_IO);
    BOOST_CHECK_EQUAL(why, t / "no/such/x.csv" + ": no such folder: " + t / "no/such");
    BOOST_CHECK_EQUAL(write_text("", "x", &why), DRAGON_E_INVAL);
    if (geteuid() != 0) {
        mkdir((t / "ro").c_str(), 0555);
        BOOST_CHECK_EQUAL(write_text(t / "ro/x.csv", "x", &why), DRAGON_E_IO);
        BOOST_CHECK(why.find("Permission denied") != std::string::npos);
    } else {
        BOOST_TEST_MESSAGE("skipped the permission row: running as root, every folder is writable");
    }
    BOOST_CHECK_EQUAL(t.temporaries(), 0);
}

BOOST_AUTO_TEST_CASE(a_failed_write_leaves_the_old_file_and_no_temporary)
{
    TmpDir t;
    spit(t / "out.csv", "the old content");
    // a file-size limit of 8 KiB: the trace (40 KB) fails part-way with EFBIG
    Run r = run_shell("ulimit -f 8; " + D + " trace --from 0 --to 2 --step 1 -o " + (t / "out.csv"));
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK(r.err.find("cannot write") != std::string::npos);
    BOOST_CHECK_EQUAL(slurp(t / "out.csv"), "the old content");
    BOOST_CHECK_EQUAL(t.temporaries(), 0);
    // a device that is always full
    if (access("/dev/full", W_OK) == 0) {
        r = run_shell(D + " trace --from 0 --to 1 -o /dev/full");
        BOOST_CHECK_EQUAL(r.status, 1);
        BOOST_CHECK(r.err.find("No space left on device") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(sigterm_during_a_write_removes_the_temporary)
{
    TmpDir t;
    spit(t / "big.csv", "old");
    // a long trace (about 70 MB); killed a moment after it starts
    std::string cmd = D + " trace --from 0 --to 300 --step 0.001 -o " + (t / "big.csv");
    pid_t pid = fork();
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), (char *)nullptr);
        _exit(127);
    }
    // wait for the temporary to appear, then kill
    for (int i = 0; i < 200 && t.temporaries() == 0; ++i) usleep(10000);
    BOOST_REQUIRE_MESSAGE(t.temporaries() == 1, "the temporary never appeared");
    kill(pid, SIGTERM);
    int st = 0;
    waitpid(pid, &st, 0);
    BOOST_REQUIRE_MESSAGE(WIFSIGNALED(st) && WTERMSIG(st) == SIGTERM, "the trace finished before the signal");
    BOOST_CHECK_EQUAL(t.temporaries(), 0);
    BOOST_CHECK_EQUAL(slurp(t / "big.csv"), "old");
}

// Every command that takes -o FILE, against a private character device and a
// symlink: the device stays a device, the link a link.
BOOST_AUTO_TEST_CASE(every_command_keeps_devices_and_links)
{
    TmpDir t;
    bool dev = make_null(t / "null") && make_null(t / "null.png") && make_null(t / "null.svg");
    const char *cmds[] = {
        "trace --from 0 --to 2 --step 1 -o %s",
        "trace --from 0 --to 2 --step 1 --format json -o %s",
        "trace --path uturn --from 0 --to 2 --step 1 -o %s",
    };
    const char *pics[] = {
        "draw --time 10 -o %s",
        "plot margin --from 0 --to 20 --samples 5 -o %s",
        "plot speed --time 10 -o %s",
    };
    auto run = [&](const char *fmt, const std::string &target) {
        char buf[512];
        snprintf(buf, sizeof buf, fmt, target.c_str());
        Run r = run_shell(D + " " + buf + " >/dev/null");
        BOOST_TEST_INFO(buf << ": " << r.err);
        BOOST_CHECK_EQUAL(r.status, 0);
    };
    for (const char *c : cmds) {
        if (dev) {
            run(c, t / "null");
            BOOST_CHECK(is_chr(t / "null"));
        }
        spit(t / "target.txt", "");
        unlink((t / "link.txt").c_str());
        BOOST_REQUIRE(symlink("target.txt", (t / "link.txt").c_str()) == 0);
        run(c, t / "link.txt");
        BOOST_CHECK(is_link(t / "link.txt"));
        BOOST_CHECK(slurp(t / "target.txt").size() > 100);
        // "-": standard output
        char buf[512];
        snprintf(buf, sizeof buf, c, "-");
        Run r = run_shell(D + " " + buf);
        BOOST_CHECK_EQUAL(r.status, 0);
        BOOST_CHECK(r.out.size() > 100);
    }
    for (const char *c : pics) {
        if (dev) {
            run(c, t / "null.png");
            BOOST_CHECK(is_chr(t / "null.png"));
            run(c, t / "null.svg");
            BOOST_CHECK(is_chr(t / "null.svg"));
        }
        spit(t / "pic.png", "");
        unlink((t / "link.png").c_str());
        BOOST_REQUIRE(symlink("pic.png", (t / "link.png").c_str()) == 0);
        run(c, t / "link.png");
        BOOST_CHECK(is_link(t / "link.png"));
        BOOST_CHECK_EQUAL(slurp(t / "pic.png").substr(1, 3), "PNG");
    }
    // a folder as -o FILE, a missing parent: exit 2, the path named, nothing left
    Run r = run_shell(D + " trace --from 0 --to 1 -o " + t.path);
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK_EQUAL(r.err, "dragon trace: error: " + t.path + ": is a folder, not a file\n");
    r = run_shell(D + " draw --time 1 -o " + (t / "nope/x.png"));
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK_EQUAL(r.err, "dragon draw: error: " + t / "nope/x.png" + ": no such folder: " + t / "nope" + "\n");
    BOOST_CHECK_EQUAL(t.temporaries(), 0);
}

BOOST_AUTO_TEST_CASE(output_folders_are_created_as_mkdir_p)
{
    TmpDir t;
    Run r = run_shell(D + " solve -o " + (t / "a/b/c"));
    BOOST_CHECK_EQUAL(r.status, 0);
    BOOST_CHECK(r.err.find("created the folder " + t / "a/b/c") != std::string::npos);
    BOOST_CHECK(slurp(t / "a/b/c/result1.xlsx").substr(0, 2) == "PK");
    spit(t / "file", "x");
    r = run_shell(D + " animate --from 0 --to 1 --fps 2 -o " + (t / "file"));
    BOOST_CHECK_EQUAL(r.status, 2);
    BOOST_CHECK_EQUAL(r.err, "dragon animate: error: " + t / "file" + ": exists and is not a folder\n");
}
