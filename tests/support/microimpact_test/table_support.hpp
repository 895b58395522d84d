// Reading back the CSV tables in the unit tests of the column tables (io columns.hpp).
#pragma once

#include <charconv>
#include <sstream>
#include <string>
#include <vector>

#include <boost/test/unit_test.hpp>

#include "microimpact/io/columns.hpp"

namespace microimpact::test {

// The comma-separated fields of one line (a trailing comma: an empty last field).
inline std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(f);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

// The lines of a table that are not comments, each split into its fields.
inline std::vector<std::vector<std::string>> table_lines(const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!line.starts_with("#")) out.push_back(fields(line));
    return out;
}

// A real field as the double it reads back to.
inline double real_of(const std::string& field) {
    double x = 0.0;
    std::from_chars(field.data(), field.data() + field.size(), x);
    return x;
}

// The documented header is the column list's, and every column says what it means.
template <typename Row>
void check_header(const Columns<Row>& columns, const std::vector<std::string>& header) {
    for (const Column<Row>& c : columns) BOOST_TEST(!c.meaning.empty(), c.name);
    std::string joined;
    for (const std::string& h : header) joined += (joined.empty() ? "" : ",") + h;
    BOOST_TEST(csv_header(columns) == joined + "\n");
}

}  // namespace microimpact::test
