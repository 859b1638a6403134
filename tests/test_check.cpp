// dragon-check (check/), the independent checker: every shipped state claim's
// certificate on the spiral is ACCEPTED; mutated certificates are REJECTED for the
// right reason; malformed ones exit 2 naming the place.
#define BOOST_TEST_MODULE check
#include <boost/test/unit_test.hpp>
#include <jansson.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>
#include "run_cmd.h"
#include <cmath>
#include <dragon.h>

namespace {
Run sh(const std::string &cmd) { return run_shell(std::string("cd ") + DRAGON_SOURCE_DIR + " && " + cmd); }
std::string slurp(const std::string &p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
struct Dir {
    std::string path;
    Dir()
    {
        char t[] = "/tmp/dv_check_XXXXXX";
        path = mkdtemp(t);
    }
    ~Dir() { std::system(("rm -rf " + path).c_str()); }
};
// a certificate changed by f, written to dir/name
std::string mutate(const Dir &d, const std::string &from, const std::string &name, const std::function<void(json_t *)> &f)
{
    json_error_t e;
    json_t *j = json_load_file(from.c_str(), 0, &e);
    BOOST_REQUIRE(j);
    f(j);
    std::string p = d.path + "/" + name;
    BOOST_REQUIRE(json_dump_file(j, p.c_str(), JSON_COMPACT) == 0);
    json_decref(j);
    return p;
}
const std::string CHECK = DRAGON_CHECK_BIN;
const std::string VERIFY = DRAGON_VERIFY_BIN;
// a certificate's case text with the first `was` replaced by `now` (it must be there)
void replace_in_case(json_t *j, const std::string &was, const std::string &now)
{
    std::string t = json_string_value(json_object_get(j, "case"));
    const size_t q = t.find(was);
    BOOST_REQUIRE(q != std::string::npos);
    t.replace(q, was.size(), now);
    json_object_set_new(j, "case", json_string(t.c_str()));
}
struct Mutation {
    std::string name;
    std::function<void(json_t *)> f;
    std::string reason;
};
// each mutation of the certificate `from` exits 1 with its reason in the output (placed:
// right after "REJECTED  FILE: ")
void check_rejected(const Dir &d, const std::string &from, const std::vector<Mutation> &ms, bool placed = false)
{
    for (const Mutation &m : ms) {
        const std::string p = mutate(d, from, m.name, m.f);
        Run r = sh(CHECK + " " + p);
        BOOST_TEST_INFO(m.name << ": " << r.out << r.err);
        BOOST_CHECK_EQUAL(r.status, 1);
        BOOST_CHECK_NE(r.out.find(placed ? "REJECTED  " + p + ": " + m.reason : m.reason), std::string::npos);
    }
}
}  // namespace

BOOST_AUTO_TEST_CASE(shipped_state_certificates_are_accepted)
{
    Dir d;
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path +
               " cases/dragon-state-t*.json cases/paper-table1-t*.json cases/paper-table2-t*.json cases/escaped-keys-state-t60.json"
               " cases/collide-*.json");
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE_EQUAL(v.status, 0);
    Run c = sh(CHECK + " " + d.path + "/*.json");
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 0);
    BOOST_CHECK_EQUAL(c.out.find("REJECTED"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + d.path + "/dragon-state-t300.json: all 672 claimed values proven within"), std::string::npos);
    // a refuted state claim: its witness value is proven outside the tolerance
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + d.path + "/dragon-state-t60-one-off.json: handle"), std::string::npos);
    // collision_at: an overlap by its interior point (1e-13 m deep at 412.4738376821147 s),
    // a separation by a line along an edge or a fixed direction, a refuted claim of an overlap
    BOOST_CHECK_NE(c.out.find("collide-head-body8-at-412.4738376821147.json: benches 0 and 8 overlap"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("collide-head-body8-at-412.4738376.json: benches 0 and 8 are apart"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("collide-head-body9-claimed.json: benches 0 and 9 are apart"), std::string::npos);
}

BOOST_AUTO_TEST_CASE(mutated_certificates_are_rejected_with_the_reason)
{
    Dir d;
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + " cases/dragon-state-t300.json cases/dragon-state-t60-one-off.json");
    BOOST_REQUIRE_EQUAL(v.status, 0);
    const std::string ok = d.path + "/dragon-state-t300.json", off = d.path + "/dragon-state-t60-one-off.json";
    check_rejected(d, ok, {
        // a hint on the other side of the spiral: no root near it
        {"hint", [](json_t *j) {
             json_t *th = json_object_get(json_object_get(j, "hints"), "theta");
             json_array_set_new(th, 40, json_string("0.5"));
         }, "handle 40: no interval Newton step from the hint contracted"},
        // handle 1's hint a turn out (the head's own hint is not needed: its arc length
        // is v t): no root of the link there, or one farther than the first
        {"turn", [](json_t *j) {
             json_t *th = json_object_get(json_object_get(j, "hints"), "theta");
             double h = std::atof(json_string_value(json_array_get(th, 1)));
             json_array_set_new(th, 1, json_string(std::to_string(h + 6.283185).c_str()));
         }, "handle 1: another root behind handle 0, nearer than this one, is not ruled out"},
        // a hint that is no number
        {"nan", [](json_t *j) { json_array_set_new(json_object_get(json_object_get(j, "hints"), "theta"), 0, json_string("nan")); },
         "handle 0: the hint is not a finite number"},
        // a hint dropped
        {"short", [](json_t *j) { json_array_remove(json_object_get(json_object_get(j, "hints"), "theta"), 3); },
         "hints.theta has 223 values for 224 handles"},
        // a claimed value moved out of the tolerance, in the case text
        {"value", [](json_t *j) { replace_in_case(j, "4.420274", "4.420284"); }, "handle 0 x: not proven within the tolerance 5e-07 of the claimed 4.420284"},
        // the verdict flipped: CERTIFIED claimed as REFUTED with a witness that is inside
        {"flip", [](json_t *j) {
             json_object_set_new(j, "verdict", json_string("REFUTED"));
             json_object_set_new(j, "refuted", json_pack("{s:i,s:s}", "handle", 5, "quantity", "x"));
         }, "the witness (handle 5 x) is not proven outside the tolerance"},
    }, true);
    // the refutation's witness moved to a value that is within
    std::string p = mutate(d, off, "witness", [](json_t *j) {
        json_object_set_new(j, "refuted", json_pack("{s:i,s:s}", "handle", 0, "quantity", "speed"));
    });
    Run c = sh(CHECK + " " + p);
    BOOST_CHECK_EQUAL(c.status, 1);
    BOOST_CHECK_NE(c.out.find("the witness (handle 0 speed) is not proven outside"), std::string::npos);
    // a tolerance made tighter than the enclosures can hold (the values are rounded to 6 decimals)
    p = mutate(d, ok, "tight", [](json_t *j) { replace_in_case(j, "5e-07", "1e-09"); });
    c = sh(CHECK + " " + p);
    BOOST_CHECK_EQUAL(c.status, 1);
    BOOST_CHECK_NE(c.out.find("not proven within the tolerance 1e-09"), std::string::npos);
}

