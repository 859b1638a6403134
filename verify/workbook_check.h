// workbook_check.h - a contest submission checked cell by cell: result1.xlsx
// (every handle at 0..300 s), result4.xlsx (the U-turn at -100..100 s) and
// result2.xlsx (one instant, given by --time).
//
// Contract: every cell that the layout calls for is read as the exact decimal
// written and decided on its own as a `state` claim value at the layout's own
// instant: CERTIFIED (proven within the tolerance), REFUTED (proven farther, with
// the proven enclosure and a lower bound of the distance), MISSING (absent,
// empty, or not a number -- a text without a number, a boolean, an error value, a
// date, a formula with no cached value: never taken as zero or as 1) or UNDECIDED
// (on the tolerance's boundary at the highest precision). A column belongs to an
// instant of the layout only when its label's decimal equals it exactly (decimal
// to rational, never through a double); a labelled column that matches no instant
// is reported as a note, never absorbed. The layout is recognised from the sheets
// and labels (folded: spaces, full-width forms); a workbook that is not one of the
// three layouts is bad input, with the sheet and cell that did not fit, and so is
// an ambiguous one (two columns for one instant, two rows for one handle, two
// sheets whose names fold alike, two header cells for one quantity) -- with both
// places named -- unless `first` is set (then the first wins and a note says so).
//
// Verdict of a workbook: REFUTED when a cell is proven wrong; else INCOMPLETE
// when a cell is missing; else UNDECIDED when a cell is undecided; else CERTIFIED.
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
    bool first = false;              ///< --first: an ambiguous place takes its first match (noted) instead of bad input
};

struct CellResult {
    std::string sheet, ref, row_label, col_label, claimed, proven, why;
    enum R { CERTIFIED, REFUTED, MISSING, UNDECIDED } result = MISSING;
    double distance = 0;  ///< REFUTED: proven lower bound of |true - claimed|
    int row = 0, col = 0;
    int row_index = 0;    ///< the layout's row (0, 1, ... in the sheet's order of handles and quantities)
    int time_index = 0;   ///< the layout's instant (0, 1, ... in time order)
    int grid_row = 0, grid_col = 0;  ///< where the report's grid draws it
};

struct SheetSummary {
    std::string name;
    long cells = 0;  ///< called for by the layout
    long read = 0, certified = 0, refuted = 0, missing = 0, undecided = 0;
    /// The missing cells in words, as ranges: "1..100 s missing for every row",
    /// "rows 第5节龙身x (m)..第7节龙身y (m) missing at every instant", "3 other cells: D7, E9, F2".
    std::vector<std::string> missing_ranges;
    /// The report's grid: its row and column labels, and the sheet's row and
    /// column numbers of each (0 where the layout's row or column is absent).
    std::vector<std::string> grid_rows, grid_cols;
    std::vector<int> grid_rownum, grid_colnum;
};

struct WorkbookReport {
    std::string file, layout;  ///< layout: "result1", "result2", "result4"
    bool bad_input = false;    ///< could not be read, recognised, or is ambiguous: error says where
    std::string error;
    std::vector<SheetSummary> sheets;
    std::vector<CellResult> cells;     ///< every cell the layout calls for (in sheet, row, column order)
    std::vector<std::string> notes;    ///< columns that match no instant; ambiguities resolved by --first
    std::vector<std::string> instants; ///< the layout's instants (exact decimal texts), in time order
    double seconds = 0;
    long total(CellResult::R r) const;
    long read() const { return (long)cells.size() - total(CellResult::MISSING); }
    const char *verdict() const;  ///< "CERTIFIED", "REFUTED", "INCOMPLETE", "UNDECIDED"
};

WorkbookReport check_workbook(const std::string &path, const WorkbookOptions &opt);

/// The text report: per workbook and sheet, the missing ranges, the notes, and the
/// cells that are not certified (at most `max_wrong`, refuted first; -1: all).
std::string workbook_text(const WorkbookReport &r, long max_wrong = 20);
/// One JSON object (a line of --jsonl): the same counts as the text, the missing
/// ranges, the notes, and at most `max_wrong` cells that are not certified (-1: all).
std::string workbook_json(const WorkbookReport &r, long max_wrong = 1000);
/// --report DIR: DIR/<name>.html and DIR/<name>-wrong.csv (every cell that is not
/// certified); false with why. The page opens with the summary, a legend and a
/// link to each wrong cell; the grid of every cell is drawn on demand on a canvas
/// with the header row and the row labels frozen. Its size grows with the number
/// of wrong cells, not of cells (a few hundred kB for a whole workbook).
bool workbook_report_files(const WorkbookReport &r, const std::string &dir, std::string &why);

}  // namespace dv
#endif
