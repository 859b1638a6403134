/* output.c - safe output files (dragon/output.h). */
#define _XOPEN_SOURCE 700
#include "dragon/output.h"
#include "why.h"
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- the temporaries to remove on a signal (the module's only process state) ---- */
enum { SLOTS = 32 };
static char reg_name[SLOTS][DRAGON_OUTPUT_PATH_MAX];
static volatile sig_atomic_t reg_used[SLOTS];

static int reg_add(const char *name)
{
    for (int i = 0; i < SLOTS; ++i)
        if (!reg_used[i]) {
            memcpy(reg_name[i], name, strlen(name) + 1);
            reg_used[i] = 1;
            return i;
        }
    return -1;
}

static void reg_drop(int slot)
{
    if (slot >= 0 && slot < SLOTS) reg_used[slot] = 0;
}

static void on_signal(int sig)
{
    for (int i = 0; i < SLOTS; ++i)
        if (reg_used[i]) unlink(reg_name[i]); /* async-signal-safe */
    signal(sig, SIG_DFL);
    raise(sig);
}

void dragon_output_cleanup_on_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
    signal(SIGXFSZ, SIG_IGN);
}

/* ---- helpers ---- */
static void dir_of(const char *path, char *dir, size_t len)
{
    const char *s = strrchr(path, '/');
    if (!s) snprintf(dir, len, ".");
    else if (s == path) snprintf(dir, len, "/");
    else snprintf(dir, len, "%.*s", (int)(s - path), path);
}

static int starts_with(const char *s, const char *p) { return strncmp(s, p, strlen(p)) == 0; }

/* Follows symbolic links from path to the final name (which need not exist).
 * *via_proc is set when the chain passes through /proc or /dev/fd (stdout and
 * friends: a descriptor, not a file to replace). 0 on success. */
static int resolve(const char *path, char *out, size_t len, int *via_proc, char *why, size_t wlen)
{
    char cur[DRAGON_OUTPUT_PATH_MAX], link[DRAGON_OUTPUT_PATH_MAX], dir[DRAGON_OUTPUT_PATH_MAX];
    snprintf(cur, sizeof cur, "%s", path);
    *via_proc = starts_with(cur, "/proc/") || starts_with(cur, "/dev/fd/") || !strcmp(cur, "/dev/stdout") ||
                !strcmp(cur, "/dev/stderr");
    for (int hops = 0; hops < 40; ++hops) {
        struct stat sb;
        if (lstat(cur, &sb) != 0 || !S_ISLNK(sb.st_mode)) {
            if (strlen(cur) >= len) break;
            memcpy(out, cur, strlen(cur) + 1);
            return 0;
        }
        ssize_t n = readlink(cur, link, sizeof link - 1);
        if (n < 0) break;
        link[n] = 0;
        if (link[0] == '/') snprintf(cur, sizeof cur, "%s", link);
        else {
            dir_of(cur, dir, sizeof dir);
            int n2 = snprintf(cur, sizeof cur, "%.*s/%.*s", (int)(sizeof cur / 2 - 1), dir, (int)(sizeof cur / 2 - 1), link);
            if (n2 < 0 || (size_t)n2 >= sizeof cur || strlen(dir) + strlen(link) + 2 > sizeof cur) break;
        }
        if (starts_with(cur, "/proc/") || starts_with(cur, "/dev/fd/")) *via_proc = 1;
    }
    dragon_why(why, wlen, "%s: cannot follow its symbolic links (a loop, or a name too long)", path);
    return -1;
}

static int make_temp(dragon_output_t *o, const char *dir, const char *base, char *why, size_t len)
{
    int n = snprintf(o->tmp, sizeof o->tmp, "%s/.%s.XXXXXX", dir, base);
    if (n < 0 || (size_t)n >= sizeof o->tmp) { dragon_why(why, len, "%s: name too long", base); return -1; }
    /* the temporary is created and registered with the signals blocked, so that a
     * SIGINT or SIGTERM arriving in between cannot leave it unregistered behind */
    sigset_t block, old;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    sigaddset(&block, SIGHUP);
    sigprocmask(SIG_BLOCK, &block, &old);
    int fd = mkstemp(o->tmp);
    if (fd < 0) {
        int e = errno;
        sigprocmask(SIG_SETMASK, &old, NULL);
        dragon_why(why, len, "%s: cannot create a file in %s (%s)", o->target[0] ? o->target : base, dir, strerror(e));
        o->tmp[0] = 0;
        return -1;
    }
    o->slot = reg_add(o->tmp);
    sigprocmask(SIG_SETMASK, &old, NULL);
    /* mkstemp makes 0600; a new file gets 0666 less the umask, an old one its mode */
    mode_t um = umask(0);
    umask(um);
    unsigned mode = o->had_target ? o->mode : (0666u & ~(unsigned)um);
    if (fchmod(fd, (mode_t)mode) != 0) { /* not fatal: the content is what matters */ }
    if (o->had_target && !o->direct && fchown(fd, (uid_t)o->uid, (gid_t)o->gid) != 0) { /* only root may */ }
    close(fd);
    return 0;
}

