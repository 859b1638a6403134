// Claim-file loading: valid files keep exact decimals; every invalid file gives
// "file:line:col: error: field: what" naming the right place.
#define BOOST_TEST_MODULE casefile
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstring>
#include <string>
#include <dragon.h>

namespace {
std::string load_error(const std::string &text)
{
    dragon_case_t c;
    dragon_error_t e;
    dragon_status s = dragon_case_load_string(text.data(), text.size(), "case.json", &c, &e);
    if (s == DRAGON_OK) { dragon_case_free(&c); return "OK"; }
    char buf[1024];
    return dragon_error_format(&e, buf, sizeof buf);
}
}

BOOST_AUTO_TEST_CASE(valid_case_keeps_exact_decimals)
{
    std::string text = "{\n  \"id\": \"t\",\n  \"source\": \"s\",\n  \"model\": {\"pitch\": 0.55, \"benches\": 223},\n"
                       "  \"claim\": {\"kind\": \"state\", \"time\": 300, \"tolerance\": 5e-7,\n"
                       "    \"handles\": [{\"index\": 0, \"x\": 4.420274, \"y\": 2.320429, \"speed\": 1.000000}]},\n"
                       "  \"expect\": \"certified\"\n}\n";
    dragon_case_t c;
    dragon_error_t e;
    BOOST_REQUIRE_EQUAL(dragon_case_load_string(text.data(), text.size(), "x", &c, &e), DRAGON_OK);
    BOOST_CHECK_EQUAL(c.kind, DRAGON_CLAIM_STATE);
    BOOST_CHECK_EQUAL(std::string(c.model_text.pitch.text), "0.55");
    BOOST_CHECK_EQUAL(std::string(c.model_text.width.text), "0.30");  // default, as text
    BOOST_CHECK_EQUAL(std::string(c.tolerance.text), "5e-7");
    BOOST_REQUIRE_EQUAL(c.n_handles, 1);
    BOOST_CHECK_EQUAL(std::string(c.handles[0].x.text), "4.420274");
    BOOST_CHECK_EQUAL(c.handles[0].x.line, 6);
    BOOST_CHECK_EQUAL(c.handles[0].speed.present, 1);
    BOOST_CHECK_EQUAL(c.expect, DRAGON_EXPECT_CERTIFIED);
    dragon_case_free(&c);
}

BOOST_AUTO_TEST_CASE(defaults_per_kind)
{
    std::string text = R"({"id":"p","claim":{"kind":"min_pitch","pitch":0.45,"tolerance":0.01}})";
    dragon_case_t c;
    dragon_error_t e;
    BOOST_REQUIRE_EQUAL(dragon_case_load_string(text.data(), text.size(), "x", &c, &e), DRAGON_OK);
    BOOST_CHECK_EQUAL(std::string(c.radius.text), "4.5");
    BOOST_CHECK_EQUAL(c.radius.present, 0);
    BOOST_CHECK_EQUAL(c.range[0].present, 0);
    dragon_case_free(&c);
    // a state on the U-turn: the pitch is 1.7 unless the model gives one; radius, ratio default
    std::string u = R"({"id":"u","claim":{"kind":"state","path":"uturn","time":0,"tolerance":1e-6,"handles":[{"index":0,"x":1}]}})";
    BOOST_REQUIRE_EQUAL(dragon_case_load_string(u.data(), u.size(), "x", &c, &e), DRAGON_OK);
    BOOST_CHECK_EQUAL(c.uturn_path, 1);
    BOOST_CHECK_EQUAL(std::string(c.model_text.pitch.text), "1.7");
    BOOST_CHECK_EQUAL(c.model.pitch, 1.7);
    BOOST_CHECK_EQUAL(std::string(c.ratio.text), "2");
    BOOST_CHECK_EQUAL(std::string(c.radius.text), "4.5");
    dragon_case_free(&c);
    std::string u2 = R"({"id":"u","model":{"pitch":0.9},"claim":{"kind":"state","path":"uturn","time":0,"tolerance":1e-6,"handles":[{"index":0,"x":1}]}})";
    BOOST_REQUIRE_EQUAL(dragon_case_load_string(u2.data(), u2.size(), "x", &c, &e), DRAGON_OK);
    BOOST_CHECK_EQUAL(std::string(c.model_text.pitch.text), "0.9");
    dragon_case_free(&c);
    std::string sp = R"({"id":"s","claim":{"kind":"max_head_speed","speed":1.2,"tolerance":1e-3}})";
    BOOST_REQUIRE_EQUAL(dragon_case_load_string(sp.data(), sp.size(), "x", &c, &e), DRAGON_OK);
    BOOST_CHECK_EQUAL(std::string(c.pitch.text), "1.7");
    BOOST_CHECK_EQUAL(std::string(c.window[0].text), "-100");
    BOOST_CHECK_EQUAL(std::string(c.limit.text), "2");
    dragon_case_free(&c);
}

