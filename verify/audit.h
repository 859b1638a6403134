// audit.h - the floating-point robustness audit: the verifier checks the double
// solver across the model space (dragon-verify --audit).
//
// Contract. For each of N draws (a seeded generator, so a run is reproducible
// from its seed) a model and a question are drawn over the documented ranges
// (below), libdragon answers it, the answer is written as a claim at the
// precision the solver documents, and the claim is decided by decide_case like
// any case file. A REFUTED claim is a proof that the solver's answer is wrong
// beyond its documented precision: the claim is written as a case file to the
// output folder and the run exits 1. An UNDECIDED claim is listed with its
// reason. Draws the solver declines (a model it rejects, a question with no
// answer, such as a first collision in a troupe that never collides) are drawn
// again and counted as declined, never as claims.
//
// Ranges (README "The audit"): pitch 0.31-1.5 m, head speed 0.1-3 m/s, 1-400
// benches (log-uniform: most draws small, a few long), start turn 4-40, U-turn
// radius 2-8 m and ratio 0.5-4. Degenerate draws on purpose: instants at the ends
// of the solver's collision bracket and one ulp around them, t < 0, instants next
// to the domain limit (the head near the centre, link angles near pi), pitches
// next to the solver's minimum-pitch bracket. Documented precisions claimed:
// spiral states 1e-9 (m, m/s), U-turn states 1e-7, the collision bracket (asked
// to 1e-9 s) and the pitch bracket (asked to 1e-5 m) with each end moved out by
// that tolerance, the head-speed limit bracket widened by 1e-9 relative (its upper
// end is limit / an attained ratio).
#ifndef DRAGON_VERIFY_AUDIT_H
#define DRAGON_VERIFY_AUDIT_H
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace dv {

struct AuditOptions {
    long n = 100;
    std::uint64_t seed = 1;
    std::vector<std::string> kinds;  ///< empty: every kind
    std::string out_dir = "audit-refuted";
    double budget_seconds = 60;      ///< per claim
    bool json = false;               ///< every claim and verdict on stdout as JSON
    bool progress = false;           ///< a live line on stderr
    /// "" (the spiral and the U-turn, as above) or "random": every model a random
    /// troupe (1-400 benches, lengths 1.2-3.5 m and widths 0.2-0.5 m each drawn per
    /// bench, or uniform) on a random path of 1-12 pieces (lines 0.5-30 m, arcs of
    /// radius 0.3-12 m sweeping up to 3 rad either way -- tight hairpins included --,
    /// a first spiral sometimes), the head anywhere the troupe fits; kinds state
    /// (1e-9), collision_at, first_collision and max_head_speed (window [0, w]).
    std::string paths;
    std::string cert_dir;            ///< --certificates: DIR/<id>.json per CERTIFIED or REFUTED claim (no reuse then)
};

/// The kinds the audit draws, in the order of --kinds (with --paths random: those of
/// audit_path_kinds).
const std::vector<std::string> &audit_kinds();
const std::vector<std::string> &audit_path_kinds();

/// Run the audit; prints the summary line (and with json the claims) on out.
/// Returns 0 (nothing refuted), 1 (something refuted), 2 (bad options).
int run_audit(const AuditOptions &o, FILE *out);

}  // namespace dv
#endif
