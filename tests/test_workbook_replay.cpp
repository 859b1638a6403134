// Replays the .xlsx reader's fuzzing seeds and any crashers (tests/fuzz/run.sh):
// each must read or fail with a message, never crash (this suite also runs under
// ASan+UBSan).
#define BOOST_TEST_MODULE workbook_replay
#include <boost/test/unit_test.hpp>
#include <dirent.h>
#include <fstream>
#include <sstream>
#include <string>
#include "workbook.h"

BOOST_AUTO_TEST_CASE(fuzz_corpus_and_crashers_replay)
{
    int n = 0, read = 0;
    for (const char *sub : {"/tests/fuzz/workbook_corpus", "/tests/fuzz/workbook_crashers"}) {
        std::string dir = std::string(DRAGON_SOURCE_DIR) + sub;
        DIR *d = opendir(dir.c_str());
        if (!d) continue;
        while (dirent *e = readdir(d)) {
            if (e->d_name[0] == '.') continue;
            std::ifstream f(dir + "/" + e->d_name, std::ios::binary);
            std::stringstream ss;
            ss << f.rdbuf();
            std::string bytes = ss.str();
            dv::xlsx::Book b;
            std::string err;
            bool ok = dv::xlsx::read_book_memory(bytes.data(), bytes.size(), e->d_name, b, err);
            BOOST_TEST_INFO(e->d_name << ": " << err);
            BOOST_CHECK(ok || !err.empty());
            read += ok;
            ++n;
        }
        closedir(d);
    }
    BOOST_CHECK_GE(n, 7);
    BOOST_CHECK_GE(read, 3);  // the good seeds read
}