dragon_status dragon_output_open(dragon_output_t *o, const char *path, char *why, size_t len)
{
    if (!o) return DRAGON_E_INVAL;
    memset(o, 0, sizeof *o);
    o->slot = -1;
    if (why && len) why[0] = 0;
    if (!path || !*path) { dragon_why(why, len, "no output file named"); return DRAGON_E_INVAL; }
    char dir[DRAGON_OUTPUT_PATH_MAX];
    const char *tmpdir = getenv("TMPDIR");
    if (!tmpdir || !*tmpdir) tmpdir = "/tmp";
    if (!strcmp(path, "-")) {
        o->direct = o->to_stdout = 1;
        snprintf(o->target, sizeof o->target, "-");
        return make_temp(o, tmpdir, "dragon-stdout", why, len) ? DRAGON_E_IO : DRAGON_OK;
    }
    if (strlen(path) >= sizeof o->target) { dragon_why(why, len, "%.80s...: name too long", path); return DRAGON_E_IO; }
    int via_proc = 0;
    char final[DRAGON_OUTPUT_PATH_MAX];
    if (resolve(path, final, sizeof final, &via_proc, why, len)) return DRAGON_E_IO;
    struct stat sb;
    int exists = stat(final, &sb) == 0;
    if (exists && S_ISDIR(sb.st_mode)) { dragon_why(why, len, "%s: is a folder, not a file", path); return DRAGON_E_IO; }
    if (exists && S_ISSOCK(sb.st_mode)) { dragon_why(why, len, "%s: is a socket, not a file", path); return DRAGON_E_IO; }
    if (exists && !S_ISREG(sb.st_mode)) {
        /* a device, a FIFO, a terminal: write into it, never replace it */
        o->direct = 1;
        snprintf(o->target, sizeof o->target, "%s", path);
        if (access(path, W_OK) != 0) { dragon_why(why, len, "%s: cannot write (%s)", path, strerror(errno)); return DRAGON_E_IO; }
        return make_temp(o, tmpdir, "dragon-out", why, len) ? DRAGON_E_IO : DRAGON_OK;
    }
    if (via_proc) {
        /* /dev/stdout or /proc/self/fd/N naming a regular file: that file is a
         * descriptor some other program holds; write into it, do not swap it */
        o->direct = 1;
        snprintf(o->target, sizeof o->target, "%s", path);
        return make_temp(o, tmpdir, "dragon-out", why, len) ? DRAGON_E_IO : DRAGON_OK;
    }
    memcpy(o->target, final, strlen(final) + 1);
    dir_of(final, dir, sizeof dir);
    struct stat db;
    if (stat(dir, &db) != 0) {
        dragon_why(why, len, "%s: no such folder: %s", path, dir);
        o->target[0] = 0;
        return DRAGON_E_IO;
    }
    if (!S_ISDIR(db.st_mode)) {
        dragon_why(why, len, "%s: %s is not a folder", path, dir);
        o->target[0] = 0;
        return DRAGON_E_IO;
    }
    if (exists) {
        if (access(final, W_OK) != 0) { dragon_why(why, len, "%s: cannot write (%s)", path, strerror(errno)); return DRAGON_E_IO; }
        o->had_target = 1;
        o->mode = (unsigned)(sb.st_mode & 07777);
        o->uid = (long)sb.st_uid;
        o->gid = (long)sb.st_gid;
    }
    const char *base = strrchr(final, '/');
    base = base ? base + 1 : final;
    if (make_temp(o, dir, base, why, len)) {
        o->target[0] = 0;
        return DRAGON_E_IO;
    }
    return DRAGON_OK;
}

FILE *dragon_output_stream(dragon_output_t *o)
{
    if (!o || !o->tmp[0]) return NULL;
    if (!o->f) o->f = fopen(o->tmp, "wb");
    return o->f;
}

static int copy_into(const char *from, int to_fd)
{
    int in = open(from, O_RDONLY);
    if (in < 0) return -1;
    char buf[65536];
    int rc = 0;
    for (;;) {
        ssize_t n = read(in, buf, sizeof buf);
        if (n == 0) break;
        if (n < 0) { if (errno == EINTR) continue; rc = -1; break; }
        for (ssize_t off = 0; off < n;) {
            ssize_t w = write(to_fd, buf + off, (size_t)(n - off));
            if (w < 0) { if (errno == EINTR) continue; rc = -1; break; }
            off += w;
        }
        if (rc) break;
    }
    int e = errno;
    close(in);
    errno = e;
    return rc;
}

