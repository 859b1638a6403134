// main.cpp - dragon-verify: certify or refute the claims in case files.
// Exit status: 0 every verdict matches its "expect" (CERTIFIED where none is
// given), 1 some verdict differs, 2 bad input (after reporting every file).
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/stat.h>
#include <vector>
#include "claims.h"
#include "certificate.h"
#include "fast.h"
#include "exact.h"
#include "progress.h"
#include "workbook.h"
#include "workbook_check.h"
#include "audit.h"
#include "atlas.h"
#include "reuse.h"
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <fstream>
#include <sstream>
#include <thread>
#include <flint/flint.h>

namespace {

void usage(FILE *f)
{
    std::fprintf(f,
                 "usage: dragon-verify [--json] [--tighten] [--certificates DIR] [--budget SECONDS] [--max-prec BITS]\n"
                 "                     [--progress | --no-progress] [--no-reuse] [--arb-only] [-j N] FILE...\n"
                 "       dragon-verify --workbook [--time T] [--tolerance 1e-6] [--json | --jsonl] [--report DIR] [--first]\n"
                 "                     [--max-wrong N|all] [--pitch P] [--speed V] [--benches N] [--start-turn K] [--radius R] [--ratio K] FILE.xlsx...\n"
                 "       dragon-verify --audit N [--seed S] [--kinds K,...] [--paths random] [--out DIR] [--certificates DIR] [--budget SECONDS]\n"
                 "                     [--json] [--progress]\n"
                 "       dragon-verify --atlas KIND --vary FIELD=LO:HI:STEP [--vary ...] [--set FIELD=V ...] [--case FILE]\n"
                 "                     [--tolerance 1e-12] [-j N] [--emit] [--json] -o DIR\n"
                 "       dragon-verify --resume DIR [-j N]   |   dragon-verify --atlas-merge DIR RESULTS.jsonl...\n"
                 "       dragon-verify --version\n"
                 "Certifies or refutes the claim in each case file (docs/design.md §3) with Arb ball\n"
                 "enclosures and exact CGAL predicates. Verdicts: CERTIFIED, REFUTED (with a proven\n"
                 "witness), UNDECIDED (with the reason). Exit 0 when every verdict matches the case's\n"
                 "\"expect\" (CERTIFIED when absent), 1 otherwise, 2 on bad input.\n"
                 "--tighten: for first_collision, min_pitch and max_head_speed cases, certify a bracket no wider\n"
                 "than 1e-12 (13 decimals) around a high-precision candidate and print the certified digits.\n"
                 "--no-reuse: decide every claim on its own (by default a range that an earlier claim of the\n"
                 "run proved about the same model -- a sweep, a cover -- is not proven again).\n"
                 "-j N: claims decided at once (default 2, at most the cores); reported in the files' order,\n"
                 "with the verdicts of one after the other (but where a claim runs out of its wall-time --budget).\n"
                 "--certificates DIR: per CERTIFIED or REFUTED claim, DIR/ID.json with its witness, the claim's\n"
                 "text and what dragon-check needs to re-check it (no claim then reuses another's proof, and\n"
                 "the sweeps prove every pair on every box, as the checker does: no time shift).\n"
                 "--arb-only: decide every box of a spiral sweep, every state claim and workbook cell in Arb\n"
                 "alone, without the double-interval level first (slower; the same verdicts: for\n"
                 "comparison and benchmarks).\n"
                 "--progress: one live line on stderr per running claim (share of the range proven,\n"
                 "boxes, pairs, elapsed, time left); the default on a terminal without --json.\n"
                 "--workbook: check contest workbooks (result1, result4; result2 with --time T) cell by cell:\n"
                 "every value proven within --tolerance (default 1e-6) of the true one, or refuted with the\n"
                 "proven enclosure, or missing. Verdict REFUTED (a cell proven wrong), INCOMPLETE (none wrong, some\n"
                 "missing), UNDECIDED or CERTIFIED. Exit 0 all certified, 1 otherwise, 2 unreadable or ambiguous\n"
                 "(two columns for one instant, two rows for one handle, sheets named alike; --first takes the first).\n"
                 "--max-wrong N: list at most N cells that are not certified (default 20 in text, 1000 in JSON).\n"
                 "--audit N: draw N models and questions (seeded), ask libdragon, claim its answers at its documented\n"
                 "precision and decide them; kinds: state, collision_at, first_collision, min_pitch, uturn_state,\n"
                 "max_head_speed (taken in turn). --paths random: random troupes on random paths of lines, arcs\n"
                 "and spirals instead (kinds state, collision_at, first_collision, max_head_speed).\n"
                 "A refuted claim is written to --out (default audit-refuted) and the run exits 1. Ends with 'audit: N claims, C certified, R refuted, U undecided in T s (seed S)'.\n"
                 "--atlas KIND (first_collision, min_pitch, max_head_speed, uturn): certify the answer at every point of\n"
                 "a grid of models, each to a bracket no wider than --tolerance (default 1e-12); FIELD is pitch,\n"
                 "head_speed, start_turn, benches, head_length, body_length, tail_length, width, handle_inset, radius,\n"
                 "ratio or limit (those that apply to KIND); two --vary make a grid; --set fixes a field; --case FILE\n"
                 "takes its model and claim setting as the base. Writes DIR/atlas.csv, atlas.jsonl (appended per point:\n"
                 "--resume DIR continues an interrupted atlas), atlas.svg and atlas.png. -j N: points at once.\n"
                 "--emit: write DIR/manifest.json and one case file per point (DIR/points/) instead; decide them anywhere\n"
                 "(dragon-verify --jsonl DIR/points/*.json, GNU parallel, a job array) and --atlas-merge DIR the results.\n"
                 "--jsonl: one JSON line per case (or per workbook) instead of a JSON array.\n");
}

void print_version()
{
    std::printf("dragon-verify %s\n%s\n", DRAGON_VERSION_STRING, dv::exact_library_versions().c_str());
}

bool parse_num(const char *s, double lo, double hi, double &out)
{
    if (!s) return false;
    char *end;
    errno = 0;
    double v = std::strtod(s, &end);
    if (end == s || *end || errno || !(v >= lo && v <= hi)) return false;
    out = v;
    return true;
}

// --workbook: every cell of each workbook; exit 0 all certified, 1 any refuted,
// missing or undecided, 2 any workbook unreadable
// An output folder of dragon-verify (--report, --certificates): created as mkdir -p
// when missing (said on stderr), 2 with the reason when it cannot be.
int out_folder(const char *opt, const std::string &dir)
{
    char why[600];
    int created = 0;
    if (dragon_output_mkdirs(dir.c_str(), &created, why, sizeof why) != DRAGON_OK) {
        std::fprintf(stderr, "dragon-verify: error: %s: %s\n", opt, why);
        return 2;
    }
    if (created) std::fprintf(stderr, "dragon-verify: created the folder %s\n", dir.c_str());
    return 0;
}

// --workbook: every cell of each workbook; exit 0 all certified, 1 any refuted,
// missing (INCOMPLETE) or undecided, 2 any workbook unreadable or ambiguous
int check_workbooks(const std::vector<std::string> &files, const dv::WorkbookOptions &opt, bool json, bool jsonl,
                    const std::string &report_dir, long max_wrong_text, long max_wrong_json)
{
    if (!report_dir.empty() && out_folder("--report", report_dir)) return 2;
    bool bad = false, wrong = false;
    if (json) std::printf("[");
    for (size_t i = 0; i < files.size(); ++i) {
        dv::WorkbookReport r = dv::check_workbook(files[i], opt);
        if (r.bad_input) {
            bad = true;
            std::fprintf(stderr, "%s\n", r.error.c_str());
        } else if (r.total(dv::CellResult::CERTIFIED) != (long)r.cells.size()) wrong = true;
        if (jsonl) std::printf("%s\n", dv::workbook_json(r, max_wrong_json).c_str());
        else if (json) std::printf("%s\n%s", i ? "," : "", dv::workbook_json(r, max_wrong_json).c_str());
        else if (!r.bad_input) std::printf("%s", dv::workbook_text(r, max_wrong_text).c_str());
        std::fflush(stdout);
        std::string why;
        if (!report_dir.empty() && !r.bad_input && !dv::workbook_report_files(r, report_dir, why)) {
            std::fprintf(stderr, "dragon-verify: error: %s\n", why.c_str());
            bad = true;
        }
    }
    if (json) std::printf("\n]\n");
    return bad ? 2 : wrong ? 1 : 0;
}

dv::Verdict expected_verdict(dragon_expect e)
{
    switch (e) {
    case DRAGON_EXPECT_REFUTED: return dv::Verdict::REFUTED;
    case DRAGON_EXPECT_UNDECIDED: return dv::Verdict::UNDECIDED;
    default: return dv::Verdict::CERTIFIED;
    }
}

}  // namespace

