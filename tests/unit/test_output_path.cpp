// What an output path is (output_path.hpp) and directories written as one set
// (staged_directory.hpp): the identity of two names as the file system sees it, descriptors
// recognised before their magic links are followed, the exchange of a set with an old one.
#define BOOST_TEST_MODULE output_path
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/output_path.hpp"
#include "microimpact/io/staged_directory.hpp"

namespace fs = std::filesystem;
using namespace microimpact;

namespace {

// A fresh directory, the working directory while it lives.
struct Scratch {
    fs::path dir, previous = fs::current_path();
    explicit Scratch(const std::string& name)
        : dir(fs::temp_directory_path() / ("mi_output_path_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(dir);
        fs::create_directories(dir);
        fs::current_path(dir);
    }
    ~Scratch() {
        fs::current_path(previous);
        fs::remove_all(dir);
    }
};

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
std::string read(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

BOOST_AUTO_TEST_CASE(same_file_as_the_file_system_decides) {
    const Scratch s("same");
    fs::create_directory("sub");
    BOOST_TEST(same_file("a.csv", "./a.csv"));              // neither exists
    BOOST_TEST(same_file("a.csv", s.dir / "a.csv"));        // relative and absolute
    BOOST_TEST(same_file("sub/../a.csv", "a.csv"));
    BOOST_TEST(!same_file("a.csv", "b.csv"));
    fs::create_symlink("a.csv", "link.csv");                 // dangling: both would make a.csv
    BOOST_TEST(same_file("link.csv", "a.csv"));
    write("a.csv", "x");
    fs::create_hard_link("a.csv", "hard.csv");
    BOOST_TEST(same_file("hard.csv", "./a.csv"));
    BOOST_TEST(same_file("link.csv", "hard.csv"));
    BOOST_TEST(!same_file("a.csv", "b.csv"));                // one exists, the other not
    write("b.csv", "x");
    BOOST_TEST(!same_file("a.csv", "b.csv"));                // two files, the same text
}

BOOST_AUTO_TEST_CASE(descriptors_devices_and_files) {
    const Scratch s("target");
    using K = OutputTarget::Kind;
    const OutputTarget out = output_target("/dev/stdout");
    BOOST_TEST((out.kind == K::descriptor));
    BOOST_TEST(out.fd == 1);
    BOOST_TEST(output_target("/proc/self/fd/2").fd == 2);
    BOOST_TEST(output_target("/dev/fd/7").fd == 7);
    BOOST_TEST(output_target("/proc/" + std::to_string(::getpid()) + "/fd/3").fd == 3);
    fs::create_symlink("/dev/stderr", "mine");               // a link of the user's to one
    BOOST_TEST(output_target("mine").fd == 2);
    BOOST_TEST((output_target("/dev/null").kind == K::in_place));
    if (::getpid() != 1) BOOST_TEST((output_target("/proc/1/fd/1").kind == K::in_place));
    const OutputTarget file = output_target("x.csv");
    BOOST_TEST((file.kind == K::replaced));
    BOOST_TEST(file.file == fs::canonical(s.dir) / "x.csv");
    fs::create_directory("d");
    BOOST_CHECK_THROW(output_target("d"), OutputError);
    BOOST_TEST(written_in_place("/dev/stdout"));
    BOOST_TEST(!written_in_place("x.csv"));
}

BOOST_AUTO_TEST_CASE(a_staged_directory_takes_the_place_of_the_old_set) {
    const Scratch s("staged");
    fs::create_directory("out");
    write("out/a.csv", "old");
    write("out/b.png", "old figure");
    write("out/notes.txt", "mine");
    {
        StagedDirectory set("out", {"a.csv", "b.png"});
        write(set.path() / "a.csv", "new");
        BOOST_TEST(read("out/a.csv") == "old");              // nothing changes until published
        set.publish();
    }
    BOOST_TEST(read("out/a.csv") == "new");
    BOOST_TEST(!fs::exists("out/b.png"));                    // a member of the old set only
    BOOST_TEST(read("out/notes.txt") == "mine");              // not a member: kept
    BOOST_TEST(std::distance(fs::directory_iterator("."), fs::directory_iterator()) == 1);
    {
        StagedDirectory set("out", {"a.csv"});
        write(set.path() / "a.csv", "newer");
    }  // not published: the old set stays, no staging directory is left
    BOOST_TEST(read("out/a.csv") == "new");
    BOOST_TEST(std::distance(fs::directory_iterator("."), fs::directory_iterator()) == 1);
    fs::create_directory("out/mine");
    BOOST_CHECK_THROW(StagedDirectory("out", {"a.csv"}), OutputError);
    BOOST_CHECK_THROW(StagedDirectory(".", {"a.csv"}), OutputError);  // the working directory
}
