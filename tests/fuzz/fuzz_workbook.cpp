// fuzz_workbook.cpp - libFuzzer target for the .xlsx reader (verify/workbook.h).
// Any input must read or fail with a message; never crash, leak or read out of
// bounds. Build and run: bash tests/fuzz/run.sh [SECONDS] (both targets).
#include <cstdint>
#include <cstdlib>
#include <string>
#include "workbook.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    dv::xlsx::Book b;
    std::string err;
    if (dv::xlsx::read_book_memory(data, size, "fuzz.xlsx", b, err)) {
        if (b.sheets.empty()) abort();  // a read book has a sheet
        for (auto &s : b.sheets)
            for (auto &c : s.cells)
                if (c.second.text.empty() || c.first.first < 1 || c.first.second < 1) abort();
    } else if (err.empty()) {
        abort();  // every failure says what is wrong
    }
    return 0;
}