dragon_status dragon_output_commit(dragon_output_t *o, char *why, size_t len)
{
    if (!o || !o->tmp[0]) { dragon_why(why, len, "nothing to commit"); return DRAGON_E_INVAL; }
    const char *name = o->to_stdout ? "standard output" : o->target;
    int fail = 0, e = 0;
    if (o->f) {
        if (fflush(o->f) != 0) { fail = 1; e = errno; }
        if (!fail && fsync(fileno(o->f)) != 0 && !o->direct) { fail = 1; e = errno; }
        if (fclose(o->f) != 0 && !fail) { fail = 1; e = errno; }
        o->f = NULL;
    } else if (!o->direct) {
        int fd = open(o->tmp, O_RDONLY);
        if (fd < 0 || fsync(fd) != 0) { fail = 1; e = errno; }
        if (fd >= 0) close(fd);
    }
    if (!fail && o->direct) {
        int fd = o->to_stdout ? STDOUT_FILENO : open(o->target, O_WRONLY);
        if (fd < 0 || copy_into(o->tmp, fd) != 0) { fail = 1; e = errno; }
        if (o->to_stdout) fflush(stdout);
        else if (fd >= 0 && close(fd) != 0 && !fail) { fail = 1; e = errno; }
    } else if (!fail) {
        if (rename(o->tmp, o->target) != 0) { fail = 1; e = errno; }
        else {
            char dir[DRAGON_OUTPUT_PATH_MAX];
            dir_of(o->target, dir, sizeof dir);
            int dfd = open(dir, O_RDONLY);
            if (dfd >= 0) { fsync(dfd); close(dfd); }
            reg_drop(o->slot);
            o->slot = -1;
            o->tmp[0] = 0;
            return DRAGON_OK;
        }
    }
    if (fail) dragon_why(why, len, "%s: cannot write (%s)", name, strerror(e ? e : EIO));
    unlink(o->tmp);
    reg_drop(o->slot);
    o->slot = -1;
    o->tmp[0] = 0;
    return fail ? DRAGON_E_IO : DRAGON_OK;
}

void dragon_output_abort(dragon_output_t *o)
{
    if (!o) return;
    if (o->f) { fclose(o->f); o->f = NULL; }
    if (o->tmp[0]) unlink(o->tmp);
    reg_drop(o->slot);
    o->slot = -1;
    o->tmp[0] = 0;
}

dragon_status dragon_output_write_all(const char *path, const void *data, size_t n, char *why, size_t len)
{
    dragon_output_t o;
    dragon_status s = dragon_output_open(&o, path, why, len);
    if (s) return s;
    FILE *f = dragon_output_stream(&o);
    if (!f || fwrite(data, 1, n, f) != n) {
        dragon_why(why, len, "%s: cannot write (%s)", path, strerror(errno ? errno : EIO));
        dragon_output_abort(&o);
        return DRAGON_E_IO;
    }
    return dragon_output_commit(&o, why, len);
}

dragon_status dragon_output_mkdirs(const char *dir, int *created, char *why, size_t len)
{
    struct stat sb;
    if (created) *created = 0;
    if (!dir || !*dir) {
        if (why && len) snprintf(why, len, "no folder name given");
        return DRAGON_E_INVAL;
    }
    if (stat(dir, &sb) == 0) {
        if (S_ISDIR(sb.st_mode)) return DRAGON_OK;
        if (why && len) snprintf(why, len, "%s: exists and is not a folder", dir);
        return DRAGON_E_IO;
    }
    char buf[4096];
    if (snprintf(buf, sizeof buf, "%s", dir) >= (int)sizeof buf) {
        if (why && len) snprintf(why, len, "%.64s...: name too long", dir);
        return DRAGON_E_INVAL;
    }
    for (char *p = buf + 1;; ++p) {
        if (*p == '/' || !*p) {
            char c = *p;
            *p = 0;
            if (mkdir(buf, 0777) == 0) {
                if (created) *created = 1;
            } else if (errno != EEXIST || stat(buf, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
                int e = errno == EEXIST ? ENOTDIR : errno;
                if (why && len) snprintf(why, len, "%s: cannot create the folder (%s)", buf, strerror(e));
                return DRAGON_E_IO;
            }
            *p = c;
            if (!c) break;
        }
    }
    return DRAGON_OK;
}