int main(int argc, char **argv)
{
    dv::Options opt;
    bool json = false, tighten = false, no_reuse = false;
    int progress_flag = -1;  // -1: on a terminal unless --json
    bool workbook = false, jsonl = false, model_opts = false;
    dv::WorkbookOptions wopt;
    wopt.model = dragon_model_default();
    std::string report_dir;
    std::string cert_dir;
    long max_wrong_text = 20, max_wrong_json = 1000;  // --max-wrong: cells listed in the text / JSON reports
    std::vector<std::string> files;
    bool audit = false, paths_given = false;
    dv::AuditOptions aopt;
    bool aopt_budget_default = true;  // --audit's budget per claim: 60 s unless --budget says
    dv::atlas::Spec aspec;
    dv::atlas::RunOptions aro;
    bool atlas = false, atlas_merge = false, tolerance_given = false;
    bool jobs_given = false;  // -j N: atlas points, or case files, at once
    std::string merge_dir;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : nullptr;
        if (a == "--help" || a == "-h") { usage(stdout); return 0; }
        if (a == "--version") { print_version(); return 0; }
        if (a == "--json") json = true;
        else if (a == "--atlas" || a == "--vary" || a == "--set" || a == "--case" || a == "-o" || a == "--resume" ||
                 a == "--atlas-merge") {
            if (!v) { std::fprintf(stderr, "dragon-verify: error: %s needs a value\n", a.c_str()); return 2; }
            std::string why;
            if (a == "--atlas") { atlas = true; aspec.kind = v; }
            else if (a == "--vary") {
                dv::atlas::Vary va;
                if (!dv::atlas::parse_vary(v, va, why)) { std::fprintf(stderr, "dragon-verify: error: %s\n", why.c_str()); return 2; }
                aspec.vary.push_back(va);
            } else if (a == "--set") {
                std::string kv = v;
                size_t eq = kv.find('=');
                if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size()) {
                    std::fprintf(stderr, "dragon-verify: error: --set needs FIELD=DECIMAL (got '%s')\n", v);
                    return 2;
                }
                aspec.set.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
            } else if (a == "--case") aspec.base_file = v;
            else if (a == "-o") aro.dir = v;
            else if (a == "--resume") { aro.resume = true; aro.dir = v; }
            else { atlas_merge = true; merge_dir = v; }
            ++i;
        } else if (a == "-j") {
            double d;
            if (!parse_num(v, 1, 256, d) || d != std::floor(d)) {
                std::fprintf(stderr, "dragon-verify: error: -j needs a whole number from 1 to 256 (got '%s')\n", v ? v : "");
                return 2;
            }
            aro.threads = (int)d;
            jobs_given = true;
            ++i;
        } else if (a == "--emit") aro.emit = true;
        else if (a == "--audit" || a == "--seed") {
            double d;
            if (!v || !parse_num(v, a == "--audit" ? 1 : 0, 1e15, d) || d != std::floor(d)) {
                std::fprintf(stderr, "dragon-verify: error: %s needs a whole number%s (got '%s')\n", a.c_str(),
                             a == "--audit" ? " >= 1" : " >= 0", v ? v : "");
                return 2;
            }
            if (a == "--audit") { audit = true; aopt.n = (long)d; }
            else aopt.seed = (std::uint64_t)d;
            ++i;
        } else if (a == "--kinds") {
            if (!v) { std::fprintf(stderr, "dragon-verify: error: --kinds needs a list such as state,min_pitch\n"); return 2; }
            std::string list = v, item;
            std::stringstream ss(list);
            while (std::getline(ss, item, ','))
                if (!item.empty()) aopt.kinds.push_back(item);
            ++i;
        } else if (a == "--paths") {
            if (!v || std::string(v) != "random") {
                std::fprintf(stderr, "dragon-verify: error: --paths must be 'random' (got '%s')\n", v ? v : "");
                return 2;
            }
            aopt.paths = v;
            paths_given = true;
            ++i;
        } else if (a == "--out") {
            if (!v) { std::fprintf(stderr, "dragon-verify: error: --out needs a folder\n"); return 2; }
            aopt.out_dir = v;
            ++i;
        }
        else if (a == "--progress") progress_flag = 1;
        else if (a == "--workbook") workbook = true;
        else if (a == "--jsonl") jsonl = true;
        else if (a == "--time" || a == "--tolerance") {
            double d;
            if (!parse_num(v, -1e5, 1e5, d) || dv::xlsx::as_decimal(v).empty() || (a == "--tolerance" && !(d > 0))) {
                std::fprintf(stderr, "dragon-verify: error: %s needs a plain decimal number%s (got '%s')\n", a.c_str(),
                             a == "--tolerance" ? " > 0" : "", v ? v : "");
                return 2;
            }
            (a == "--time" ? wopt.time : wopt.tolerance) = dv::xlsx::as_decimal(v);
            if (a == "--tolerance") tolerance_given = true;
            ++i;
        } else if (a == "--pitch" || a == "--speed" || a == "--benches" || a == "--start-turn" || a == "--radius" ||
                   a == "--ratio") {
            // the model of --workbook, as exact decimals (checked by the loader with the claims)
            std::string d = v ? dv::xlsx::as_decimal(v) : "";
            bool whole = a == "--benches" || a == "--start-turn";
            if (d.empty() || (whole && d.find_first_not_of("0123456789") != std::string::npos)) {
                std::fprintf(stderr, "dragon-verify: error: %s needs %s (got '%s')\n", a.c_str(),
                             whole ? "a whole number" : "a plain decimal number", v ? v : "");
                return 2;
            }
            const char *field = a == "--pitch" ? "pitch" : a == "--speed" ? "head_speed" : a == "--benches" ? "benches"
                              : a == "--start-turn" ? "start_turn" : a == "--radius" ? "radius" : "ratio";
            std::string &js = (a == "--radius" || a == "--ratio") ? wopt.path_json : wopt.model_json;
            js += (js.empty() ? "" : ",") + std::string("\"") + field + "\":" + d;
            if (a == "--benches") wopt.model.benches = std::atoi(d.c_str());
            model_opts = true;
            ++i;
        } else if (a == "--first") {
            wopt.first = true;
            model_opts = true;
        } else if (a == "--max-wrong") {
            double d;
            if (v && std::string(v) == "all") max_wrong_text = max_wrong_json = -1;
            else if (parse_num(v, 0, 1e9, d) && d == std::floor(d)) max_wrong_text = max_wrong_json = (long)d;
            else {
                std::fprintf(stderr, "dragon-verify: error: --max-wrong needs a whole number >= 0 or 'all' (got '%s')\n", v ? v : "");
                return 2;
            }
            model_opts = true;
            ++i;
        } else if (a == "--report") {
            if (!v) { std::fprintf(stderr, "dragon-verify: error: --report needs a folder\n"); return 2; }
            report_dir = v;
            ++i;
        }
        else if (a == "--no-progress") progress_flag = 0;
        else if (a == "--no-reuse") no_reuse = true;
        else if (a == "--arb-only") dv::fast::enabled = false;
        else if (a == "--tighten") tighten = true;
        else if (a == "--certificates") {
            if (!v) { std::fprintf(stderr, "dragon-verify: error: --certificates needs a folder\n"); return 2; }
            cert_dir = v;
            ++i;
            if (out_folder("--certificates", cert_dir)) return 2;
        } else if (a == "--budget") {
            aopt_budget_default = false;
            if (!parse_num(v, 0.01, 1e6, opt.budget_seconds)) {
                std::fprintf(stderr, "dragon-verify: error: --budget needs seconds from 0.01 to 1e6 (got '%s')\n", v ? v : "");
                return 2;
            }
            ++i;
        } else if (a == "--max-prec") {
            double p;
            if (!parse_num(v, 64, 65536, p)) {
                std::fprintf(stderr, "dragon-verify: error: --max-prec needs bits from 64 to 65536 (got '%s')\n", v ? v : "");
                return 2;
            }
            opt.max_prec = (long)p;
            ++i;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "dragon-verify: error: unknown option '%s'\n", a.c_str());
            usage(stderr);
            return 2;
        } else files.push_back(a);
    }
    if (atlas_merge) {
        if (atlas || aro.resume || audit || workbook) {
            std::fprintf(stderr, "dragon-verify: error: --atlas-merge DIR RESULTS... takes no other mode\n");
            return 2;
        }
        return dv::atlas::merge(merge_dir, files);
    }
    if (atlas || aro.resume || aro.emit || !aspec.vary.empty() || !aspec.set.empty() || !aspec.base_file.empty() || !aro.dir.empty()) {
        std::string why;
        if (aro.resume && atlas) {
            std::fprintf(stderr, "dragon-verify: error: --resume DIR takes the atlas from DIR/manifest.json: give no --atlas\n");
            return 2;
        }
        if (aro.resume) {
            if (!dv::atlas::read_manifest(aro.dir, aspec, why)) { std::fprintf(stderr, "dragon-verify: error: --resume: %s\n", why.c_str()); return 2; }
        } else {
            if (!atlas) { std::fprintf(stderr, "dragon-verify: error: --vary, --set, --case, -o and --emit go with --atlas KIND\n"); return 2; }
            if (aro.dir.empty()) { std::fprintf(stderr, "dragon-verify: error: --atlas needs -o DIR (where the atlas goes)\n"); return 2; }
            if (tolerance_given) aspec.tolerance = wopt.tolerance;
            if (!dv::atlas::check_spec(aspec, why)) { std::fprintf(stderr, "dragon-verify: error: %s\n", why.c_str()); return 2; }
        }
        if (!files.empty() || audit || workbook || tighten) {
            std::fprintf(stderr, "dragon-verify: error: --atlas takes no files, --audit, --workbook or --tighten\n");
            return 2;
        }
        if (model_opts || !wopt.time.empty() || !report_dir.empty()) {
            std::fprintf(stderr, "dragon-verify: error: --atlas takes the model from --set FIELD=V and --case FILE, not from "
                                 "--pitch, --speed, ... (those, --time and --report go with --workbook)\n");
            return 2;
        }
        dragon_output_cleanup_on_signals();
        aro.json = json || jsonl;
        aro.progress = progress_flag == 1 || (progress_flag < 0 && !aro.json && isatty(STDERR_FILENO));
        return dv::atlas::run(aspec, aro, opt);
    }
    if (paths_given && !audit) {
        std::fprintf(stderr, "dragon-verify: error: --paths applies to --audit only\n");
        return 2;
    }
    if (audit) {
        if (!files.empty() || workbook || tighten) {
            std::fprintf(stderr, "dragon-verify: error: --audit takes no files, --workbook or --tighten\n");
            return 2;
        }
        aopt.budget_seconds = std::min(opt.budget_seconds, aopt_budget_default ? 60.0 : opt.budget_seconds);
        aopt.json = json;
        aopt.cert_dir = cert_dir;
        aopt.progress = progress_flag == 1 || (progress_flag < 0 && !json && isatty(STDERR_FILENO));
        return dv::run_audit(aopt, stdout);
    }
    if (files.empty()) { usage(stderr); return 2; }
    wopt.max_prec = opt.max_prec;
    if (workbook) return check_workbooks(files, wopt, json, jsonl, report_dir, max_wrong_text, max_wrong_json);
    if (!report_dir.empty() || model_opts || !wopt.time.empty()) {
        std::fprintf(stderr, "dragon-verify: error: --time, --report, --first, --max-wrong and the model options go with --workbook\n");
        return 2;
    }
    dragon_output_cleanup_on_signals();
    dv::reuse_enable(!no_reuse);  // claims on the same model share what they proved (reuse.h)
    const bool show_progress = progress_flag == 1 || (progress_flag < 0 && !json && !jsonl && isatty(STDERR_FILENO));
    if (jsonl) json = false;  // one line per case instead of the array
    // The cases are decided by a few threads at once and reported in the files'
    // order. What one claim may take from an earlier one is the run's store of proven
    // ranges (reuse.h), keyed by the model: a claim that may read it waits until
    // every earlier case of its model is decided, so it sees what it would see one
    // after the other, and proves the same. The kinds that never read it (state,
    // collision_at, min_pitch) are decided without it, beside the others.
    struct Item {
        std::string file;
        dragon_case_t c{};
        bool loaded = false;
        std::string load_error;
        int prev_same = -1;  // the last earlier case this one waits for (-1: none)
        bool own = false;    // decided without the store
        bool started = false, done = false;
        dv::Progress pg;
        std::string text, record;  // what is printed (text or JSON), made by the worker
        bool ok = true;
        std::string cert_body, cert_id;
        std::string case_text;  // with --certificates: the file as read and decided
    };
    std::vector<Item> items(files.size());
    {
        std::vector<std::pair<std::string, int>> last;  // model key -> the last case with it
        for (size_t i = 0; i < files.size(); ++i) {
            Item &it = items[i];
            it.file = files[i];
            dragon_error_t e;
            // the text read once: what is decided is what a certificate records
            std::string text;
            bool have_text = false;
            struct stat sb;
            if (!cert_dir.empty() && stat(files[i].c_str(), &sb) == 0 && S_ISREG(sb.st_mode) && sb.st_size <= (16 << 20)) {
                // (anything else -- missing, a folder, too large -- the loader's own message says why)
                std::ifstream in(files[i], std::ios::binary);
                std::stringstream ss;
                if (in) ss << in.rdbuf();
                have_text = !in.bad() && !ss.fail();
                text = ss.str();
            }
            const dragon_status ls = have_text ? dragon_case_load_string(text.data(), text.size(), files[i].c_str(), &it.c, &e)
                                               : dragon_case_load_file(files[i].c_str(), &it.c, &e);
            if (have_text) it.case_text = std::move(text);
            if (ls != DRAGON_OK) {
                char buf[1024];
                it.load_error = dragon_error_format(&e, buf, sizeof buf);
                it.done = it.started = true;
                continue;
            }
            it.loaded = true;
            it.pg.label = it.c.id;
            it.pg.begin_phase(std::string(tighten ? "tightening the " : "deciding the ") + dragon_claim_kind_name(it.c.kind) +
                              " claim");
            const dragon_claim_kind k = it.c.kind;
            it.own = !it.c.atlas && (k == DRAGON_CLAIM_STATE || k == DRAGON_CLAIM_COLLISION_AT || k == DRAGON_CLAIM_MIN_PITCH);
            if (it.own || no_reuse) continue;
            const std::string key = dv::reuse_key(it.c);
            auto f = std::find_if(last.begin(), last.end(), [&](const std::pair<std::string, int> &q) { return q.first == key; });
            if (f == last.end()) last.emplace_back(key, (int)i);
            else { it.prev_same = f->second; f->second = (int)i; }
        }
    }
    auto decide_item = [&](Item &it) {
        dragon_case_t &c = it.c;
        const std::string &f = it.file;
        if (c.atlas) {
            // a point of an atlas (--emit): the row that --atlas-merge reads
            dv::Options popt = opt;
            dv::atlas::Row r = dv::atlas::decide_point(c, popt);
            it.ok = r.verdict == "CERTIFIED";  // NO_ANSWER is the solver's finding, not a proof
            if (jsonl || json) it.record = dv::atlas::row_json(r);
            else it.text = f + ": " + dv::atlas::row_text(r);  // the line --atlas prints
            return;
        }
        std::string interval;
        dv::Options copt = opt;
        copt.reuse = !it.own && cert_dir.empty();  // a certificate holds its whole proof: nothing reused
        // A certificate's boxes are re-proven by dragon-check for every pair. The time
        // shift (boxes.h) proves only the front's pairs on most boxes and lets them grow
        // wider than every pair allows: there the checker would halve pair after pair
        // (about 10x its time). So certificates take every pair.
        copt.time_shift = cert_dir.empty();
        if (show_progress) copt.progress = &it.pg;
        auto t0 = std::chrono::steady_clock::now();
        dv::Outcome o = tighten ? dv::tighten_case(c, copt, &interval) : dv::decide_case(c, copt);
        o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();  // the whole claim's wall time
        if (tighten && !interval.empty())
            o.sentence = std::string(c.kind == DRAGON_CLAIM_FIRST_COLLISION ? "certified digits: T* in "
                                     : c.kind == DRAGON_CLAIM_MAX_HEAD_SPEED ? "certified digits: the largest head speed in "
                                     : c.kind == DRAGON_CLAIM_UTURN          ? "certified digits: the S-curve's length in "
                                                                             : "certified digits: minimum pitch in ") +
                         interval + (c.kind == DRAGON_CLAIM_FIRST_COLLISION ? " s" : c.kind == DRAGON_CLAIM_MAX_HEAD_SPEED ? " m/s" : " m") +
                         "; " + o.sentence;
        if (o.witness_json.empty()) o.witness_json = "null";
        dv::Verdict want = tighten ? dv::Verdict::CERTIFIED : expected_verdict(c.expect);
        it.ok = o.verdict == want;
        if (json || jsonl) {
            char sec[32];
            std::snprintf(sec, sizeof sec, "%.3f", o.seconds);
            it.record = "{\"file\":\"" + dv::json_escape(f) + "\",\"id\":\"" +
                      dv::json_escape(c.id) + "\",\"kind\":\"" + dragon_claim_kind_name(c.kind) + "\",\"verdict\":\"" +
                      dv::verdict_name(o.verdict) + "\",\"expect\":\"" + dv::verdict_name(want) + "\",\"matches\":" +
                      (it.ok ? "true" : "false") + ",\"reason\":\"" + dv::json_escape(o.sentence) + "\",\"seconds\":" + sec +
                      (o.bracket_lo.empty() ? "" : ",\"bracket\":[\"" + o.bracket_lo + "\",\"" + o.bracket_hi + "\"]") +
                      (o.reused_from.empty() ? "" : ",\"reused_from\":\"" + dv::json_escape(o.reused_from) + "\"") +
                      ",\"witness\":" + o.witness_json + "}";
        } else {
            char tail[160];
            std::snprintf(tail, sizeof tail, " (%.2f s)%s\n", o.seconds,
                          it.ok ? "" : (std::string("  [expected ") + dv::verdict_name(want) + "]").c_str());
            char head[16];
            std::snprintf(head, sizeof head, "%-10s ", dv::verdict_name(o.verdict));
            it.text = head + f + "  " + c.id + ": " + o.sentence + tail;
        }
        if (!cert_dir.empty() && (o.verdict == dv::Verdict::CERTIFIED || o.verdict == dv::Verdict::REFUTED) && it.case_text.empty())
            it.text += "  (no certificate: the case file could not be read again whole)\n";
        if (!cert_dir.empty() && (o.verdict == dv::Verdict::CERTIFIED || o.verdict == dv::Verdict::REFUTED) && !it.case_text.empty()) {
            // a proof to re-check: an UNDECIDED verdict has none (its reason is in the report)
            it.cert_id = dv::certificate_name(c.id);  // no folder part, no hidden or parent name
            it.cert_body = dv::certificate_json(c, f, it.case_text, o);
        }
    };
    std::mutex mu;
    std::condition_variable cv;
    auto worker = [&] {
        for (;;) {
            Item *it = nullptr;
            {
                std::unique_lock<std::mutex> g(mu);
                for (;;) {
                    bool left = false;
                    for (Item &q : items) {
                        if (q.started) continue;
                        left = true;
                        if (q.prev_same < 0 || items[(size_t)q.prev_same].done) { it = &q; break; }
                    }
                    if (it || !left) break;
                    cv.wait(g);
                }
                if (!it) break;
                it->pg.start_clock();
                it->started = true;
            }
            cv.notify_all();  // the live line waits for the first claim to start
            decide_item(*it);
            {
                std::lock_guard<std::mutex> g(mu);
                it->done = true;
            }
            cv.notify_all();
        }
        flint_cleanup();
    };
    bool bad = false, mismatch = false;
    std::string report = "[";
    int n_json = 0;
    {
        // the live line: the claims being decided, side by side
        std::function<std::string(int)> live;
        if (show_progress)
            live = [&](int width) {
                std::vector<dv::Progress *> run;
                {
                    std::lock_guard<std::mutex> g(mu);
                    for (Item &q : items)
                        if (q.started && !q.done && q.loaded && !q.c.atlas) run.push_back(&q.pg);
                }
                std::string l;
                const int n = (int)run.size();
                for (int k = 0; k < n; ++k) {
                    const int w = (width - 3 * (n - 1)) / n;
                    l += (k ? " | " : "") + run[(size_t)k]->line(std::max(w, 8));
                }
                return l;
            };
        const int n_workers = std::max(1, std::min(jobs_given ? aro.threads : 2, (int)std::max(1u, std::thread::hardware_concurrency())));
        std::vector<std::thread> pool;
        for (int t = 0; t < std::min(n_workers, (int)items.size()); ++t) pool.emplace_back(worker);
        if (show_progress) {  // the line's first drawing names a claim and its phase
            std::unique_lock<std::mutex> g(mu);
            cv.wait(g, [&] {
                return std::all_of(items.begin(), items.end(), [](const Item &q) { return q.started; }) ||
                       std::any_of(items.begin(), items.end(), [](const Item &q) { return q.started && !q.done && q.loaded && !q.c.atlas; });
            });
        }
        dv::ProgressLine line(live, stderr);
        for (Item &it : items) {
            {
                std::unique_lock<std::mutex> g(mu);
                cv.wait(g, [&] { return it.done; });
            }
            if (!it.load_error.empty()) {
                line.print(stderr, it.load_error + "\n");
                bad = true;
                continue;
            }
            if (!it.ok) mismatch = true;
            if (jsonl) line.print(stdout, it.record + "\n");
            else if (json) report += std::string(n_json++ ? "," : "") + "\n" + it.record;
            else line.print(stdout, it.text);
            if (!it.cert_body.empty()) {
                std::string path = cert_dir + "/" + it.cert_id;
                char why[512];
                if (dragon_output_write_all(path.c_str(), it.cert_body.data(), it.cert_body.size(), why, sizeof why) != DRAGON_OK) {
                    line.print(stderr, std::string("dragon-verify: error: ") + why + "\n");
                    bad = true;
                }
            }
            dragon_case_free(&it.c);
        }
        for (std::thread &t : pool) t.join();
    }
    if (json) std::printf("%s\n]\n", report.c_str());
    return bad ? 2 : mismatch ? 1 : 0;
}
