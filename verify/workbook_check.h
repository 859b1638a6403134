// workbook_check.h - a contest submission checked cell by cell: result1.xlsx
// (every handle at 0..300 s), result4.xlsx (the U-turn at -100..100 s) and
// result2.xlsx (one instant, given by --time).
//
// Contract: every cell that the layout calls for is read as the exact decimal
// written and decided on its own as a `state` claim value: CERTIFIED (proven within
// the tolerance), REFUTED (proven farther, with the proven enclosure and a lower
// bound of the distance), MISSING (absent, empty, or not a number: never taken as
// zero) or UNDECIDED (on the tolerance's boundary at the highest precision). The
// layout is recognised from the sheets and labels (folded: spaces, full-width
// brackets); a workbook that is not one of the three layouts is bad input, with
// the sheet and cell that did not fit.
#ifndef DRAGON_VERIFY_WORKBOOK_CHECK_H
#define DRAGON_VERIFY_WORKBOOK_CHECK_H
#include <string>
#include <vector>
#include "claims.h"

namespace dv {

struct WorkbookOptions {
    std::string tolerance = "1e-6";  ///< exact decimal
    std::string time;                ///< result2's instant (exact decimal; required for that layout)
    dragon_model_t model;            ///< the troupe (defaults: the contest's); benches used for the labels
    std::string model_json;          ///< model fields as written (e.g. "\"pitch\":0.5"): exact decimals, "" for defaults
    std::string path_json;           ///< the U-turn's fields (e.g. "\"radius\":4.5,\"ratio\":3"), "" for defaults
    long max_prec = 1024;
};

struct CellResult {
    std::string sheet, ref, row_label, col_label, claimed, proven, why;
    enum R { CERTIFIED, REFUTED, MISSING, UNDECIDED } result = MISSING;
    double distance = 0;  ///< REFUTED: proven lower bound of |true - claimed|
    int row = 0, col = 0;
};

struct SheetSummary {
    std::string name;
    long read = 0, certified = 0, refuted = 0, missing = 0, undecided = 0;
};

struct WorkbookReport {
    std::string file, layout;  ///< layout: "result1", "result2", "result4"
    bool bad_input = false;    ///< could not be read or recognised: error says where
    std::string error;
    std::vector<SheetSummary> sheets;
    std::vector<CellResult> cells;  ///< every cell decided (in sheet, row, column order)
    double seconds = 0;
    long total(CellResult::R r) const;
};

WorkbookReport check_workbook(const std::string &path, const WorkbookOptions &opt);

/// The text report: per sheet and total, and the worst cells (at most `worst`).
std::string workbook_text(const WorkbookReport &r, int worst = 10);
/// One JSON object (a line of --jsonl): summaries and every cell that is not certified.
std::string workbook_json(const WorkbookReport &r);
/// --report DIR: DIR/<name>.html (each sheet as a table, wrong cells highlighted,
/// the proven value on hover) and DIR/<name>-wrong.csv; false with why.
bool workbook_report_files(const WorkbookReport &r, const std::string &dir, std::string &why);

}  // namespace dv
#endif