// collision_at certificates changed: the overlap's point moved off a bench, the claim
// turned round (collides false), a separation claimed where the benches overlap
BOOST_AUTO_TEST_CASE(mutated_collision_certificates_are_rejected)
{
    Dir d;
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path +
               " cases/collide-head-body8-at-413.json cases/collide-head-body8-at-412.json");
    BOOST_REQUIRE_EQUAL(v.status, 0);
    const std::string over = d.path + "/collide-head-body8-at-413.json", apart = d.path + "/collide-head-body8-at-412.json";
    std::string p = mutate(d, over, "off", [](json_t *j) {
        json_t *pt = json_object_get(json_object_get(json_object_get(j, "witness"), "geometry"), "point");
        json_array_set_new(pt, 0, json_string("0"));
        json_array_set_new(pt, 1, json_string("0"));
    });
    Run c = sh(CHECK + " " + p);
    BOOST_CHECK_EQUAL(c.status, 1);
    BOOST_CHECK_NE(c.out.find("the witness point is not proven inside bench 0"), std::string::npos);
    // the case now claims no collision, the verdict still CERTIFIED: a separation is needed
    p = mutate(d, over, "turned", [](json_t *j) { replace_in_case(j, "\"collides\": true", "\"collides\": false"); });
    c = sh(CHECK + " " + p);
    BOOST_CHECK_EQUAL(c.status, 1);
    BOOST_CHECK_NE(c.out.find("no line is proven to separate benches 0 and 8 at t = 413 s"), std::string::npos);
    // apart at 412 s, claimed REFUTED with the 413 s witness point: not inside at 412 s
    json_error_t e;
    json_t *w = json_load_file(over.c_str(), 0, &e);
    BOOST_REQUIRE(w);
    std::string point;
    char *pt = json_dumps(json_object_get(json_object_get(json_object_get(w, "witness"), "geometry"), "point"), JSON_COMPACT);
    BOOST_REQUIRE(pt);
    point = pt;
    free(pt);
    json_decref(w);
    p = mutate(d, apart, "claimed-overlap", [&point](json_t *j) {
        json_object_set_new(j, "verdict", json_string("REFUTED"));
        json_error_t e2;
        json_object_set_new(json_object_get(json_object_get(j, "witness"), "geometry"), "point", json_loads(point.c_str(), 0, &e2));
    });
    c = sh(CHECK + " " + p);
    BOOST_CHECK_EQUAL(c.status, 1);
    BOOST_CHECK_NE(c.out.find("the witness point is not proven inside bench"), std::string::npos);
}

// Sweeps: a safe_until and a first_collision certificate on a short troupe (12
// benches: the same contact, head and body 8 at 412.47 s) are accepted; boxes dropped
// or cut short, a sweep to an earlier time, a box stretched over the contact, a wrong
// pair and a late or early witness are rejected.
BOOST_AUTO_TEST_CASE(sweep_certificates_tile_their_range_and_are_rejected_when_cut)
{
    Dir d;
    auto put = [&](const std::string &name, const std::string &body) {
        std::ofstream(d.path + "/" + name + ".case") << body;
        return d.path + "/" + name + ".case";
    };
    const std::string model = R"("model":{"benches":12})";
    std::string su = put("su", R"({"id":"su",)" + model + R"(,"claim":{"kind":"safe_until","time":100}})");
    std::string fc = put("fc", R"({"id":"fc",)" + model + R"(,"claim":{"kind":"first_collision","time":412.47,"tolerance":0.02}})");
    std::string sr = put("sr", R"({"id":"sr",)" + model + R"(,"claim":{"kind":"safe_until","time":420}})");
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + " " + su + " " + fc + " " + sr + " || true");
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE_NE(v.out.find("REFUTED    " + sr), std::string::npos);
    Run c = sh(CHECK + " " + d.path + "/su.json " + d.path + "/fc.json " + d.path + "/sr.json");
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 0);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + d.path + "/su.json: no two benches touch for t in [0, 100] s:"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + d.path + "/fc.json: the first collision is in [time - tolerance, "), std::string::npos);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + d.path + "/sr.json: benches 0 and 8 overlap at t = "), std::string::npos);
    check_rejected(d, d.path + "/su.json", {
        {"gap", [](json_t *j) {
             json_t *b = json_object_get(json_array_get(json_object_get(j, "sweeps"), 0), "boxes");
             json_array_remove(b, 1);
         }, "a gap between box"},
        {"first", [](json_t *j) { json_array_remove(json_object_get(json_array_get(json_object_get(j, "sweeps"), 0), "boxes"), 0); },
         "the first box starts above the range's lower end"},
        {"last", [](json_t *j) {
             json_t *b = json_object_get(json_array_get(json_object_get(j, "sweeps"), 0), "boxes");
             json_array_remove(b, json_array_size(b) - 1);
         }, "the last box ends below the range's upper end"},
        // a longer claim: its head angles reach lower (the angle falls with time)
        {"longer", [](json_t *j) { replace_in_case(j, "\"time\":100", "\"time\":101"); }, "the first box starts above the range's lower end"},
        {"filter", [](json_t *j) { json_object_set_new(json_array_get(json_object_get(j, "sweeps"), 0), "ex", json_pack("[i,i]", 0, 8)); },
         "no sweep in the certificate"},
    });
    // the first collision claimed later, after the contact, and the first box stretched
    // down to reach it: the contact (head angle 26.1465 rad) lies inside that box, [26, 26.16]
    std::string q = mutate(d, d.path + "/fc.json", "late-claim", [](json_t *j) {
        replace_in_case(j, "412.47", "412.60");
        json_t *sw = json_array_get(json_object_get(j, "sweeps"), 0);
        json_object_set_new(sw, "until", json_string("412.58"));
        json_array_set_new(json_array_get(json_object_get(sw, "boxes"), 0), 0, json_string("0x1.ap+4"));
    });
    Run rl = sh(CHECK + " " + q);
    BOOST_TEST_INFO(rl.out << rl.err);
    BOOST_CHECK_EQUAL(rl.status, 1);
    BOOST_CHECK_NE(rl.out.find("box 0 [0x1.ap+4, "), std::string::npos);
    BOOST_CHECK_NE(rl.out.find("benches 0 and 8 are not proven apart"), std::string::npos);
    // the first collision claimed for another pair than the one that overlaps
    q = mutate(d, d.path + "/fc.json", "pair", [](json_t *j) { replace_in_case(j, "\"tolerance\":0.02", "\"tolerance\":0.02,\"pair\":[0,9]"); });
    Run rp = sh(CHECK + " " + q);
    BOOST_TEST_INFO(rp.out << rp.err);
    BOOST_CHECK_EQUAL(rp.status, 1);
    BOOST_CHECK_NE(rp.out.find("the overlap is of benches 0 and 8, not of the claimed pair"), std::string::npos);
    // an overlap before the start says nothing of [0, T]
    q = mutate(d, d.path + "/sr.json", "early", [](json_t *j) {
        json_object_set_new(json_object_get(j, "witness"), "time", json_string("-1"));
    });
    rp = sh(CHECK + " " + q);
    BOOST_CHECK_EQUAL(rp.status, 1);
    BOOST_CHECK_NE(rp.out.find("the overlap's instant -1 s is before the start"), std::string::npos);
    // the refutation's overlap moved past the claimed time
    std::string p = mutate(d, d.path + "/sr.json", "late", [](json_t *j) { replace_in_case(j, "420", "412"); });
    Run r = sh(CHECK + " " + p);
    BOOST_CHECK_EQUAL(r.status, 1);
    BOOST_CHECK_NE(r.out.find("is not <= 412 s"), std::string::npos);
}

