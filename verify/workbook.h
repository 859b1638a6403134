// workbook.h - reading .xlsx workbooks (libzip for the container, libxml2 for the
// XML; no hand-written parser of either) into sheets of cells, each with its text
// exactly as stored, and recognising the contest's result layouts.
//
// Contract: a cell's text is what the file holds (a number's <v> text, a shared or
// inline string's characters), never a value re-printed from a double, so the
// verifier can read it as the exact decimal written. read_book fails (false, with
// the file, the part or sheet, and what is wrong) on anything that is not a
// readable workbook: not a zip, a missing part, malformed XML, a part with a DTD
// (which OPC forbids; their entities are not expanded), a cell reference that cannot
// be parsed. Layout problems (missing labels, wrong shape) are the caller's to
// report, with sheet and cell. Every part is read by SAX (libxml2), one reader.
#ifndef DRAGON_VERIFY_WORKBOOK_H
#define DRAGON_VERIFY_WORKBOOK_H
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace dv {
namespace xlsx {

struct Cell {
    /// What the cell holds: a number (<v> of t="n" or no t), a text (a shared or
    /// inline string, t="str": numbers stored as text are texts), a boolean (t="b"),
    /// an error value (t="e"), a date (a number whose style's format is a date or
    /// time format, or t="d"), or a formula with no cached value (<f> and no <v>).
    enum Kind { NUMBER, TEXT, BOOLEAN, ERROR, DATE, FORMULA } kind = TEXT;
    std::string text;     ///< as stored (trimmed of surrounding white space); "" for FORMULA
    std::string formula;  ///< FORMULA: the formula's text
};

struct Sheet {
    std::string name;
    /// ((row, column), cell), both from 1, sorted by row then column, each place once
    std::vector<std::pair<std::pair<int, int>, Cell>> cells;
    int rows = 0, cols = 0;              ///< the largest row and column holding a cell
    const Cell *at(int r, int c) const;  ///< nullptr when absent (a binary search)
};

struct Book {
    std::string file;
    std::vector<Sheet> sheets;
};

bool read_book(const std::string &path, Book &out, std::string &err);
/// The same from bytes in memory (the fuzzer's entry); name is used in messages.
bool read_book_memory(const void *data, size_t size, const std::string &name, Book &out, std::string &err);

/// "B2" for (2, 2); "KP449" for (449, 302).
std::string cell_ref(int row, int col);

/// A label folded for comparison: white space removed, full-width brackets,
/// letters and digits made ASCII ("龙尾（后） (m/s)" -> "龙尾(后)(m/s)").
std::string fold(const std::string &s);

/// Whether a number format code shows a date or a time (y, m, d, h, s, AM/PM
/// outside quotes, brackets and escapes; [h], [m], [s] elapsed times), and the
/// built-in format ids that are dates in any locale (14-22, 27-36, 45-47, 50-58).
bool is_date_format(const std::string &code);
bool is_date_format_id(int id);

/// A text that is a plain decimal number (JSON's grammar, after trimming), as the
/// text to prove with; "" when it is not one.
std::string as_decimal(const std::string &s);

}  // namespace xlsx
}  // namespace dv
#endif
