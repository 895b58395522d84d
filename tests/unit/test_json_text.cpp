// JSON text of the reports: strings escaped so that any path parses back to its bytes, and
// numbers that JSON cannot hold written as null.
#define BOOST_TEST_MODULE json_text
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>

#include "microimpact/io/tables.hpp"

using microimpact::json_number;
using microimpact::json_string;

BOOST_AUTO_TEST_CASE(plain_text_is_quoted) { BOOST_TEST(json_string("cases/cor_pf500_d035.toml") == "\"cases/cor_pf500_d035.toml\""); }

BOOST_AUTO_TEST_CASE(quotes_and_backslashes_are_escaped) {
    BOOST_TEST(json_string("a\"b") == "\"a\\\"b\"");
    BOOST_TEST(json_string("C:\\cases\\x.toml") == "\"C:\\\\cases\\\\x.toml\"");
}

BOOST_AUTO_TEST_CASE(control_characters_are_escaped) {
    BOOST_TEST(json_string("a\nb\tc") == "\"a\\u000ab\\u0009c\"");
    BOOST_TEST(json_string(std::string_view("\x01", 1)) == "\"\\u0001\"");
}

BOOST_AUTO_TEST_CASE(non_ascii_bytes_pass_through) { BOOST_TEST(json_string("\xc2\xb5m") == "\"\xc2\xb5m\""); }

BOOST_AUTO_TEST_CASE(non_finite_numbers_are_null) {
    BOOST_TEST(json_number(std::nullopt) == "null");
    BOOST_TEST(json_number(std::numeric_limits<double>::quiet_NaN()) == "null");
    BOOST_TEST(json_number(-std::numeric_limits<double>::infinity()) == "null");
    BOOST_TEST(json_number(0.1) == "0.1");
}