// min_pitch on a short troupe (22 benches: head and body 19 touch at the critical
// pitch, as for the contest's 223): the certified claim and a refutation by pitch boxes
// are accepted; a pitch box dropped, widened past the critical pitch, with the head
// inside the circle or another pair, the start below radius / start_turn, a tighter
// tolerance, the verdict flipped and the feasibility sweep cut are rejected.
BOOST_AUTO_TEST_CASE(min_pitch_certificates_are_accepted_and_their_boxes_checked)
{
    Dir d;
    const std::string model = R"("model":{"benches":22})";
    std::ofstream(d.path + "/mp.case") << R"({"id":"mp",)" + model +
                                              R"(,"claim":{"kind":"min_pitch","pitch":0.45034,"tolerance":1e-5,"radius":4.5}})";
    std::ofstream(d.path + "/lo.case") << R"({"id":"lo",)" + model +
                                              R"(,"claim":{"kind":"min_pitch","pitch":0.450335,"tolerance":1e-6,"radius":4.5}})";
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + " " + d.path + "/mp.case " + d.path + "/lo.case || true");
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE_NE(v.out.find("CERTIFIED  " + d.path + "/mp.case"), std::string::npos);
    BOOST_REQUIRE_NE(v.out.find("REFUTED    " + d.path + "/lo.case"), std::string::npos);
    Run c = sh(CHECK + " " + d.path + "/mp.json " + d.path + "/lo.json");
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 0);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + d.path + "/mp.json: the least feasible pitch from the range's start up is in (0.45034 - 1e-5, "
                              "0.45034 + 1e-5]: every pitch below is infeasible ("),
                   std::string::npos);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + d.path + "/lo.json: every pitch of [0.450335 - 1e-6, 0.450335 + 1e-6] is infeasible ("),
                   std::string::npos);
    // the pitch boxes' part comes before the sweep's: a mutation of a box fails in
    // milliseconds, so the sweep is dropped from these (it is not reached)
    check_rejected(d, d.path + "/mp.json", {
        {"drop", [](json_t *j) { json_array_remove(json_object_get(j, "pitch_boxes"), 20); },
         "the pitch boxes do not cover [range start, pitch - tolerance]"},
        {"widen", [](json_t *j) {  // the last box, ending at pitch - tolerance, stretched past the critical pitch
             json_t *b = json_object_get(j, "pitch_boxes");
             json_t *last = nullptr;
             for (size_t i = 0; i < json_array_size(b); ++i)
                 if (std::string(json_string_value(json_object_get(json_array_get(b, i), "hi"))) > "0.45032") last = json_array_get(b, i);
             json_object_set_new(last, "hi", json_string("0.4504"));
         }, "no corner of benches 0 and 19 is proven inside the other"},
        {"inside", [](json_t *j) {
             json_object_set_new(json_array_get(json_object_get(j, "pitch_boxes"), 1), "theta", json_string("62"));
         }, "the head is not proven outside the circle at theta = 62"},
        {"pair", [](json_t *j) {
             json_t *b = json_array_get(json_object_get(j, "pitch_boxes"), 1);
             json_object_set_new(b, "pair", json_pack("[ii]", 0, 18));  // 0.05 m apart there (0 and 17 overlap too)
         }, "(benches 0 and 18, head at 96."},
        {"start", [](json_t *j) {
             json_t *b = json_array_get(json_object_get(j, "pitch_boxes"), 1);
             json_object_set_new(b, "theta", json_string("start"));
             json_object_set_new(b, "lo", json_string("0.2"));
             json_object_set_new(b, "hi", json_string("0.25"));
         }, "the start is on the way in only for pitches >= radius / start_turn"},
        {"tighter", [](json_t *j) { replace_in_case(j, "1e-5", "1e-6"); }, "the pitch boxes do not cover [range start, pitch - tolerance]"},
        {"flipped", [](json_t *j) { json_object_set_new(j, "verdict", json_string("REFUTED")); },
         "neither is every pitch of [pitch - tolerance, pitch + tolerance] shown infeasible nor a pitch of the range below it shown feasible"},
        {"cut", [](json_t *j) {
             json_array_remove(json_object_get(json_array_get(json_object_get(j, "pitch_sweeps"), 0), "boxes"), 0);
         }, "pitch + tolerance is not shown feasible: the pitch sweep at 0.45035: the first box starts above the range's lower end"},
        // review: a pitch sweep with a pair filter would skip every pair
        {"only", [](json_t *j) { json_object_set_new(json_array_get(json_object_get(j, "pitch_sweeps"), 0), "only", json_pack("[ii]", 0, 1)); },
         "the pitch sweep at 0.45035 filters its pairs (\"ex\" or \"only\"): feasibility needs every pair"},
        {"ex", [](json_t *j) { json_object_set_new(json_array_get(json_object_get(j, "pitch_sweeps"), 0), "ex", json_pack("[ii]", 0, 19)); },
         "the pitch sweep at 0.45035 filters its pairs"},
        {"nosweep", [](json_t *j) { json_object_del(j, "pitch_sweeps"); },
         "pitch + tolerance is not shown feasible: the certificate has no pitch sweep at the pitch it needs"},
    });
}

// The U-turn's S-curve, derived by the checker from its definition (the arcs tangent to
// the spirals and to each other), agrees with the verifier's closed form: the shipped
// uturn certificates are accepted; a value moved, a tighter tolerance and the verdict
// flipped are rejected.
BOOST_AUTO_TEST_CASE(uturn_certificates_derive_the_s_curve)
{
    Dir d;
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path +
               " cases/dragon-uturn.json cases/dragon-uturn-ratio-3.json cases/uturn-semicircle-slip.json");
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE_EQUAL(v.status, 0);
    Run c = sh(CHECK + " " + d.path + "/dragon-uturn.json " + d.path + "/dragon-uturn-ratio-3.json " + d.path + "/uturn-semicircle-slip.json");
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 0);
    BOOST_CHECK_NE(c.out.find("dragon-uturn.json: every claimed value proven within 1e-10: length = 13.6212449068211 m, r1 = 3.00541766778904 m"),
                   std::string::npos);
    BOOST_CHECK_NE(c.out.find("uturn-semicircle-slip.json: length proven outside the claim +- 1e-7"), std::string::npos);
    check_rejected(d, d.path + "/dragon-uturn.json", {
        {"moved", [](json_t *j) { replace_in_case(j, "3.0054176678", "3.0054176690"); }, "2 of 3 claimed values proven inside, 1 outside"},
        {"tighter", [](json_t *j) { replace_in_case(j, "1e-10", "1e-16"); }, "0 of 3 claimed values proven inside, 3 outside"},
        {"flipped", [](json_t *j) { json_object_set_new(j, "verdict", json_string("REFUTED")); },
         "3 of 3 claimed values proven inside, 0 outside"},
    });
}

// A safe_until on the U-turn refuted by an overlap: the troupe at the witness's head
// position, the point inside both benches; moved out of the window, or the point moved
// off a bench, REJECTED
BOOST_AUTO_TEST_CASE(uturn_overlaps_refute_safe_until_in_their_window)
{
    Dir d;
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + " cases/uturn-pitch-1-collides.json");
    BOOST_REQUIRE_EQUAL(v.status, 0);
    const std::string f = d.path + "/uturn-pitch-1-collides.json";
    Run c = sh(CHECK + " " + f);
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 0);
    BOOST_CHECK_NE(c.out.find("benches 0 and 15 overlap on the U-turn at head position 13.56510583355"), std::string::npos);
    check_rejected(d, f, {
        {"late", [](json_t *j) {  // the window ends at 100 s (v = 1 m/s)
             json_t *w = json_object_get(j, "witness");
             json_object_set_new(w, "head_positions", json_pack("[f,f]", 100.5, 100.5));
         }, "is not within head + v [-100, 100] s"},
        // the claim's window cut to before the overlap
        {"window", [](json_t *j) { replace_in_case(j, "\"time\": 100", "\"time\": 13.5"); }, "is not within head + v [-100, 13.5] s"},
        {"pair", [](json_t *j) { json_object_set_new(json_object_get(j, "witness"), "pair", json_pack("[i,i]", 0, 16)); },
         "not proven inside bench 16"},
        {"moved", [](json_t *j) {  // the overlap a metre earlier: the benches are elsewhere
             json_t *w = json_object_get(j, "witness");
             const double s = json_number_value(json_array_get(json_object_get(w, "head_positions"), 0)) - 1;
             json_object_set_new(w, "head_positions", json_pack("[f,f]", s, s));
         }, "not proven inside bench"},
    });
}

namespace {
// a state claim of every handle of the case's troupe on its path at time t, from
// dragon trace --case (12 digits, tolerance 1e-9), written next to the case
// (trace: dragon trace's options for the troupe; none: the model's, by --case; claim:
// the claim's members before its time)
std::string path_state_case(const Dir &d, const std::string &name, const std::string &model, double t,
                            const std::string &trace = "", const std::string &claim = "")
{
    const std::string m = d.path + "/" + name + ".model";
    std::ofstream(m) << R"({"id":")" << name << R"(","model":)" << model
                     << R"(,"claim":{"kind":"state","time":0,"tolerance":1,"handles":[{"index":0,"x":0}]}})";
    char ts[40];
    std::snprintf(ts, sizeof ts, "%.17g", t);
    Run tr = sh(DRAGON_BIN + std::string(" trace ") + (trace.empty() ? "--case " + m : trace) + " --from " + ts + " --to " + ts +
                " --format json");
    BOOST_TEST_INFO(name << ": " << tr.err);
    BOOST_REQUIRE_EQUAL(tr.status, 0);
    json_error_t e;
    json_t *j = json_loads(tr.out.c_str(), 0, &e);
    BOOST_REQUIRE(j);
    const json_t *hs = json_object_get(json_array_get(json_object_get(j, "instants"), 0), "handles");
    std::ostringstream c;
    c.precision(12);
    c << R"({"id":")" << name << R"(","model":)" << model << R"(,"claim":{"kind":"state",)" << claim << R"("time":)" << ts
      << R"(,"tolerance":1e-9,"handles":[)";
    for (size_t i = 0; i < json_array_size(hs); ++i) {
        const json_t *h = json_array_get(hs, i);
        c << (i ? "," : "") << R"({"index":)" << i << R"(,"x":)" << json_number_value(json_object_get(h, "x")) << R"(,"y":)"
          << json_number_value(json_object_get(h, "y")) << R"(,"speed":)" << json_number_value(json_object_get(h, "speed")) << "}";
    }
    c << "]}}";
    json_decref(j);
    const std::string f = d.path + "/" + name + ".case";
    std::ofstream(f) << c.str();
    return f;
}
}  // namespace

