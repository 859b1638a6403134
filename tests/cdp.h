// cdp.h - drive Debian's headless chromium over the DevTools protocol, for the
// tests of the pages dragon writes (the viewer, the workbook report): load a
// page, run JavaScript in it, and send it real input events -- mouse moves,
// clicks, drags, wheel turns and key presses -- the way a person's would arrive.
//
// The protocol runs over a pipe (--remote-debugging-pipe: the browser reads
// commands from its fd 3 and writes replies and events to its fd 4, each message
// a JSON text ended by a NUL), so no WebSocket client and no network port is
// needed. Console errors and uncaught exceptions are collected (errors()).
#ifndef DRAGON_TESTS_CDP_H
#define DRAGON_TESTS_CDP_H
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <jansson.h>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

class Cdp {
    static const char *jstr(json_t *v) { const char *s = json_string_value(v); return s ? s : ""; }
public:
    /// Start chromium (headless, its own empty profile in @p profile) with a window of w x h.
    bool start(const std::string &chromium, const std::string &profile, int w = 1000, int h = 800)
    {
        int to[2], from[2];
        if (pipe(to) || pipe(from)) return false;
        pid_ = fork();
        if (pid_ < 0) return false;
        if (pid_ == 0) {
            // the browser's fd 3 reads our commands, its fd 4 writes to us
            int a = dup(to[0]), b = dup(from[1]);
            dup2(a, 3);
            dup2(b, 4);
            int devnull = open("/dev/null", O_WRONLY);
            if (devnull >= 0) { dup2(devnull, 1); dup2(devnull, 2); }
            for (int fd = 5; fd < 1024; ++fd) close(fd);
            std::string size = "--window-size=" + std::to_string(w) + "," + std::to_string(h);
            std::string prof = "--user-data-dir=" + profile;
            execl(chromium.c_str(), chromium.c_str(), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--hide-scrollbars", "--remote-debugging-pipe", size.c_str(), prof.c_str(), "about:blank", (char *)nullptr);
            _exit(127);
        }
        close(to[0]);
        close(from[1]);
        w_ = to[1];
        r_ = from[0];
        json_t *t = call("Target.getTargets", json_object(), false);
        if (!t) return false;
        std::string target;
        json_t *infos = json_object_get(t, "targetInfos");
        for (size_t i = 0; i < json_array_size(infos); ++i) {
            json_t *ti = json_array_get(infos, i);
            if (!strcmp(jstr(json_object_get(ti, "type")), "page"))
                target = jstr(json_object_get(ti, "targetId"));
        }
        json_decref(t);
        if (target.empty()) return false;
        json_t *a = call("Target.attachToTarget", json_pack("{s:s, s:b}", "targetId", target.c_str(), "flatten", 1), false);
        if (!a) return false;
        session_ = jstr(json_object_get(a, "sessionId"));
        json_decref(a);
        for (const char *m : {"Page.enable", "Runtime.enable", "Log.enable"}) json_decref(call(m, json_object()));
        return !session_.empty();
    }
    ~Cdp()
    {
        if (pid_ > 0) {
            if (w_ >= 0) json_decref(call("Browser.close", json_object(), false, 5));
            if (w_ >= 0) close(w_);
            if (r_ >= 0) close(r_);
            for (int i = 0; i < 50; ++i) {
                if (waitpid(pid_, nullptr, WNOHANG) == pid_) return;
                usleep(100000);
            }
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
    }
    /// Open @p url and wait for its load event (false after @p timeout seconds).
    bool navigate(const std::string &url, double timeout = 30)
    {
        loaded_ = false;
        json_t *r = call("Page.navigate", json_pack("{s:s}", "url", url.c_str()));
        if (!r) return false;
        json_decref(r);
        auto t0 = std::chrono::steady_clock::now();
        while (!loaded_) {
            double left = timeout - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (left <= 0 || !pump(left)) return false;
        }
        return true;
    }
    /// Run @p js in the page (awaiting a promise); its value as JSON text ("" on an exception: see errors()).
    std::string eval(const std::string &js)
    {
        json_t *r = call("Runtime.evaluate", json_pack("{s:s, s:b, s:b}", "expression", js.c_str(), "returnByValue", 1,
                                                       "awaitPromise", 1));
        if (!r) return "";
        std::string out;
        if (json_t *ex = json_object_get(r, "exceptionDetails")) {
            char *d = json_dumps(ex, 0);
            errors_.push_back(std::string("exception in eval: ") + (d ? d : ""));
            free(d);
        } else if (json_t *v = json_object_get(json_object_get(r, "result"), "value")) {
            char *d = json_dumps(v, JSON_ENCODE_ANY);
            out = d ? d : "";
            free(d);
        } else out = "undefined";
        json_decref(r);
        return out;
    }
    /// eval as a number (NaN when it is not one)
    double num(const std::string &js)
    {
        std::string v = eval(js);
        char *e;
        double d = strtod(v.c_str(), &e);
        return v.empty() || *e ? NAN : d;
    }
    /// eval as a string value (its JSON text unquoted; "" when not a string)
    std::string str(const std::string &js)
    {
        std::string v = eval(js);
        json_error_t err;
        json_t *j = json_loads(v.c_str(), JSON_DECODE_ANY, &err);
        std::string out = j && json_is_string(j) ? json_string_value(j) : "";
        json_decref(j);
        return out;
    }
    /// Mouse events at page coordinates (CSS pixels): move, press, release, click, drag, wheel.
    void mouse(const char *type, double x, double y, int buttons = 0, const char *button = "none", int clicks = 0)
    {
        json_decref(call("Input.dispatchMouseEvent", json_pack("{s:s, s:f, s:f, s:s, s:i, s:i}", "type", type, "x", x, "y", y,
                                                               "button", button, "buttons", buttons, "clickCount", clicks)));
    }
    void click(double x, double y)
    {
        mouse("mouseMoved", x, y);
        mouse("mousePressed", x, y, 1, "left", 1);
        mouse("mouseReleased", x, y, 0, "left", 1);
    }
    void drag(double x0, double y0, double x1, double y1, int steps = 8)
    {
        mouse("mouseMoved", x0, y0);
        mouse("mousePressed", x0, y0, 1, "left", 1);
        for (int i = 1; i <= steps; ++i)
            mouse("mouseMoved", x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps, 1, "left");
        mouse("mouseReleased", x1, y1, 0, "left", 1);
    }
    void wheel(double x, double y, double dx, double dy)
    {
        json_decref(call("Input.dispatchMouseEvent",
                         json_pack("{s:s, s:f, s:f, s:f, s:f}", "type", "mouseWheel", "x", x, "y", y, "deltaX", dx, "deltaY", dy)));
    }
    /// One key press (keyDown + keyUp) of a named key: "ArrowRight", "Home", "End", " ", "+", "a", ...
    void key(const std::string &k)
    {
        static const struct { const char *key, *code; int vk; } named[] = {
            {"ArrowLeft", "ArrowLeft", 37}, {"ArrowRight", "ArrowRight", 39}, {"ArrowUp", "ArrowUp", 38},
            {"ArrowDown", "ArrowDown", 40}, {"Home", "Home", 36}, {"End", "End", 35}, {"Escape", "Escape", 27},
            {"Enter", "Enter", 13}, {" ", "Space", 32}, {"+", "Equal", 187}, {"-", "Minus", 189}};
        std::string code = k;
        int vk = k.size() == 1 ? std::toupper((unsigned char)k[0]) : 0;
        bool printable = k.size() == 1;
        for (auto &n : named)
            if (k == n.key) { code = n.code; vk = n.vk; }
        json_t *down = json_pack("{s:s, s:s, s:s, s:i}", "type", printable ? "keyDown" : "rawKeyDown", "key", k.c_str(),
                                 "code", code.c_str(), "windowsVirtualKeyCode", vk);
        if (printable) json_object_set_new(down, "text", json_string(k.c_str()));
        json_decref(call("Input.dispatchKeyEvent", down));
        json_decref(call("Input.dispatchKeyEvent", json_pack("{s:s, s:s, s:s, s:i}", "type", "keyUp", "key", k.c_str(), "code",
                                                             code.c_str(), "windowsVirtualKeyCode", vk)));
    }
    /// Console errors, uncaught exceptions and failed loads seen so far.
    const std::vector<std::string> &errors()
    {
        pump(0.05);
        return errors_;
    }
    /// Console messages of any level (console.log, .warn, ...), as text.
    const std::vector<std::string> &console()
    {
        pump(0.05);
        return console_;
    }
    /// The raw reply of any command (nullptr after a timeout or an error reply); caller frees.
    json_t *call(const char *method, json_t *params, bool in_session = true, double timeout = 30)
    {
        int id = next_++;
        json_t *m = json_pack("{s:i, s:s, s:o}", "id", id, "method", method, "params", params);
        if (in_session && !session_.empty()) json_object_set_new(m, "sessionId", json_string(session_.c_str()));
        char *text = json_dumps(m, JSON_COMPACT);
        json_decref(m);
        std::string msg = std::string(text ? text : "") + '\0';
        free(text);
        for (size_t off = 0; off < msg.size();) {
            ssize_t n = write(w_, msg.data() + off, msg.size() - off);
            if (n <= 0) return nullptr;
            off += (size_t)n;
        }
        auto t0 = std::chrono::steady_clock::now();
        for (;;) {
            for (size_t i = 0; i < replies_.size(); ++i)
                if ((int)json_integer_value(json_object_get(replies_[i], "id")) == id) {
                    json_t *r = replies_[i];
                    replies_.erase(replies_.begin() + (long)i);
                    json_t *res = json_incref(json_object_get(r, "result"));
                    json_decref(r);
                    return res;
                }
            double left = timeout - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (left <= 0 || !pump(left)) return nullptr;
        }
    }

private:
    pid_t pid_ = -1;
    int w_ = -1, r_ = -1, next_ = 1;
    std::string session_, buf_;
    bool loaded_ = false;
    std::vector<json_t *> replies_;
    std::vector<std::string> errors_, console_;
    // read what has arrived within @p seconds; false on end of stream or timeout with nothing
    bool pump(double seconds)
    {
        pollfd p{r_, POLLIN, 0};
        int ms = (int)(seconds * 1000);
        if (poll(&p, 1, ms < 0 ? 0 : ms) <= 0) return false;
        char b[65536];
        ssize_t n = read(r_, b, sizeof b);
        if (n <= 0) return false;
        buf_.append(b, (size_t)n);
        for (size_t z; (z = buf_.find('\0')) != std::string::npos;) {
            std::string one = buf_.substr(0, z);
            buf_.erase(0, z + 1);
            json_error_t e;
            json_t *j = json_loads(one.c_str(), 0, &e);
            if (!j) continue;
            if (json_object_get(j, "id")) { replies_.push_back(j); continue; }
            const char *meth = jstr(json_object_get(j, "method"));
            json_t *pa = json_object_get(j, "params");
            if (!strcmp(meth, "Page.loadEventFired")) loaded_ = true;
            if (!strcmp(meth, "Runtime.exceptionThrown")) {
                char *d = json_dumps(pa, 0);
                errors_.push_back(std::string("uncaught: ") + (d ? d : ""));
                free(d);
            }
            if (!strcmp(meth, "Runtime.consoleAPICalled")) {
                std::string t;
                json_t *args = json_object_get(pa, "args");
                for (size_t i = 0; i < json_array_size(args); ++i) {
                    json_t *v = json_object_get(json_array_get(args, i), "value");
                    if (json_is_string(v)) t += std::string(i ? " " : "") + json_string_value(v);
                }
                const char *ty = jstr(json_object_get(pa, "type"));
                console_.push_back(std::string(ty) + ": " + t);
                if (!strcmp(ty, "error")) errors_.push_back("console.error: " + t);
            }
            if (!strcmp(meth, "Log.entryAdded")) {
                json_t *en = json_object_get(pa, "entry");
                if (!strcmp(jstr(json_object_get(en, "level")), "error"))
                    errors_.push_back(std::string("log: ") + (jstr(json_object_get(en, "text"))));
            }
            json_decref(j);
        }
        return true;
    }
};
#endif
