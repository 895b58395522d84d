// The COR data reader (io/cor_data.hpp, docs/formats.md "COR data"): data as they come, every
// column name of the alias table in any case, units in brackets or parentheses, comma, tab and
// blank separators, and what it refuses rather than misreads (a contradicting unit, two columns
// of one quantity, a row not separated as its header); COR values above 1 taken with a note,
// repeated velocities as repeated measurements.
#define BOOST_TEST_MODULE cor_data
#include <boost/test/unit_test.hpp>

#include <string>
#include <vector>

#include "microimpact/io/case_file.hpp"
#include "microimpact/io/cor_data.hpp"

using namespace microimpact;

namespace {

CorData read(const std::string& text) { return parse_cor_data(text, "d.csv").data; }

std::string refusal(const std::string& text) {
    try {
        parse_cor_data(text, "d.csv");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(read)";
}

std::string upper(std::string s) {
    for (char& c : s)
        if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_alias_in_any_case) {
    for (const std::string v : {"v0", "v_0", "v", "v_i", "v_in", "velocity"})
        for (const std::string& name : {v, upper(v)}) {
            const CorData d = read(name + ",cor\n0.5,0.25\n2,0.5\n");
            BOOST_TEST(d.v0 == (std::vector<double>{0.5, 2.0}), name);
        }
    for (const std::string e : {"cor", "e", "e_n", "restitution"})
        for (const std::string& name : {e, upper(e)}) {
            const CorData d = read("v0," + name + "\n0.5,0.25\n2,0.5\n");
            BOOST_TEST(d.cor == (std::vector<double>{0.25, 0.5}), name);
        }
    for (const std::string s : {"sigma", "err", "error", "sd"})
        for (const std::string& name : {s, upper(s)}) {
            const CorData d = read("v0,cor," + name + "\n0.5,0.25,0.01\n2,0.5,0.02\n");
            BOOST_TEST(d.sigma == (std::vector<double>{0.01, 0.02}), name);
        }
    // A column of another name is ignored, as the sweep table's outcome and h_U[m].
    BOOST_TEST(read("run,V,E,h_U[m]\n7,0.5,0.25,1e-9\n8,2,0.5,2e-9\n").v0 == (std::vector<double>{0.5, 2.0}));
}

BOOST_AUTO_TEST_CASE(units_in_brackets_or_parentheses) {
    for (const std::string header : {"v0 [m/s],cor [-],sigma [-]", "v0[m/s],cor[-],sigma[-]",
                                     "V0 (m/s),COR (1),err ()", "v (m s^-1),e,sd [1]"}) {
        const CorData d = read(header + "\n0.5,0.25,0.01\n2,0.5,0.02\n");
        BOOST_TEST(d.v0 == (std::vector<double>{0.5, 2.0}), header);
        BOOST_TEST(d.cor == (std::vector<double>{0.25, 0.5}), header);
        BOOST_TEST(d.sigma == (std::vector<double>{0.01, 0.02}), header);
    }
}

BOOST_AUTO_TEST_CASE(contradicting_units_are_refused) {
    BOOST_TEST(refusal("v0 [mm/s],cor\n500,0.25\n") ==
               "d.csv:1: v0: \"v0 [mm/s]\": unit mm/s, but v0 is read in m/s (convert the column)");
    BOOST_TEST(refusal("v0,cor [%]\n0.5,25\n") ==
               "d.csv:1: cor: \"cor [%]\": unit %, but cor is read as a fraction ([-], [1] or no unit) (convert "
               "the column)");
    BOOST_TEST(refusal("v0,cor,sigma (m/s)\n0.5,0.25,0.1\n").starts_with("d.csv:1: sigma: \"sigma (m/s)\": unit m/s, "));
}

BOOST_AUTO_TEST_CASE(two_columns_of_one_quantity_are_refused) {
    BOOST_TEST(refusal("v,v0 [m/s],cor\n0.5,0.5,0.25\n") ==
               "d.csv:1: v0: two columns: \"v\" (column 1) and \"v0 [m/s]\" (column 2)");
    BOOST_TEST(refusal("v0\te\tCOR\n0.5\t0.25\t0.25\n") ==
               "d.csv:1: cor: two columns: \"e\" (column 2) and \"COR\" (column 3)");
    BOOST_TEST(refusal("v0,e,err,sigma\n0.5,0.25,0.1,0.1\n").starts_with("d.csv:1: sigma: two columns: \"err\""));
}

BOOST_AUTO_TEST_CASE(missing_column_names_the_aliases) {
    BOOST_TEST(refusal("speed,cor\n0.5,0.25\n") ==
               "d.csv:1: v0: missing column (the header needs one of v0, v_0, v, v_i, v_in, velocity, in any case, "
               "with an optional unit; found \"speed,cor\")");
}

BOOST_AUTO_TEST_CASE(comma_tab_and_blank_separators) {
    const std::vector<double> v0{0.5, 2.0}, cor{0.25, 0.5};
    for (const std::string text :
         {"v0, cor\n0.5, 0.25\n2 ,0.5\n",                   // comma, blanks around the fields
          "v\te\n0.5\t0.25\n2\t0.5\n",                       // tab
          "v0 [m/s]\tcor [-]\n 0.5 \t0.25\n2\t 0.5\n",       // tab, names with blanks
          "v0   e\n0.5 0.25\n  2\t\t0.5  \n",                 // runs of blanks (spaces and tabs)
          "v0 [m/s]  cor (-)\n0.5 0.25\n2 0.5\n",            // blanks, a unit after a blank
          "v0 (m s^-1) cor\n0.5 0.25\n2 0.5\n",              // blanks, a unit with a blank in it
          "# comment\r\n\r\nv0,cor\r\n# more\r\n0.5,0.25\r\n\r\n2,0.5\r\n",  // comments, CRLF
          "\xEF\xBB\xBF\"V0 [m/s]\",\"COR\"\r\n0.5,0.25\r\n2,0.5\r\n"}) {     // a spreadsheet's UTF-8 export
        const CorData d = read(text);
        BOOST_TEST(d.v0 == v0, text);
        BOOST_TEST(d.cor == cor, text);
    }
}

BOOST_AUTO_TEST_CASE(rows_separated_otherwise_than_the_header_are_refused) {
    BOOST_TEST(refusal("v0,cor\n0.5,0.25\n2\t0.5\n") ==
               "d.csv:3: the row is not comma-separated as the header (line 1) is: \"2\t0.5\"");
    BOOST_TEST(refusal("v0,cor\n0.5 0.25\n") ==
               "d.csv:2: the row is not comma-separated as the header (line 1) is: \"0.5 0.25\"");
    BOOST_TEST(refusal("v0\tcor\n0,5\t0,25\n") ==
               "d.csv:2: the row is not tab-separated as the header (line 1) is: \"0,5\t0,25\"");
    BOOST_TEST(refusal("v0\tcor\n0.5 0.25\n") ==
               "d.csv:2: the row is not tab-separated as the header (line 1) is: \"0.5 0.25\"");
    BOOST_TEST(refusal("# c\nv0 cor\n0.5,0.25\n") ==
               "d.csv:3: the row is not blank-separated as the header (line 2) is: \"0.5,0.25\"");
}

BOOST_AUTO_TEST_CASE(cor_above_one_is_data_with_a_note) {
    const CorDataFile f = parse_cor_data("v,e\n0.1,0.2\n0.3,1.08\n0.5,0.9\n1,1.02\n2,0.7\n", "d.csv");
    BOOST_TEST(f.data.cor == (std::vector<double>{0.2, 1.08, 0.9, 1.02, 0.7}));
    BOOST_TEST(f.notes == (std::vector<std::string>{
                              "2 COR values above 1 (measurement scatter), the largest 1.08 at v0 = 0.3 m/s"}));
    BOOST_TEST(parse_cor_data("v,e\n0.1,0.2\n2,1.5\n", "d.csv").notes ==
               (std::vector<std::string>{"1 COR value above 1 (measurement scatter), the largest 1.5 at v0 = 2 m/s"}));
    BOOST_TEST(parse_cor_data("v,e\n0.1,0.2\n2,1\n", "d.csv").notes.empty());  // 1 is no scatter
    // The rules stay: above 2 no COR at all.
    BOOST_TEST(refusal("v,e\n0.1,0.2\n2,2.5\n").starts_with("d.csv:3: cor: must be <= 2 (got 2.5)"));
}

BOOST_AUTO_TEST_CASE(repeated_velocities_are_repeated_measurements) {
    const CorData d = read("v0,cor\n0.5,0.25\n0.5,0.3\n2,0.5\n0.5,0.2\n");
    BOOST_TEST(d.v0 == (std::vector<double>{0.5, 0.5, 2.0, 0.5}));
    BOOST_TEST(d.cor == (std::vector<double>{0.25, 0.3, 0.5, 0.2}));
}

BOOST_AUTO_TEST_CASE(data_velocities_read_the_v0_column_only) {
    BOOST_TEST(starts_with_header("# c\n\n  V [m/s]\tx\n"));
    BOOST_TEST(!starts_with_header("# c\n0.5\n1\n"));
    BOOST_TEST(!starts_with_header("+2\n"));
    const DataVelocities d = parse_data_velocities("# c\nnote,v_i [m/s],e\nx,2,abc\ny,0.5,\n", "d.csv");
    BOOST_TEST(d.v0 == (std::vector<double>{2.0, 0.5}));
    BOOST_TEST(d.lines == (std::vector<std::size_t>{3, 4}));
    try {
        parse_data_velocities("cor\n0.5\n", "d.csv");
        BOOST_FAIL("read without a v0 column");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).starts_with("d.csv:1: v0: missing column"));
    }
}