// State claims on a model's path: a spiral first (it places itself), then arcs and
// lines; a line first from a start point and heading. Every handle within 1e-9 of the
// solver's; the path changed in the certificate's case text (an arc turned the other
// way, the heading moved), REJECTED.
BOOST_AUTO_TEST_CASE(path_state_certificates_follow_every_piece)
{
    Dir d;
    const std::string a = path_state_case(d, "spiral-arc-line",
        R"({"benches":30,"path":{"pieces":[{"spiral":{"pitch":1.7,"from":40,"to":22}},{"arc":{"radius":2.5,"sweep":-1.5}},)"
        R"({"line":{"length":30}},{"arc":{"radius":4,"sweep":2}},{"line":{"length":20}}],"head":150}})", 7);
    const std::string b = path_state_case(d, "line-first",
        R"({"benches":12,"path":{"start":[1,-2],"heading":0.5,"pieces":[{"line":{"length":20}},{"arc":{"radius":3,"sweep":2.5}},)"
        R"({"line":{"length":15}},{"arc":{"radius":2,"sweep":-1}}],"head":25}})", 3.5);
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + " " + a + " " + b);
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE_EQUAL(v.status, 0);
    Run c = sh(CHECK + " " + d.path + "/spiral-arc-line.json " + d.path + "/line-first.json");
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 0);
    BOOST_CHECK_NE(c.out.find("spiral-arc-line.json: all 93 claimed values proven within 1e-9 (31 handles"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("line-first.json: all 39 claimed values proven within 1e-9 (13 handles"), std::string::npos);
    struct M { const char *from, *was, *now; };
    const M ms[] = {{"spiral-arc-line", "\"sweep\":-1.5", "\"sweep\":1.5"}, {"line-first", "\"heading\":0.5", "\"heading\":0.5000001"},
                    {"line-first", "\"start\":[1,-2]", "\"start\":[1,-2.000001]"}};
    for (const M &m : ms)
        check_rejected(d, d.path + "/" + m.from + ".json",
                       {{std::string(m.from) + "-moved", [&m](json_t *j) { replace_in_case(j, m.was, m.now); }, "REJECTED"}});
}

// A property: every state claim dragon-verify certifies, at random instants of random
// troupes on the spiral, the U-turn and random paths of lines and arcs, dragon-check
// accepts (the claims are the solver's values to 12 digits, tolerance 1e-9).
BOOST_AUTO_TEST_CASE(random_state_claims_certified_are_accepted)
{
    Dir d;
    unsigned long long seed = 20261223;
    auto rnd = [&](double lo, double hi) {
        seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
        return lo + (hi - lo) * (double)(seed >> 11) / 9007199254740992.0;
    };
    auto num = [](double x) { char b[40]; std::snprintf(b, sizeof b, "%.6g", x); return std::string(b); };
    std::string files;
    for (int i = 0; i < 24; ++i) {
        const std::string name = "r" + std::to_string(i), nb = std::to_string((int)rnd(5, 40));
        std::string f;
        if (i % 3 == 0) {
            const std::string p = num(rnd(0.45, 1.2));
            f = path_state_case(d, name, R"({"benches":)" + nb + R"(,"pitch":)" + p + "}", rnd(0, 200),
                                "--pitch " + p + " --benches " + nb);
        } else if (i % 3 == 1) {
            const std::string p = num(rnd(1.2, 2)), r = num(rnd(3, 5.5)), q = num(rnd(0.6, 3));
            f = path_state_case(d, name, R"({"benches":)" + nb + R"(,"pitch":)" + p + "}", rnd(-60, 60),
                                "--path uturn --pitch " + p + " --radius " + r + " --ratio " + q + " --benches " + nb,
                                R"("path":"uturn","radius":)" + r + R"(,"ratio":)" + q + ",");
        } else {
            const double L0 = rnd(70, 100);  // the troupe behind the head on it at t = 0
            std::string pieces = R"({"line":{"length":)" + num(L0) + "}}";
            for (int j = 0; j < 3; ++j)
                pieces += j % 2 ? R"(,{"line":{"length":)" + num(rnd(5, 30)) + "}}"
                                : R"(,{"arc":{"radius":)" + num(rnd(1.5, 6)) + R"(,"sweep":)" + num((rnd(0, 1) < 0.5 ? -1 : 1) * rnd(0.3, 2.5)) + "}}";
            f = path_state_case(d, name, R"({"benches":)" + nb + R"(,"path":{"start":[)" + num(rnd(-5, 5)) + "," + num(rnd(-5, 5)) +
                                R"(],"heading":)" + num(rnd(-3, 3)) + R"(,"pieces":[)" + pieces + R"(,{"line":{"length":60}}],"head":)" +
                                num(L0 - 1) + "}}", rnd(0, 40));
        }
        files += " " + f;
    }
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + files);
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE(v.status == 0 || v.status == 1);
    int certified = 0, accepted = 0;
    for (int i = 0; i < 24; ++i) {
        const std::string cert = d.path + "/r" + std::to_string(i) + ".json";
        if (slurp(cert).find("\"verdict\":\"CERTIFIED\"") == std::string::npos) continue;
        ++certified;
        Run c = sh(CHECK + " " + cert);
        BOOST_TEST_INFO(cert << ": " << c.out << c.err << "\n" << slurp(cert).substr(0, 2000));
        BOOST_CHECK_EQUAL(c.status, 0);
        accepted += c.status == 0;
    }
    BOOST_TEST_MESSAGE(certified << " of 24 certified, " << accepted << " accepted");
    BOOST_CHECK_GE(certified, 20);  // a random path can turn tighter than a bench: its chain jumps
}

// collision_at on a model's path (the loop of path-loop-collides-by.json): the overlap
// by the witness's point, the separation by an edge normal; the claim turned round,
// REJECTED
BOOST_AUTO_TEST_CASE(path_collision_at_certificates_are_accepted)
{
    Dir d;
    const std::string model = R"({"benches":16,"path":{"pieces":[{"line":{"length":40}},{"arc":{"radius":2.8,"sweep":4.71238898038469}},)"
                              R"({"line":{"length":30}}],"head":38}})";
    std::ofstream(d.path + "/at.case") << R"({"id":"loop-at","model":)" << model
                                       << R"(,"claim":{"kind":"collision_at","time":17.6,"pair":[0,10],"collides":true}})";
    std::ofstream(d.path + "/apart.case") << R"({"id":"loop-apart","model":)" << model
                                          << R"(,"claim":{"kind":"collision_at","time":10,"pair":[0,10],"collides":false}})";
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + " " + d.path + "/at.case " + d.path + "/apart.case");
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE_EQUAL(v.status, 0);
    Run c = sh(CHECK + " " + d.path + "/loop-at.json " + d.path + "/loop-apart.json");
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 0);
    BOOST_CHECK_NE(c.out.find("loop-at.json: benches 0 and 10 overlap at t = 17.6 s: the witness point lies inside both"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("loop-apart.json: benches 0 and 10 are apart at t = 10 s"), std::string::npos);
    for (const char *f : {"loop-at", "loop-apart"}) {
        const bool yes = std::string(f) == "loop-at";  // it claims the overlap
        std::string p = mutate(d, d.path + "/" + f + ".json", std::string(f) + "-turned", [yes](json_t *j) {
            replace_in_case(j, yes ? "\"collides\":true" : "\"collides\":false", yes ? "\"collides\":false" : "\"collides\":true");
        });
        Run r = sh(CHECK + " " + p);
        BOOST_TEST_INFO(f << ": " << r.out << r.err);
        BOOST_CHECK_EQUAL(r.status, 1);
    }
}

