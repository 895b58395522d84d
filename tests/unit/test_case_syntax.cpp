// The case-file language (docs/model.md section 1.3) from the inside: what the lexer returns
// for accepted lines (positions, types, texts, values), the deck the converter writes, and
// that toml++'s second opinion does catch a lexer that reads a value otherwise.
#define BOOST_TEST_MODULE case_syntax
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "microimpact/io/case_deck.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/case_syntax.hpp"

using namespace microimpact;

BOOST_AUTO_TEST_CASE(entries_carry_positions_types_and_texts) {
    const std::vector<CaseEntry> entries =
        lex_case("# a comment\n\n  radius = 0.6e-6 # m\r\nn_points=+12\nadhesion_law = \"tomas\"", "x.toml");
    BOOST_REQUIRE_EQUAL(entries.size(), 3u);
    BOOST_TEST(entries[0].key == "radius");
    BOOST_TEST(entries[0].line == 3u);
    BOOST_TEST(entries[0].key_column == 3u);
    BOOST_TEST(entries[0].value_column == 12u);
    BOOST_TEST((entries[0].value.type == ValueType::real));
    BOOST_TEST(entries[0].value.text == "0.6e-6");
    BOOST_TEST(entries[0].value.real == 0.6e-6);
    BOOST_TEST((entries[1].value.type == ValueType::integer));
    BOOST_TEST(entries[1].value.text == "+12");
    BOOST_TEST(entries[1].value.integer == 12);
    BOOST_TEST((entries[2].value.type == ValueType::string));
    BOOST_TEST(entries[2].value.text == "tomas");
}

// The Fortran reads the text -0 into a real as -0.0; the reader does the same.
BOOST_AUTO_TEST_CASE(an_integer_is_also_read_as_a_double_from_its_text) {
    const CaseValue v = lex_case("mass = -0", "x.toml").at(0).value;
    BOOST_TEST((v.type == ValueType::integer));
    BOOST_TEST(v.integer == 0);
    BOOST_TEST(std::signbit(v.real));
    BOOST_TEST(lex_case("max_steps = 9007199254740993", "x.toml").at(0).value.real == 9007199254740992.0);
}

BOOST_AUTO_TEST_CASE(special_values_keep_their_sign) {
    BOOST_TEST(std::signbit(lex_case("damping = -nan", "x.toml").at(0).value.real));
    BOOST_TEST(lex_case("damping = +inf", "x.toml").at(0).value.real == HUGE_VAL);
}

BOOST_AUTO_TEST_CASE(the_deck_holds_the_value_texts_as_written) {
    const std::string deck =
        case_to_deck("# p_f = 500 MPa\r\nyield_strength = 5E+08\nadhesion_law = \"plastic-core\" # law\n"
                     "v0 = -inf\nn_points = 12\n",
                     "c.toml");
    BOOST_TEST(deck ==
               "! generated from c.toml by microimpact deck; do not edit\n&case\n  yield_strength = 5E+08\n"
               "  adhesion_law = \"plastic-core\"\n  v0 = -inf\n  n_points = 12\n/\n");
    BOOST_TEST(case_to_deck("", "e.toml") == "! generated from e.toml by microimpact deck; do not edit\n&case\n/\n");
}

BOOST_AUTO_TEST_CASE(the_deck_refuses_what_the_reader_refuses_with_the_same_message) {
    for (const char* text : {"n_points = 0x10", "radius = 1\nradius = 2", "radius = \"1\"", "Radius = 1"}) {
        std::string reader, converter;
        try {
            (void)parse_case(text, "x.toml");
        } catch (const InputError& e) {
            reader = e.what();
        }
        try {
            (void)case_to_deck(text, "x.toml");
        } catch (const InputError& e) {
            converter = e.what();
        }
        BOOST_TEST(!reader.empty());
        BOOST_TEST(reader == converter);
    }
}

BOOST_AUTO_TEST_CASE(value_rules_are_case_value_errors) {
    BOOST_CHECK_THROW((void)parse_case("radius = -1", "x.toml"), CaseValueError);
    BOOST_CHECK_THROW((void)parse_case("adhesion_law = \"johnson\"", "x.toml"), CaseValueError);
    BOOST_CHECK_NO_THROW((void)case_to_deck("radius = -1", "x.toml"));
}

// A lexer that read a value otherwise than toml++ would be an internal error, not a verdict.
BOOST_AUTO_TEST_CASE(toml_disagreeing_with_the_lexer_is_an_internal_error) {
    const std::string text = "radius = 0.6e-6\nn_points = 12\n";
    std::vector<CaseEntry> entries = lex_case(text, "x.toml");
    BOOST_CHECK_NO_THROW(confirm_with_toml(text, entries, "x.toml"));
    entries[0].value.real = 0.7e-6;
    BOOST_CHECK_THROW(confirm_with_toml(text, entries, "x.toml"), std::logic_error);
    entries = lex_case(text, "x.toml");
    entries[1].value.type = ValueType::real;
    BOOST_CHECK_THROW(confirm_with_toml(text, entries, "x.toml"), std::logic_error);
    entries.pop_back();
    BOOST_CHECK_THROW(confirm_with_toml(text, entries, "x.toml"), std::logic_error);
    BOOST_CHECK_THROW(confirm_with_toml("radius = 007", lex_case("radius = 7", "x.toml"), "x.toml"),
                      std::logic_error);
}