BOOST_AUTO_TEST_CASE(invalid_inputs_give_their_messages)
{
    struct Row { const char *text; const char *expected; } rows[] = {
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"safe_until\", \"time\": NaN}}",
         "case.json:1:53: error: malformed JSON: invalid token near 'NaN' (JSON has no NaN or Infinity: give a finite number)"},
        {"{\"id\": \"a\",\n \"claim\": {\"kind\": \"safe_until\" \"time\": 1}}",
         "case.json:2:33: error: malformed JSON: '}' expected near '\"time\"'"},
        {"{\"id\": \"a\", \"id\": \"b\", \"claim\": {}}",
         "case.json:1:13: error: malformed JSON: duplicate object key near '\"id\"'"},
        {"[1, 2]", "case.json:1:1: error: the case must be a JSON object"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"safe_until\", \"time\": 1}, \"colour\": 3}",
         "case.json:1:57: error: colour: unknown field in a case (allowed: id, source, model, claim, expect, note, atlas)"},
        {"{\"claim\": {\"kind\": \"safe_until\", \"time\": 1}}",
         "case.json:1:1: error: id: required but missing (a short name for the case)"},
        {"{\"id\": \"a\"}", "case.json:1:1: error: claim: required but missing"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"safe_untl\", \"time\": 1}}",
         "case.json:1:31: error: claim.kind: unknown kind \"safe_untl\" (one of state, collision_at, safe_until, first_collision, min_pitch, uturn, max_head_speed)"},
        {R"({"id": "a", "claim": {"kind": "state", "time": 1, "tolerance": 1e-6, "path": "loop", "handles": [{"index": 0, "x": 1}]}})",
         "case.json:1:78: error: claim.path: must be \"spiral\" or \"uturn\""},
        {R"({"id": "a", "claim": {"kind": "state", "time": 1, "tolerance": 1e-6, "ratio": 3, "handles": [{"index": 0, "x": 1}]}})",
         "case.json:1:79: error: claim.ratio: only with \"path\": \"uturn\""},
        {R"({"id": "a", "claim": {"kind": "safe_until", "time": 10, "from": -10}})",
         "case.json:1:65: error: claim.from: only with \"path\": \"uturn\""},
        {R"({"id": "a", "claim": {"kind": "safe_until", "path": "uturn", "time": 10, "from": 20}})",
         "case.json:1:82: error: claim.from: must be below claim.time (got 20)"},
        {R"({"id": "a", "claim": {"kind": "max_head_speed", "speed": 1.2, "tolerance": 1e-3, "window": [5, -5]}})",
         "case.json:1:92: error: claim.window: low end must be below high end (got [5, -5])"},
        // a text longer than the locator keeps is refused, not read as its prefix (a pair, too)
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"max_head_speed\", \"speed\": 1.2, \"tolerance\": 1e-3, \"window\": [-100, 1.0000000000000000000000000000000000000000000000000000000000000e2]}}",
         "case.json:1:99: error: claim.window[1]: has too many digits (at most 60)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"min_pitch\", \"pitch\": 0.5, \"tolerance\": 0.04, \"range\": [0.4, 0.5]}}",
         "case.json:1:86: error: claim.range: range must end at or above pitch + tolerance"},
        // the window must hold t = 0 (issue #10: [11.6, 12.5] "certified" 1.246 and 1.31 m/s alike)
        {R"({"id": "a", "claim": {"kind": "max_head_speed", "speed": 1.31, "tolerance": 0.01, "window": [11.6, 12.5]}})",
         "case.json:1:93: error: claim.window: must contain 0 s, the instant the head enters the turn (got [11.6, 12.5]): over a window without it a higher head speed can be safe again, so no largest speed is defined"},
        {R"({"id": "a", "claim": {"kind": "max_head_speed", "speed": 1.31, "tolerance": 0.01, "window": [-12.5, -11.6]}})",
         "case.json:1:93: error: claim.window: must contain 0 s, the instant the head enters the turn (got [-12.5, -11.6]): over a window without it a higher head speed can be safe again, so no largest speed is defined"},
        {R"({"id": "a", "claim": {"kind": "max_head_speed", "speed": 1.2, "tolerance": 1e-3, "ratio": 0}})",
         "case.json:1:91: error: claim.ratio: must be from 0.001 to 1000 (got 0)"},
        {R"({"id": "a", "claim": {"kind": "uturn", "length": 13.6, "tolerance": 1e-3, "radius": -1}})",
         "case.json:1:85: error: claim.radius: must be > 0 and <= 1000 m (got -1)"},
        {R"({"id": "a", "claim": {"kind": "max_head_speed", "speed": 1.2, "tolerance": 2}})",
         "case.json:1:76: error: claim.tolerance: speed - tolerance must stay > 0 (got 2)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"safe_until\"}}",
         "case.json:1:22: error: claim.time: required for kind \"safe_until\" but missing"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"safe_until\", \"time\": \"414\"}}",
         "case.json:1:53: error: claim.time: must be a number, not a string"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"safe_until\", \"time\": -5}}",
         "case.json:1:53: error: claim.time: must be >= 0 s and <= 100000 s (got -5)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"safe_until\", \"time\": 1e300}}",
         "case.json:1:53: error: claim.time: must be >= 0 s and <= 100000 s (got 1e300)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"safe_until\", \"time\": 1e999}}",
         "case.json:1:53: error: malformed JSON: real number overflow near '1e999'"},
        {"{\"id\": \"a\", \"model\": {\"pitch\": 0.25}, \"claim\": {\"kind\": \"safe_until\", \"time\": 1}}",
         "case.json:1:32: error: model.pitch: 0.25 m is too small for the benches to fit: adjacent turns overlap unless pitch > width (0.3 m)"},
        {"{\"id\": \"a\", \"model\": {\"pitch\": -1}, \"claim\": {\"kind\": \"safe_until\", \"time\": 1}}",
         "case.json:1:32: error: model.pitch: must be > 0"},
        {"{\"id\": \"a\", \"model\": {\"benches\": 2.5}, \"claim\": {\"kind\": \"safe_until\", \"time\": 1}}",
         "case.json:1:34: error: model.benches: must be a whole number (no fraction or exponent)"},
        {"{\"id\": \"a\", \"model\": {\"pitchh\": 1}, \"claim\": {\"kind\": \"safe_until\", \"time\": 1}}",
         "case.json:1:23: error: model.pitchh: unknown field in model (allowed: pitch, head_speed, start_turn, benches, head_length, body_length, tail_length, width, handle_inset, lengths, widths, path)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"collision_at\", \"time\": 1, \"pair\": [3, 4], \"collides\": true}}",
         "case.json:1:66: error: claim.pair: benches 3 and 4 are adjacent: only benches at least two apart can collide (adjacent benches overlap at their hinge and are exempt)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"collision_at\", \"time\": 1, \"pair\": [0, 223], \"collides\": true}}",
         "case.json:1:70: error: claim.pair[1]: bench index must be from 0 to 222 (got 223)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"collision_at\", \"time\": 1, \"pair\": [0, 8], \"collides\": 1}}",
         "case.json:1:86: error: claim.collides: must be true or false, not a number"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"state\", \"time\": 1, \"tolerance\": 0, \"handles\": [{\"index\": 0, \"x\": 1, \"y\": 2}]}}",
         "case.json:1:64: error: claim.tolerance: must be > 0 and <= 1000 (got 0)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"state\", \"time\": 1, \"tolerance\": 1,\n \"handles\": [{\"index\": 0}]}}",
         "case.json:2:14: error: claim.handles[0]: claims nothing: give at least one of x, y, speed"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"state\", \"time\": 1, \"tolerance\": 1, \"handles\": [{\"index\": 224, \"x\": 1, \"y\": 1}]}}",
         "case.json:1:89: error: claim.handles[0].index: must be from 0 to 223 (got 224)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"state\", \"time\": 1, \"tolerance\": 1, \"handles\": []}}",
         "case.json:1:78: error: claim.handles: must be a non-empty array of {index, x?, y?, speed?}"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"min_pitch\", \"pitch\": 0.45, \"tolerance\": 0.2}}",
         "case.json:1:72: error: claim.tolerance: pitch - tolerance must stay above the bench width (the benches cannot fit otherwise) (got 0.2)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"min_pitch\", \"pitch\": 0.45, \"tolerance\": 0.01, \"range\": [0.5, 0.4]}}",
         "case.json:1:87: error: claim.range: low end must be below high end (got [0.5, 0.4])"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"safe_until\", \"time\": 1, \"tolerance\": 1}}",
         "case.json:1:56: error: claim.tolerance: unknown field in a \"safe_until\" claim (allowed: kind, time, path, radius, ratio, from)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"safe_until\", \"time\": 1}, \"expect\": \"proved\"}",
         "case.json:1:67: error: expect: must be \"certified\", \"refuted\" or \"undecided\""},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"min_pitch\", \"pitch\": 0.45, \"tolerance\": 0.01, \"radius\": 5, \"range\": [0.31, 0.5]}}",
         "case.json:1:101: error: claim.range[0]: is below radius / start_turn = 0.3125 m: for smaller pitches the head starts inside the 5 m circle (it starts at radius pitch x start_turn), so the question has no answer there (got 0.31)"},
        {"{\"id\": \"a\", \"claim\": {\"kind\": \"min_pitch\", \"pitch\": 0.32, \"tolerance\": 0.01, \"radius\": 5}}",
         "case.json:1:72: error: claim.tolerance: pitch - tolerance is below radius / start_turn: for smaller pitches the head starts inside the circle (got 0.01)"},
        // any troupe on any path (issue #25): the field, the piece, the reason
        {R"({"id": "a", "model": {"benches": 10, "path": {"pieces": [{"line": {"length": -3}}], "head": 25}}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:78: error: model.path.pieces[0].line.length: a line's length must be > 0 and <= 1e6 m (got -3)"},
        {R"({"id": "a", "model": {"benches": 10, "path": {"pieces": [{"circle": {"length": 3}}], "head": 25}}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:59: error: model.path.pieces[0].circle: unknown piece (allowed: line, arc, spiral)"},
        {R"({"id": "a", "model": {"benches": 10, "path": {"pieces": [{"line": {"length": 3}}], "head": 2}}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:46: error: model.path: the path (3 m) is shorter than the troupe (17.71 m from the head's front handle to the tail's rear one)"},
        {R"({"id": "a", "model": {"benches": 3, "lengths": [3.41, 2.2, 2.2, 2.2]}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:48: error: model.lengths: has 4 entries but the troupe has 3 benches: give one per bench"},
        {R"({"id": "a", "model": {"pitch": 0.55, "path": {"pieces": [{"line": {"length": 30}}], "head": 25}}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:23: error: model.pitch: does not apply with a \"path\" (the path's pieces say where the troupe goes)"},
        {R"({"id": "a", "model": {"benches": 10, "path": {"pieces": [{"line": {"length": 30}}], "head": 25}}, "claim": {"kind": "min_pitch", "pitch": 0.45, "tolerance": 0.01}})",
         "case.json:1:117: error: claim.kind: \"min_pitch\" is a question about the spiral's pitch: it does not apply to a model with a \"path\" (give the model without one)"},
        {R"({"id": "a", "model": {"benches": 10, "path": {"pieces": [{"line": {"length": 30}}, {"spiral": {"pitch": 0.55, "from": 0, "to": 10}}], "head": 25}}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:84: error: model.path.pieces[1]: a spiral must join the end of the piece before it within 1e-09 m and 1e-09 rad: the path ends at (30, 0) heading 0 rad, the spiral starts at (0, 0) heading 0 rad, 30 m and 0 rad apart"},
        {R"({"id": "a", "model": {"benches": 10, "path": {"pieces": [{"line": {"length": 30}}], "head": 15}}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:93: error: model.path.head: 15 m leaves too little path behind the head at t = 0: the troupe needs at least 17.71 m (the sum of its handle spacings)"},
        {R"({"id": "a", "model": {"benches": 2, "lengths": [3.41, 2.2], "head_length": 3}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:61: error: model.head_length: not with \"lengths\": the list gives every bench's length"},
        {R"({"id": "a", "model": {"benches": 2, "widths": [0.3, 0.3], "width": 0.3}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:59: error: model.width: not with \"widths\": the list gives every bench's width"},
        {R"({"id": "a", "model": {"benches": 2, "lengths": [3.41, 0.4]}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:55: error: model.lengths[1]: must exceed twice handle_inset (the handles must not cross) and be <= 100 m"},
        {R"({"id": "a", "model": {"benches": 10, "path": {"pieces": [{"arc": {"radius": 2, "sweep": 0}}], "head": 25}}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:89: error: model.path.pieces[0].arc.sweep: an arc's sweep must be a non-zero angle of at most 1000 rad (positive: a left turn) (got 0)"},
        {R"({"id": "a", "model": {"benches": 10, "path": {"pieces": []}}, "claim": {"kind": "safe_until", "time": 1}})",
         "case.json:1:46: error: model.path.head: required but missing"},
        {R"({"id": "a", "model": {"benches": 10, "path": {"pieces": [{"line": {"length": 30}}], "head": 25}}, "claim": {"kind": "max_head_speed", "speed": 1, "tolerance": 0.1}})",
         "case.json:1:108: error: claim.window: required with a model \"path\" (the instants [t0, t1], t0 <= 0 <= t1, the head at path.head + speed t)"},
        {R"({"id": "a", "model": {"benches": 10, "path": {"pieces": [{"line": {"length": 30}}], "head": 25}}, "claim": {"kind": "state", "time": 1, "tolerance": 1, "path": "uturn", "handles": [{"index": 0, "x": 1}]}})",
         "case.json:1:153: error: claim.path: does not apply: the model has its own \"path\""},
        {"", "case.json:1:1: error: malformed JSON: '[' or '{' expected near end of file"},
    };
    for (auto &r : rows) {
        BOOST_TEST_INFO("input: " << r.text);
        BOOST_CHECK_EQUAL(load_error(r.text), std::string(r.expected));
    }
}