// The audit's random troupes on random paths (tight hairpins, first spirals, mixed
// benches), certified by dragon-verify --audit --certificates: every certificate the
// checker reads (state and collision_at on a path) is accepted.
namespace {
// cover i of a certificate's "covers"
json_t *cover(json_t *j, size_t i) { return json_array_get(json_object_get(j, "covers"), i); }
}  // namespace

// Covers of head positions on a model's path: safe_until, first_collision (certified with
// the continuity cover, refuted by safety strictly past the upper end, or by an early
// overlap) and max_head_speed refuted by an excess, ACCEPTED; a box dropped, the window
// past the cover, a cover's filter or kind changed, a cover missing, the cover ending at
// the upper end instead of past it, the excess outside its window or of a slow handle,
// each REJECTED with its reason
BOOST_AUTO_TEST_CASE(path_covers_tile_their_window_and_are_rejected_when_cut)
{
    Dir d;
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path +
               " cases/path-loop-safe-until.json cases/path-loop-first-collision.json cases/path-straight-line-no-collision.json"
               " cases/path-keyhole-legs-collide-late.json cases/near-miss-max-head-speed-high.json");
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE_EQUAL(v.status, 0);
    const std::string su = d.path + "/path-loop-safe-until.json", fc = d.path + "/path-loop-first-collision.json",
                      nc = d.path + "/path-straight-line-no-collision.json", ms = d.path + "/near-miss-max-head-speed-high.json";
    Run c = sh(CHECK + " " + d.path + "/*.json");
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 0);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + su + ": no two benches touch for t in [0, 17.52] s"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + fc + ": the first collision is in [time - tolerance, 17.567482473] s and between benches 0 and 10"),
                   std::string::npos);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + nc + ": no two benches touch by time + tolerance (and a little beyond)"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("path-keyhole-legs-collide-late.json: benches 0 and 6 overlap at t = 14.6572459 s, before time - tolerance"),
                   std::string::npos);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + ms + ": the largest head speed is below speed - tolerance: handle 3 exceeds it"), std::string::npos);
    check_rejected(d, su, {
        {"gap", [](json_t *j) { json_array_remove(json_object_get(cover(j, 0), "boxes"), 10); }, "a gap between box 9 and box 10"},
        {"longer", [](json_t *j) { replace_in_case(j, "17.52", "17.6"); }, "the last box ends below the range's upper end"},
        {"filter", [](json_t *j) { json_object_set_new(cover(j, 0), "ex", json_pack("[i,i]", 0, 10)); }, "no cover of collisions in the certificate"},
        {"kind", [](json_t *j) { json_object_set_new(cover(j, 0), "of", json_string("ratios")); }, "no cover of collisions in the certificate"},
        // a box end no 128-bit number holds: read as written or not at all
        {"inexact", [](json_t *j) {
             json_array_set_new(json_array_get(json_object_get(cover(j, 0), "boxes"), 3), 1, json_string("40.1000000000000000000000000000000000000001"));
         }, "box 3 is not two numbers lo < hi, each exact at 128 bits"},
    });
    // the first collision: without the continuity cover, or without the cover leaving the claimed pair out
    auto drop = [](const char *of, bool filtered) {
        return [of, filtered](json_t *j) {
            json_t *cv = json_object_get(j, "covers");
            for (size_t i = 0; i < json_array_size(cv); ++i)
                if (std::string(json_string_value(json_object_get(json_array_get(cv, i), "of"))) == of &&
                    json_is_array(json_object_get(json_array_get(cv, i), "ex")) == filtered) {
                    json_array_remove(cv, i);
                    return;
                }
            BOOST_FAIL("no such cover");
        };
    };
    check_rejected(d, fc, {
        {"continuity", drop("ratios", false), "no cover of ratios in the certificate"},
        {"others", drop("collisions", true), "no cover of collisions in the certificate leaving the claimed pair out"},
    });
    // T* > 151 s needs the cover strictly past head + v 151 = 581 m
    check_rejected(d, nc, {{"at-end", [](json_t *j) {
                                json_t *b = json_object_get(cover(j, 0), "boxes");
                                json_array_set_new(json_array_get(b, json_array_size(b) - 1), 1, json_string("0x1.228p+9"));
                            }, "the last box ends below the range's upper end or at it"}});
    check_rejected(d, ms, {
        {"outside", [](json_t *j) { json_object_set_new(json_object_get(json_object_get(j, "witness"), "peak"), "s0", json_real(200)); },
         "is not in the window of head positions"},
        {"slow", [](json_t *j) { json_object_set_new(json_object_get(json_object_get(j, "witness"), "peak"), "handle", json_integer(100)); },
         "handle 100's speed ratio at head position"},
    });
}

