// write_file_atomically (docs/robustness.md), on both kinds of temporary file (the unnamed
// O_TMPFILE file, and the hidden named one that MICROIMPACT_NO_O_TMPFILE forces): a fill that
// throws leaves nothing and its exception passes; a complete fill replaces the target; the
// first failed write (/dev/full) comes out of the fill, so that the work filling it stops.
#define BOOST_TEST_MODULE atomic_file
#include <boost/test/unit_test.hpp>
#include <boost/test/data/test_case.hpp>
#include <boost/test/data/monomorphic.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "microimpact/io/atomic_file.hpp"

namespace bdata = boost::unit_test::data;
namespace fs = std::filesystem;
using namespace microimpact;

namespace {

void set_mode(bool named) {
    if (named)
        ::setenv("MICROIMPACT_NO_O_TMPFILE", "1", 1);
    else
        ::unsetenv("MICROIMPACT_NO_O_TMPFILE");
}

// A fresh directory for one mode, and that mode set in the environment.
fs::path fresh_dir(bool named) {
    set_mode(named);
    const fs::path dir = fs::temp_directory_path() /
                         ("microimpact_atomic_" + std::to_string(::getpid()) + (named ? "_named" : "_unnamed"));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    return names;
}

std::string contents(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

const std::vector<bool> modes = {false, true};

}  // namespace

BOOST_DATA_TEST_CASE(throwing_fill_leaves_nothing, bdata::make(modes), named) {
    const fs::path dir = fresh_dir(named);
    BOOST_CHECK_THROW(write_file_atomically(dir / "out.csv",
                                            [](std::ostream& out) {
                                                out << std::string(200000, 'x');
                                                throw std::runtime_error("interrupted");
                                            }),
                      std::runtime_error);
    BOOST_TEST(entries(dir).empty());
    fs::remove_all(dir);
}

BOOST_DATA_TEST_CASE(complete_fill_replaces_the_target, bdata::make(modes), named) {
    const fs::path dir = fresh_dir(named);
    std::ofstream(dir / "out.csv") << "old\n";
    write_file_atomically(dir / "out.csv", [](std::ostream& out) { out << "new\n" << std::string(100000, 'y'); });
    BOOST_TEST(contents(dir / "out.csv") == "new\n" + std::string(100000, 'y'));
    BOOST_TEST(entries(dir) == std::vector<std::string>{"out.csv"});
    fs::remove_all(dir);
}

BOOST_DATA_TEST_CASE(failed_write_stops_the_fill, bdata::make(modes), named) {
    set_mode(named);
    std::size_t written = 0;
    try {
        write_file_atomically("/dev/full", [&](std::ostream& out) {
            for (; written < 1000000; ++written) out << "a line of the table\n";
        });
        BOOST_FAIL("no error writing to /dev/full");
    } catch (const OutputError& e) {
        BOOST_TEST(std::string(e.what()) == "/dev/full: cannot write: No space left on device");
    }
    BOOST_TEST(written < 10000u);  // the first 64 KiB buffer that failed, not the million lines
}