BOOST_AUTO_TEST_CASE(missing_file_is_an_io_error)
{
    dragon_case_t c;
    dragon_error_t e;
    BOOST_CHECK_EQUAL(dragon_case_load_file("/nonexistent/x.json", &c, &e), DRAGON_E_IO);
    char buf[512];
    BOOST_CHECK_EQUAL(std::string(dragon_error_format(&e, buf, sizeof buf)),
                      "/nonexistent/x.json:0:0: error: cannot open the file");
}

// Replays the fuzzing seeds and every crasher kept from tests/fuzz/run.sh:
// each must load or fail with a parse error, never crash (this suite also runs
// under ASan+UBSan).
#include <dirent.h>
#include <fstream>
#include <sstream>
BOOST_AUTO_TEST_CASE(fuzz_corpus_and_crashers_replay)
{
    int n = 0;
    for (const char *sub : {"/tests/fuzz/corpus", "/tests/fuzz/crashers"}) {
        std::string dir = std::string(DRAGON_SOURCE_DIR) + sub;
        DIR *d = opendir(dir.c_str());
        if (!d) continue;
        while (dirent *e = readdir(d)) {
            if (e->d_name[0] == '.') continue;
            std::ifstream f(dir + "/" + e->d_name, std::ios::binary);
            std::stringstream ss;
            ss << f.rdbuf();
            std::string text = ss.str();
            dragon_case_t c;
            dragon_error_t er;
            dragon_status s = dragon_case_load_string(text.data(), text.size(), e->d_name, &c, &er);
            BOOST_TEST_INFO(e->d_name);
            BOOST_CHECK(s == DRAGON_OK || s == DRAGON_E_PARSE);
            if (s == DRAGON_OK) dragon_case_free(&c);
            else BOOST_CHECK(er.text[0] != 0);
            ++n;
        }
        closedir(d);
    }
    BOOST_CHECK_GT(n, 10);
}