// max_head_speed certified (a cover of speed ratios below limit / (speed - tolerance) over
// its window, and an excess at speed + tolerance) and refuted by a cover (every ratio below
// limit / (speed + tolerance) a little past both ends of its window), on a model's path and
// on the U-turn's flank of a ratio spike (ratio 2.3), ACCEPTED. A claim whose speed -
// tolerance lies above the largest head speed by 3.5e-10 relative, a box dropped, the
// window longer than the cover, a cover's kind changed, a slow handle as the excess, the
// cover at speed + tolerance not reaching past its window: each REJECTED with its reason.
BOOST_AUTO_TEST_CASE(max_head_speed_ratio_covers_are_checked_to_the_margin)
{
    Dir d;
    // the S-bend at a speed below its limit (1.4373525501 m/s): refuted by a cover
    std::string t = slurp(std::string(DRAGON_SOURCE_DIR) + "/cases/path-s-bend-max-head-speed.json");
    const std::string bend = d.path + "/slow-bend.json";
    for (const auto &r : std::vector<std::pair<std::string, std::string>>{
             {"\"path-s-bend-max-head-speed\"", "\"slow-bend\""}, {"\"speed\": 1.43735255", "\"speed\": 1.4373525"},
             {"\"certified\"", "\"refuted\""}}) {
        BOOST_REQUIRE(t.find(r.first) != std::string::npos);
        t.replace(t.find(r.first), r.first.size(), r.second);
    }
    std::ofstream(bend) << t;
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + "/c cases/path-s-bend-max-head-speed.json " + bend +
               " cases/max-head-speed-ratio-2.3-window-end.json");
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE_EQUAL(v.status, 0);
    const std::string sb = d.path + "/c/path-s-bend-max-head-speed.json", sl = d.path + "/c/slow-bend.json",
                      sp = d.path + "/c/max-head-speed-ratio-2.3-window-end.json";
    Run c = sh(CHECK + " " + sb + " " + sl + " " + sp);
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 0);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + sb + ": the largest head speed is in [speed - tolerance, speed + tolerance]: every speed ratio "
                              "is below limit / (speed - tolerance) over its window"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + sl + ": the largest head speed is above speed + tolerance"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("ACCEPTED  " + sp + ": the largest head speed is in"), std::string::npos);
    check_rejected(d, sb, {
        // v_lo = 1.4373525506 > v* = 1.4373525501: at the peak (54.9 m) a ratio exceeds limit /
        // v_lo by 3.5e-10 relative, which the cover's box enclosures must not hide
        {"tighter", [](json_t *j) {
             replace_in_case(j, "\"speed\": 1.43735255", "\"speed\": 1.4373525516");
             replace_in_case(j, "\"tolerance\": 1e-08", "\"tolerance\": 1e-09");
             replace_in_case(j, "      30\n", "      29.99\n");  // the window of head positions inside the cover's
         }, "its speed ratio is not proven below the bound"},
        {"gap", [](json_t *j) { json_array_remove(json_object_get(cover(j, 0), "boxes"), 20); }, "a gap between box 19 and box 20"},
        {"longer", [](json_t *j) { replace_in_case(j, "      30\n", "      31\n"); }, "the last box ends below the range's upper end"},
        {"kind", [](json_t *j) { json_object_set_new(cover(j, 0), "of", json_string("collisions")); }, "no cover of ratios in the certificate"},
        {"slow", [](json_t *j) { json_object_set_new(json_object_get(json_object_get(j, "witness"), "peak"), "handle", json_integer(0)); },
         "at speed + tolerance: handle 0's speed ratio at head position"},
    });
    // the shortcuts' own tests (each ACCEPTED by a checker without it, measured): the peak
    // at the joint of two wide boxes, at the tighter claim, needs the ratios' derivative
    // (the mean-value form's r_k rho' term); the ratio-2.3 cover's last box stretched past
    // the spike, where a nearer root appears, needs the link's centred form in the leader's
    // arc length to keep its leader term
    auto hex = [](double x) { char b[40]; std::snprintf(b, sizeof b, "%a", x); return std::string(b); };
    check_rejected(d, sb, {{"split", [&hex](json_t *j) {
                                replace_in_case(j, "\"speed\": 1.43735255", "\"speed\": 1.4373525516");
                                replace_in_case(j, "\"tolerance\": 1e-08", "\"tolerance\": 1e-09");
                                replace_in_case(j, "      30\n", "      29.99\n");
                                const double s = json_real_value(json_object_get(json_object_get(json_object_get(j, "witness"), "peak"), "s0"));
                                json_t *b = json_object_get(cover(j, 0), "boxes"), *nb = json_array();
                                double lo = NAN, hi = NAN;
                                for (size_t i = 0; i < json_array_size(b); ++i) {
                                    const double a = std::strtod(json_string_value(json_array_get(json_array_get(b, i), 0)), nullptr),
                                                 e = std::strtod(json_string_value(json_array_get(json_array_get(b, i), 1)), nullptr);
                                    if (e <= s - 1e-4 || a >= s + 1e-4) {
                                        if (a >= s + 1e-4 && std::isfinite(lo)) {  // the two boxes meeting at the peak, once
                                            json_array_append_new(nb, json_pack("[s,s]", hex(lo).c_str(), hex(s).c_str()));
                                            json_array_append_new(nb, json_pack("[s,s]", hex(s).c_str(), hex(hi).c_str()));
                                            lo = NAN;
                                        }
                                        json_array_append(nb, json_array_get(b, i));
                                    } else {
                                        if (!(lo <= a)) lo = a;
                                        hi = e;
                                    }
                                }
                                json_object_set_new(cover(j, 0), "boxes", nb);
                            }, "its speed ratio is not proven below the bound"}});
    check_rejected(d, sp, {{"past-spike", [&hex](json_t *j) {
                                json_t *b = json_object_get(cover(j, 0), "boxes");
                                json_array_set_new(json_array_get(b, json_array_size(b) - 1), 1, json_string(hex(14.346261).c_str()));
                            }, "handle 1: another root behind handle 0, nearer than this one, is not ruled out"}});
    check_rejected(d, sl, {{"short", [](json_t *j) {
                                json_t *b = json_object_get(cover(j, 0), "boxes");
                                json_array_remove(b, json_array_size(b) - 1);
                            }, "the last box ends below the range's upper end or at it"}});
}

BOOST_AUTO_TEST_CASE(audit_claims_on_random_paths_are_accepted)
{
    Dir d;
    Run v = sh(VERIFY + " --audit 30 --seed 4 --paths random --no-progress --certificates " + d.path);
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE_EQUAL(v.status, 0);
    Run c = sh(CHECK + " " + d.path + "/*.json");
    BOOST_TEST_INFO(c.out << c.err);
    int accepted = 0, unchecked = 0, rejected = 0;
    std::istringstream in(c.out);
    for (std::string l; std::getline(in, l);) {
        if (l.rfind("ACCEPTED", 0) == 0) ++accepted;
        else if (l.find(": not checked:") != std::string::npos) ++unchecked;
        else if (l.rfind("REJECTED", 0) == 0) ++rejected;
    }
    BOOST_TEST_MESSAGE(accepted << " accepted, " << unchecked << " not checked");
    BOOST_CHECK_EQUAL(rejected, 0);
    BOOST_CHECK_EQUAL(unchecked, 0);  // every kind the random-path audit draws is checked,
    BOOST_CHECK_EQUAL(accepted, std::stoi(sh("ls " + d.path + "/*.json | wc -l").out));  // and every certificate accepted
    BOOST_CHECK_GE(accepted, 20);
}

namespace {
// the arc length of a root of |P(s) - P(s_k)| = d on the U-turn path behind s_k other
// than the first: scanning back from the first root past the point where the distance
// has come down below d again (libdragon's doubles: the certificate's hints are not trusted)
double farther_root(const dragon_uturn_t &u, double sk, double first, double d)
{
    double pk[2], p[2];
    dragon_uturn_eval(&u, sk, pk, nullptr, nullptr);
    auto g = [&](double s) { dragon_uturn_eval(&u, s, p, nullptr, nullptr); return std::hypot(p[0] - pk[0], p[1] - pk[1]) - d; };
    double s = first - 0.01, prev = g(s);
    bool below = false;
    for (; s > first - 200; s -= 0.01) {
        const double v = g(s);
        if (v < 0) below = true;
        if (below && prev < 0 && v >= 0) {  // a crossing: bisect it
            double lo = s, hi = s + 0.01;
            for (int i = 0; i < 60; ++i) (g(0.5 * (lo + hi)) >= 0 ? lo : hi) = 0.5 * (lo + hi);
            return 0.5 * (lo + hi);
        }
        prev = v;
    }
    return NAN;
}
}  // namespace

// State claims on the U-turn path: every shipped one ACCEPTED (the refuted by their
// witness); a hint moved to a root ahead, or to a root farther behind than the first
// (the nearer one then lies between: a second root is not ruled out), REJECTED
BOOST_AUTO_TEST_CASE(uturn_state_certificates_prove_each_handle_the_first_behind)
{
    Dir d;
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path +
               " cases/dragon-uturn-state-t*.json cases/dragon-uturn-state-tm*.json cases/audit-2-7-uturn-state*.json");
    BOOST_TEST_INFO(v.out << v.err);
    BOOST_REQUIRE_EQUAL(v.status, 0);
    Run c = sh(CHECK + " " + d.path + "/*.json");
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 0);
    BOOST_CHECK_NE(c.out.find("dragon-uturn-state-t0.json: all 672 claimed values proven within 5e-07 (224 handles"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("dragon-uturn-state-tm100.json: all 672 claimed values proven within 5e-07"), std::string::npos);
    BOOST_CHECK_NE(c.out.find("audit-2-7-uturn_state-near-miss.json: handle 1 x is proven farther than 1e-07"), std::string::npos);
    // at t = 0 the head is at the entry and handle 1 on the spiral in; at t = 50 the
    // troupe's front is on the spiral out and handles on both arcs
    dragon_uturn_t u;
    BOOST_REQUIRE_EQUAL(dragon_uturn_init(1.7, 4.5, 2, &u), DRAGON_OK);
    const std::string t0 = d.path + "/dragon-uturn-state-t0.json", t50 = d.path + "/dragon-uturn-state-t50.json";
    auto hint = [](const std::string &f, int k) {
        json_error_t e;
        json_t *j = json_load_file(f.c_str(), 0, &e);
        const double h = std::atof(json_string_value(json_array_get(json_object_get(json_object_get(j, "hints"), "s"), k)));
        json_decref(j);
        return h;
    };
    struct M { std::string from; int k; double to; const char *reason; };
    const double s0 = hint(t0, 0), s1 = hint(t0, 1);
    std::vector<M> ms = {
        {t0, 1, s0 + (s0 - s1), "handle 1: the link's root is not proven behind handle 0"},
        {t0, 1, farther_root(u, s0, s1, 2.86), "handle 1: another root behind handle 0, nearer than this one, is not ruled out"},
    };
    for (int k : {3, 20}) {  // a body bench on an arc, and on the spiral in
        const double a = hint(t50, k), b = hint(t50, k + 1);
        ms.push_back({t50, k + 1, farther_root(u, a, b, 1.65), "nearer than this one, is not ruled out"});
    }
    int i = 0;
    for (const M &m : ms) {
        BOOST_REQUIRE(std::isfinite(m.to));
        check_rejected(d, m.from, {{"moved" + std::to_string(i++), [&m](json_t *j) {
                                        char b[40];
                                        std::snprintf(b, sizeof b, "%.17g", m.to);
                                        json_array_set_new(json_object_get(json_object_get(j, "hints"), "s"), (size_t)m.k, json_string(b));
                                    }, m.reason}});
    }
    // the path's radius moved in the case text: the hints no longer fit
    std::string p = mutate(d, t50, "radius", [](json_t *j) {
        replace_in_case(j, "\"path\": \"uturn\"", "\"radius\": 4.6, \"path\": \"uturn\"");
    });
    Run r = sh(CHECK + " " + p);
    BOOST_TEST_INFO(r.out << r.err);
    BOOST_CHECK_EQUAL(r.status, 1);
}

