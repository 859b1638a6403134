// atlas.h - dragon-verify --atlas: how T*, the minimum pitch, the head-speed limit and
// the U-turn's length move with the model, each point a certified bracket.
//
// Contract:
//  - The grid is exact: FIELD=LO:HI:STEP gives the decimals LO + i STEP (i = 0, 1, ...)
//    up to HI, computed in integers, never in doubles; at most 10,000 points in all.
//  - Every point is a case file (design.md §3) with an "atlas" object and no claimed
//    value; the same text whether it is decided here (-j threads) or written by --emit
//    and decided by any runner (dragon-verify --jsonl, GNU parallel, a Slurm array).
//    A point is decided by tighten_case (claims.h): the solver's candidate, then a proof
//    of a bracket no wider than the tolerance. Its row says CERTIFIED with the bracket,
//    or REFUTED / UNDECIDED with the reason, or NO_ANSWER when the question has none at
//    that model; no point is ever dropped.
//  - A manifest (DIR/manifest.json) names the atlas by a hash of what defines it (kind,
//    grid, tolerance, base model and claim); rows carry that id, and merging or resuming
//    refuses rows of another manifest.
//  - DIR/atlas.jsonl is appended one whole line per finished point while the atlas runs
//    (an interrupted run keeps every finished point; --resume continues); at the end it
//    and atlas.csv, atlas.svg and atlas.png are written whole (output.h) in point order.
//  - Nothing here proves anything: the rows hold what tighten_case proved.
#ifndef DRAGON_VERIFY_ATLAS_H
#define DRAGON_VERIFY_ATLAS_H
#include <string>
#include <vector>
#include "claims.h"

namespace dv {
namespace atlas {

/// One --vary FIELD=LO:HI:STEP: its exact decimal values.
struct Vary {
    std::string field, lo, hi, step;
    std::vector<std::string> values;
};

/// What defines an atlas.
struct Spec {
    std::string kind;                   ///< first_collision, min_pitch, max_head_speed, uturn
    std::vector<Vary> vary;             ///< one or two fields (two make a grid, the first varying slowest)
    std::vector<std::pair<std::string, std::string>> set;  ///< --set FIELD=DECIMAL: fixed fields
    std::string tolerance = "1e-12";    ///< every bracket's largest width
    std::string base_file;              ///< --case FILE: its model (and claim fields) as the base ("" for none)
    std::string base_model;             ///< the base model object's members, verbatim JSON text ("" for none)
    std::vector<std::pair<std::string, std::string>> base_claim;  ///< the base claim's members kept, verbatim
};

/// Parse FIELD=LO:HI:STEP into v (values filled); false with a sentence naming what is wrong.
bool parse_vary(const std::string &arg, Vary &v, std::string &why);
/// Check the fields against the kind (each applies, none twice, whole numbers where
/// they must be), read --case's base, and count the points (<= 10,000).
bool check_spec(Spec &s, std::string &why);
long n_points(const Spec &s);
/// The values of point i, one per vary (the first varying slowest).
std::vector<std::string> point_values(const Spec &s, long i);
/// The manifest's JSON text and its id (16 hex digits of a hash of that text's content).
std::string manifest_json(const Spec &s);
std::string manifest_id(const Spec &s);
/// Read a manifest written by manifest_json back (for --resume and --atlas-merge).
bool read_manifest(const std::string &dir, Spec &s, std::string &why);
/// The case file of point i, and the digest of what it asks (the loader's exact texts of
/// its kind, model, path and claim; "" if it does not load).
std::string point_case(const Spec &s, long i);
std::string point_digest(const Spec &s, long i);

/// A decided point.
struct Row {
    std::string manifest, kind;
    long point = -1;
    std::vector<std::string> fields, values;
    std::string verdict;    ///< CERTIFIED, REFUTED, UNDECIDED or NO_ANSWER
    std::string lo, hi;     ///< the certified bracket (CERTIFIED; also UNDECIDED when proven but wider than the tolerance)
    int pair[2] = {-1, -1}; ///< the proven colliding pair (first_collision, min_pitch) or handle (pair[0], max_head_speed)
    double solver = 0;      ///< libdragon's double answer (NaN if none)
    double seconds = 0;
    long boxes = 0;
    std::string reason;
    std::string digest;     ///< what the point asked, as loaded (case_digest): a merged row must match its manifest's point
};
/// Decide an atlas point (a loaded case with c.atlas set).
Row decide_point(const dragon_case_t &c, const Options &opt);
/// The row's pair as the CSV writes it ("0-8"; the handle "3" for max_head_speed; "" for none),
/// and the row as one line of text (verdict, values, bracket, pair, reason when not certified).
std::string pair_text(const Row &r);
std::string row_text(const Row &r);
/// One JSONL line (no newline) for a row; and back (false with why: not a row).
std::string row_json(const Row &r);
bool parse_row(const std::string &line, Row &r, std::string &why);

struct RunOptions {
    std::string dir;        ///< -o DIR
    int threads = 1;        ///< -j N: points decided at once
    bool resume = false;    ///< --resume: DIR holds this atlas, continue it
    bool emit = false;      ///< --emit: write the point files and the manifest only
    bool progress = false;  ///< the live line on stderr
    bool json = false;      ///< rows on stdout as JSONL instead of text
};
/// --atlas: exit status 0 (every point CERTIFIED), 1 (some not: REFUTED -- the solver's candidate proven
/// wrong --, UNDECIDED, or NO_ANSWER -- the solver finds no answer, not proven), 2 (bad input).
int run(const Spec &s, const RunOptions &ro, const Options &opt);
/// --atlas-merge DIR RESULTS...: the same outputs from rows decided elsewhere.
int merge(const std::string &dir, const std::vector<std::string> &results);

/// The outputs of an atlas from its rows (any order; sorted here): atlas.csv, atlas.jsonl,
/// atlas.svg, atlas.png. False with the reason when a file cannot be written.
bool write_outputs(const std::string &dir, const Spec &s, std::vector<Row> rows, std::string &why);
/// The pictures alone (atlas_draw.cpp): the curve with its pairs and their jumps, and
/// the panel of bracket widths and solver errors on a log scale.
bool draw(const std::string &dir, const Spec &s, const std::vector<Row> &rows, std::string &why);

}  // namespace atlas
}  // namespace dv
#endif