// ---- escaped keys (issue #10): JSON lets a key be written with escapes; the
// loader must read "\u0074olerance" as "tolerance", with its exact text, and
// never pass on a number it cannot locate. Every shipped case, with its keys
// escaped three ways, loads to exactly the same case as the plain file.
namespace {
std::string read_file(const std::string &p)
{
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
// Rewrites every object key: mode 0 escapes its first character as \u00XX,
// mode 1 every character, mode 2 the first as \u00XX and a '/' added nowhere
// (keys have none) but the rest as plain text after a "\u0000"-free escape of
// the last character in upper-case hex.
std::string escape_keys(const std::string &t, int mode)
{
    std::string o;
    size_t i = 0;
    while (i < t.size()) {
        if (t[i] != '"') { o += t[i++]; continue; }
        size_t j = i + 1;
        while (j < t.size() && t[j] != '"') j += t[j] == '\\' ? 2 : 1;
        std::string body = t.substr(i + 1, j - i - 1);
        size_t k = j + 1;
        while (k < t.size() && (t[k] == ' ' || t[k] == '\n' || t[k] == '\t' || t[k] == '\r')) ++k;
        bool is_key = k < t.size() && t[k] == ':' && body.find('\\') == std::string::npos && !body.empty();
        if (is_key) {
            std::string e;
            char b[8];
            for (size_t q = 0; q < body.size(); ++q) {
                bool esc = mode == 1 || q == 0 || (mode == 2 && q + 1 == body.size());
                if (esc) { snprintf(b, sizeof b, mode == 2 ? "\\u%04X" : "\\u%04x", (unsigned char)body[q]); e += b; }
                else e += body[q];
            }
            body = e;
        }
        o += '"' + body + '"';
        i = j + 1;
    }
    return o;
}
void same_number(const dragon_number_t &a, const dragon_number_t &b, const std::string &what)
{
    BOOST_TEST_INFO(what);
    BOOST_CHECK_EQUAL(a.present, b.present);
    BOOST_CHECK_EQUAL(std::string(a.text), std::string(b.text));
    BOOST_CHECK(a.value == b.value || (std::isnan(a.value) && std::isnan(b.value)));
}
void same_case(const dragon_case_t &a, const dragon_case_t &b)
{
    BOOST_CHECK_EQUAL(a.kind, b.kind);
    BOOST_CHECK_EQUAL(a.expect, b.expect);
    BOOST_CHECK_EQUAL(std::string(a.id), std::string(b.id));
    // field by field (the struct has padding, and pointers into each case)
    BOOST_CHECK_EQUAL(a.model.pitch, b.model.pitch);
    BOOST_CHECK_EQUAL(a.model.head_speed, b.model.head_speed);
    BOOST_CHECK_EQUAL(a.model.start_turn, b.model.start_turn);
    BOOST_CHECK_EQUAL(a.model.benches, b.model.benches);
    BOOST_CHECK_EQUAL(a.model.head_length, b.model.head_length);
    BOOST_CHECK_EQUAL(a.model.body_length, b.model.body_length);
    BOOST_CHECK_EQUAL(a.model.tail_length, b.model.tail_length);
    BOOST_CHECK_EQUAL(a.model.width, b.model.width);
    BOOST_CHECK_EQUAL(a.model.handle_inset, b.model.handle_inset);
    BOOST_CHECK_EQUAL(a.model.path_head, b.model.path_head);
    BOOST_CHECK_EQUAL(!a.model.path, !b.model.path);
    BOOST_CHECK_EQUAL(!a.model.lengths, !b.model.lengths);
    BOOST_CHECK_EQUAL(!a.model.widths, !b.model.widths);
    for (int k = 0; a.model.lengths && b.model.lengths && k < a.model.benches; ++k) BOOST_CHECK_EQUAL(a.model.lengths[k], b.model.lengths[k]);
    for (int k = 0; a.model.widths && b.model.widths && k < a.model.benches; ++k) BOOST_CHECK_EQUAL(a.model.widths[k], b.model.widths[k]);
    const dragon_number_t *na[] = {&a.model_text.pitch, &a.model_text.head_speed, &a.model_text.head_length,
                                   &a.model_text.body_length, &a.model_text.width, &a.model_text.handle_inset,
                                   &a.time, &a.tolerance, &a.pitch, &a.radius, &a.ratio, &a.length, &a.speed, &a.limit,
                                   &a.r1, &a.r2, &a.range[0], &a.range[1], &a.window[0], &a.window[1], &a.from};
    const dragon_number_t *nb[] = {&b.model_text.pitch, &b.model_text.head_speed, &b.model_text.head_length,
                                   &b.model_text.body_length, &b.model_text.width, &b.model_text.handle_inset,
                                   &b.time, &b.tolerance, &b.pitch, &b.radius, &b.ratio, &b.length, &b.speed, &b.limit,
                                   &b.r1, &b.r2, &b.range[0], &b.range[1], &b.window[0], &b.window[1], &b.from};
    for (size_t i = 0; i < sizeof na / sizeof na[0]; ++i) same_number(*na[i], *nb[i], "number #" + std::to_string(i));
    BOOST_CHECK_EQUAL(a.has_pair, b.has_pair);
    BOOST_CHECK_EQUAL(a.pair[0], b.pair[0]);
    BOOST_CHECK_EQUAL(a.pair[1], b.pair[1]);
    BOOST_CHECK_EQUAL(a.collides, b.collides);
    BOOST_CHECK_EQUAL(a.uturn_path, b.uturn_path);
    BOOST_REQUIRE_EQUAL(a.n_handles, b.n_handles);
    for (int h = 0; h < a.n_handles; ++h) {
        BOOST_CHECK_EQUAL(a.handles[h].index, b.handles[h].index);
        same_number(a.handles[h].x, b.handles[h].x, "x of handle entry " + std::to_string(h));
        same_number(a.handles[h].y, b.handles[h].y, "y of handle entry " + std::to_string(h));
        same_number(a.handles[h].speed, b.handles[h].speed, "speed of handle entry " + std::to_string(h));
    }
}
}  // namespace

BOOST_AUTO_TEST_CASE(escaped_keys_load_exactly_as_plain_keys)
{
    int n = 0;
    for (const char *sub : {"/cases", "/cases/long", "/cases/regress"}) {
        std::string dir = std::string(DRAGON_SOURCE_DIR) + sub;
        DIR *d = opendir(dir.c_str());
        if (!d) continue;
        while (dirent *e = readdir(d)) {
            std::string name = e->d_name;
            if (name.size() < 5 || name.substr(name.size() - 5) != ".json") continue;
            std::string text = read_file(dir + "/" + name);
            dragon_case_t plain;
            dragon_error_t er;
            BOOST_TEST_INFO(name);
            BOOST_REQUIRE_EQUAL(dragon_case_load_string(text.data(), text.size(), name.c_str(), &plain, &er), DRAGON_OK);
            for (int mode = 0; mode < 3; ++mode) {
                std::string esc = escape_keys(text, mode);
                BOOST_REQUIRE(esc != text);
                dragon_case_t c;
                BOOST_TEST_INFO(name << " escaped (mode " << mode << ")");
                BOOST_REQUIRE_EQUAL(dragon_case_load_string(esc.data(), esc.size(), name.c_str(), &c, &er), DRAGON_OK);
                same_case(plain, c);
                dragon_case_free(&c);
            }
            dragon_case_free(&plain);
            ++n;
        }
        closedir(d);
    }
    BOOST_CHECK_GT(n, 50);
}

BOOST_AUTO_TEST_CASE(escaped_keys_still_name_their_place_and_unknown_fields)
{
    // an escaped unknown key is reported under its decoded name, at the key
    BOOST_CHECK_EQUAL(load_error("{\"id\":\"x\",\"claim\":{\"kind\":\"safe_until\",\"time\":1,\n \"\\u0074olerancee\":1}}"),
                      "case.json:2:2: error: claim.tolerancee: unknown field in a \"safe_until\" claim (allowed: kind, time, path, radius, ratio, from)");
    // an escaped value error points at the number
    BOOST_CHECK_EQUAL(load_error("{\"id\":\"x\",\"claim\":{\"kind\":\"first_collision\",\"time\":413,\n \"\\u0074olerance\": -1}}"),
                      "case.json:2:20: error: claim.tolerance: must be > 0 and <= 1000 (got -1)");
    // a surrogate pair and a non-ASCII key decode like jansson's (unknown, but located)
    BOOST_CHECK_EQUAL(load_error("{\"id\":\"x\",\"claim\":{\"kind\":\"safe_until\",\"time\":1,\n \"\\ud83d\\udc09\":1}}"),
                      "case.json:2:2: error: claim.\xF0\x9F\x90\x89: unknown field in a \"safe_until\" claim (allowed: kind, time, path, radius, ratio, from)");
    // an exponent beyond what any claim needs is refused, not rounded
    BOOST_CHECK_EQUAL(load_error("{\"id\":\"x\",\"claim\":{\"kind\":\"safe_until\",\"time\":1e-999999}}"),
                      "case.json:1:47: error: claim.time: exponent out of range (got 1e-999999; at most 5 digits)");
}

// Exactly valid ranges are not refused by double rounding (0.7 - 0.04 = 0.66 exactly,
// not in doubles); dragon-verify checks them on the exact decimals.
BOOST_AUTO_TEST_CASE(exactly_valid_ranges_load)
{
    BOOST_CHECK_EQUAL(load_error(R"({"id":"a","claim":{"kind":"min_pitch","pitch":0.7,"tolerance":0.04,"range":[0.66,0.74]}})"), "OK");
    BOOST_CHECK_EQUAL(load_error(R"({"id":"b","claim":{"kind":"min_pitch","pitch":0.45034,"tolerance":1e-5,"range":[0.44,0.45035]}})"), "OK");
}