namespace {
// a random node of j (objects and arrays walked at random), replaced by a value of
// another type, or removed
void shake(json_t *j, unsigned &seed)
{
    auto rnd = [&seed](unsigned n) { seed = seed * 1103515245u + 12345u; return (seed >> 16) % n; };
    json_t *parent = j;
    const char *key = nullptr;
    size_t index = 0;
    for (int depth = 0; depth < 6; ++depth) {
        json_t *cur = key ? json_object_get(parent, key) : (parent == j && depth == 0 ? j : json_array_get(parent, index));
        if (json_is_object(cur) && json_object_size(cur) && rnd(4)) {
            size_t n = rnd((unsigned)json_object_size(cur)), i = 0;
            const char *k;
            json_t *v;
            json_object_foreach(cur, k, v) { if (i++ == n) { parent = cur; key = k; break; } }
            (void)v;
        } else if (json_is_array(cur) && json_array_size(cur) && rnd(4)) {
            parent = cur;
            key = nullptr;
            index = rnd((unsigned)json_array_size(cur));
        } else break;
    }
    if (parent == j && !key) return;
    json_t *repl[] = {json_integer(-7), json_real(1e308), json_string("0x1p+2000"), json_string("nan"), json_null(),
                      json_true(), json_array(), json_object(), json_string(""), json_integer(1000000)};
    json_t *v = repl[rnd(10)];
    for (json_t *r : repl)
        if (r != v) json_decref(r);
    if (key) {
        if (rnd(5) == 0) json_object_del(parent, key);
        else json_object_set_new(parent, key, v), v = nullptr;
    } else {
        if (rnd(5) == 0) json_array_remove(parent, index);
        else json_array_set_new(parent, index, v), v = nullptr;
    }
    if (v) json_decref(v);
}
}  // namespace

// The checker's own fuzzing: 120 certificates with a random node replaced by another
// type or removed, or cut short, never crash it (exit 0, 1 or 2; under ASan too).
BOOST_AUTO_TEST_CASE(shaken_certificates_never_crash_the_checker)
{
    Dir d;
    const std::string model = R"("model":{"benches":12})";
    std::ofstream(d.path + "/s.case") << R"({"id":"s",)" + model + R"(,"claim":{"kind":"safe_until","time":30}})";
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + " " + d.path + "/s.case cases/dragon-state-t60.json"
               " cases/collide-head-body8-at-413.json cases/paper-safe-time.json cases/dragon-uturn-state-t50.json"
               " cases/path-loop-safe-until.json cases/near-miss-max-head-speed-high.json");
    BOOST_REQUIRE_EQUAL(v.status, 0);
    unsigned seed = 12345;
    int runs = 0;
    for (const char *f : {"s", "dragon-state-t60", "collide-head-body8-at-413", "paper-safe-time", "dragon-uturn-state-t50",
                          "path-loop-safe-until", "near-miss-max-head-speed-high"}) {
        for (int i = 0; i < 30; ++i) {
            json_error_t e;
            json_t *j = json_load_file((d.path + "/" + f + ".json").c_str(), 0, &e);
            BOOST_REQUIRE(j);
            for (int q = 0; q <= i % 3; ++q) shake(j, seed);
            std::string p = d.path + "/shaken.json";
            char *text = json_dumps(j, JSON_COMPACT);
            std::string t = text ? text : "";
            free(text);
            json_decref(j);
            if (i % 8 == 7) t = t.substr(0, t.size() * (i % 5 + 1) / 7);  // cut short
            std::ofstream(p, std::ios::trunc) << t;
            Run c = sh("timeout 60 " + CHECK + " " + p + " > /dev/null 2>&1; echo rc=$?");
            const bool clean = c.out.find("rc=0") != std::string::npos || c.out.find("rc=1") != std::string::npos ||
                               c.out.find("rc=2") != std::string::npos;
            BOOST_CHECK_MESSAGE(clean, f << " #" << i << ": " << c.out << " for " << t.substr(0, 300));
            ++runs;
        }
    }
    BOOST_CHECK_EQUAL(runs, 210);
}

// What the review of the checker found (issue #27): a witness time that is no plain
// decimal (a "@angle" text, 130 digits) is refused before anything reads it; a sweep
// whose span reaches past the spiral's centre (theta_0 < 0, where the links' first root
// behind is not proven) is refused; a certificate's file name has no folder part.
BOOST_AUTO_TEST_CASE(witness_times_are_plain_decimals_and_sweeps_stay_off_the_centre)
{
    Dir d;
    std::ofstream(d.path + "/c.case") << R"({"id":"a/b","model":{"benches":3,"pitch":20,"start_turn":32},"claim":{"kind":"safe_until","time":1000}})";
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + " " + d.path + "/c.case cases/paper-safe-time.json");
    BOOST_REQUIRE_EQUAL(v.status, 0);
    BOOST_REQUIRE(std::ifstream(d.path + "/a_b.json").good());  // the id's '/' is no folder
    // the head reaches the centre at about 64350.157465359 s: a span past it
    std::string p = mutate(d, d.path + "/a_b.json", "centre", [](json_t *j) {
        replace_in_case(j, "1000", "64350.1574653593155");
        json_object_set_new(json_array_get(json_object_get(j, "sweeps"), 0), "until", json_string("64350.1574653593155"));
    });
    Run c = sh(CHECK + " " + p);
    BOOST_TEST_INFO(c.out << c.err);
    BOOST_CHECK_EQUAL(c.status, 1);
    BOOST_CHECK_NE(c.out.find("is not proven positive: past the spiral's centre"), std::string::npos);
    for (const char *tw : {"@0x1.ap+4", "412.474000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000001"}) {
        p = mutate(d, d.path + "/paper-safe-time.json", "time", [tw](json_t *j) {
            json_object_set_new(json_object_get(j, "witness"), "time", json_string(tw));
        });
        c = sh(CHECK + " " + p);
        BOOST_CHECK_EQUAL(c.status, 1);
        BOOST_CHECK_NE(c.out.find("the overlap's instant is not a plain decimal"), std::string::npos);
    }
}

// The certificates follow their schema, docs/schema/certificate-1.schema.json: the
// required members, the constants and enumerations, the sweeps' members and boxes
// (the schema's own pattern of an exact double), read from the schema file itself.
// (A full JSON Schema validator, python3-jsonschema, also accepts all 99 certificates
// of the shipped cases; it is not among the project's packages.)
BOOST_AUTO_TEST_CASE(written_certificates_follow_the_schema)
{
    Dir d;
    std::ofstream(d.path + "/s.case") << R"({"id":"s","model":{"benches":12},"claim":{"kind":"safe_until","time":30}})";
    Run v = sh(VERIFY + " --no-progress --certificates " + d.path + " " + d.path +
               "/s.case cases/dragon-state-t60-one-off.json cases/collide-head-body8-at-412.json cases/paper-safe-time.json"
               " cases/paper-min-pitch.json cases/path-loop-first-collision.json");
    BOOST_REQUIRE_EQUAL(v.status, 0);
    json_error_t e;
    json_t *schema = json_load_file((std::string(DRAGON_SOURCE_DIR) + "/docs/schema/certificate-1.schema.json").c_str(), 0, &e);
    BOOST_REQUIRE(schema);
    const json_t *props = json_object_get(schema, "properties");
    auto in_enum = [](const json_t *en, const json_t *v) {
        for (size_t i = 0; i < json_array_size(en); ++i)
            if (json_equal(json_array_get(en, i), v)) return true;
        return false;
    };
    const std::regex hex(json_string_value(json_object_get(json_object_get(json_object_get(schema, "$defs"), "hexdouble"), "pattern")));
    const json_t *sweep_item = json_object_get(json_object_get(props, "sweeps"), "items");
    const json_t *cover_item = json_object_get(json_object_get(props, "covers"), "items");
    int n = 0, sweeps = 0, pitch_boxes = 0, covers = 0;
    for (const char *f : {"s", "dragon-state-t60-one-off", "collide-head-body8-at-412", "paper-safe-time", "paper-min-pitch",
                          "path-loop-first-collision"}) {
        json_t *c = json_load_file((d.path + "/" + f + ".json").c_str(), 0, &e);
        BOOST_REQUIRE_MESSAGE(c, f);
        ++n;
        const json_t *req = json_object_get(schema, "required");
        for (size_t i = 0; i < json_array_size(req); ++i)
            BOOST_CHECK_MESSAGE(json_object_get(c, json_string_value(json_array_get(req, i))), f << ": no " << json_string_value(json_array_get(req, i)));
        BOOST_CHECK(json_equal(json_object_get(json_object_get(props, "format"), "const"), json_object_get(c, "format")));
        BOOST_CHECK(json_equal(json_object_get(json_object_get(props, "version"), "const"), json_object_get(c, "version")));
        BOOST_CHECK(in_enum(json_object_get(json_object_get(props, "kind"), "enum"), json_object_get(c, "kind")));
        BOOST_CHECK(in_enum(json_object_get(json_object_get(props, "verdict"), "enum"), json_object_get(c, "verdict")));
        BOOST_CHECK(json_is_boolean(json_object_get(c, "checkable")) && json_is_string(json_object_get(c, "case")));
        const json_t *sw = json_object_get(c, "sweeps");
        for (size_t i = 0; i < json_array_size(sw); ++i) {
            const json_t *x = json_array_get(sw, i);
            ++sweeps;
            const json_t *sreq = json_object_get(sweep_item, "required");
            for (size_t q = 0; q < json_array_size(sreq); ++q) BOOST_CHECK(json_object_get(x, json_string_value(json_array_get(sreq, q))));
            const json_t *boxes = json_object_get(x, "boxes");
            BOOST_CHECK_GE(json_array_size(boxes), 1u);
            for (size_t b = 0; b < json_array_size(boxes); ++b) {
                const json_t *bx = json_array_get(boxes, b);
                BOOST_REQUIRE_EQUAL(json_array_size(bx), 3u);
                BOOST_CHECK(std::regex_match(json_string_value(json_array_get(bx, 0)), hex));
                BOOST_CHECK(std::regex_match(json_string_value(json_array_get(bx, 1)), hex));
                BOOST_CHECK(json_is_integer(json_array_get(bx, 2)) && json_integer_value(json_array_get(bx, 2)) >= 0 &&
                            json_integer_value(json_array_get(bx, 2)) <= 2);
            }
        }
        const json_t *cv = json_object_get(c, "covers");
        for (size_t i = 0; i < json_array_size(cv); ++i) {
            const json_t *x = json_array_get(cv, i);
            ++covers;
            const json_t *creq = json_object_get(cover_item, "required");
            for (size_t q = 0; q < json_array_size(creq); ++q) BOOST_CHECK(json_object_get(x, json_string_value(json_array_get(creq, q))));
            BOOST_CHECK(in_enum(json_object_get(json_object_get(json_object_get(cover_item, "properties"), "of"), "enum"), json_object_get(x, "of")));
            const json_t *boxes = json_object_get(x, "boxes");
            BOOST_CHECK_GE(json_array_size(boxes), 1u);
            for (size_t b = 0; b < json_array_size(boxes); ++b) {
                const json_t *bx = json_array_get(boxes, b);
                BOOST_REQUIRE_EQUAL(json_array_size(bx), 2u);
                BOOST_CHECK(std::regex_match(json_string_value(json_array_get(bx, 0)), hex));
                BOOST_CHECK(std::regex_match(json_string_value(json_array_get(bx, 1)), hex));
            }
        }
        const json_t *pb = json_object_get(c, "pitch_boxes");
        const json_t *pbreq = json_object_get(json_object_get(json_object_get(props, "pitch_boxes"), "items"), "required");
        const std::regex dec("^-?[0-9]+(\\.[0-9]+)?(e[-+]?[0-9]+)?$");
        for (size_t i = 0; i < json_array_size(pb); ++i) {
            const json_t *x = json_array_get(pb, i);
            ++pitch_boxes;
            for (size_t q = 0; q < json_array_size(pbreq); ++q) BOOST_CHECK(json_object_get(x, json_string_value(json_array_get(pbreq, q))));
            BOOST_CHECK(std::regex_match(json_string_value(json_object_get(x, "lo")), dec));
            BOOST_CHECK(std::regex_match(json_string_value(json_object_get(x, "hi")), dec));
            const std::string th = json_string_value(json_object_get(x, "theta"));
            BOOST_CHECK_MESSAGE(th == "start" || std::regex_match(th, dec), th);
            BOOST_CHECK_EQUAL(json_array_size(json_object_get(x, "pair")), 2u);
        }
        const json_t *ref = json_object_get(c, "refuted");
        if (ref) {
            BOOST_CHECK(json_is_integer(json_object_get(ref, "handle")));
            BOOST_CHECK(in_enum(json_object_get(json_object_get(json_object_get(json_object_get(props, "refuted"), "properties"), "quantity"), "enum"),
                                json_object_get(ref, "quantity")));
        }
        json_decref(c);
    }
    BOOST_CHECK_EQUAL(n, 6);
    BOOST_CHECK_GE(sweeps, 1);
    BOOST_CHECK_EQUAL(covers, 3);  // path-loop-first-collision: before, the continuity, the other pairs
    BOOST_CHECK_GE(pitch_boxes, 1);  // paper-min-pitch: refuted by boxes
    json_decref(schema);
}

BOOST_AUTO_TEST_CASE(malformed_certificates_exit_2_naming_the_place)
{
    Dir d;
    auto put = [&](const std::string &name, const std::string &body) {
        std::ofstream(d.path + "/" + name) << body;
        return d.path + "/" + name;
    };
    struct B { std::string body, msg; };
    const B bs[] = {
        {"{\"format\":\"dragon-certificate\",\n \"version\":1,,}", ":2:14: error: string or '}' expected"},
        {"[1,2]", "format: not a dragon certificate"},
        {"{\"format\":\"dragon-certificate\",\"version\":2}", "version: this checker reads certificates of version 1"},
        {"{\"format\":\"dragon-certificate\",\"version\":1,\"kind\":\"state\",\"verdict\":\"MAYBE\",\"case\":\"{}\"}",
         "a kind and a verdict CERTIFIED or REFUTED are needed"},
        {"{\"format\":\"dragon-certificate\",\"version\":1,\"kind\":\"state\",\"verdict\":\"CERTIFIED\"}", "case: the claim file's text is needed"},
        {"{\"format\":\"dragon-certificate\",\"version\":1,\"kind\":\"state\",\"verdict\":\"CERTIFIED\",\"case\":\"{\\\"id\\\": 3}\"}",
         "(its case):1:8: error: id"},
        {"", ":1:0: error:"},
    };
    int i = 0;
    for (const B &b : bs) {
        std::string p = put("bad" + std::to_string(i++), b.body);
        Run c = sh(CHECK + " " + p);
        BOOST_TEST_INFO(b.body << " -> " << c.err);
        BOOST_CHECK_EQUAL(c.status, 2);
        BOOST_CHECK_NE(c.err.find(b.msg), std::string::npos);
    }
    Run none = sh(CHECK);
    BOOST_CHECK_EQUAL(none.status, 2);
    Run missing = sh(CHECK + " /nonexistent.json");
    BOOST_CHECK_EQUAL(missing.status, 2);
    BOOST_CHECK_NE(missing.err.find("/nonexistent.json"), std::string::npos);
}
