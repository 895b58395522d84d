// The lines of the case-file language (docs/model.md section 1.3): blank lines, comment lines
// and `key = value` lines with bare keys, each key at most once. The values are lexed in
// case_value_syntax.cpp.
#include "microimpact/io/case_syntax.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "case_value_syntax.hpp"

namespace microimpact {

using case_syntax::Place;
using case_syntax::refuse;

namespace {

bool is_blank(char ch) { return ch == ' ' || ch == '\t'; }

// TOML's bare-key characters.
bool is_bare_key_char(char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
           ch == '-';
}

std::size_t skip_blanks(std::string_view s, std::size_t i) {
    while (i < s.size() && is_blank(s[i])) ++i;
    return i;
}

// The length of the well-formed UTF-8 sequence at s[i] (RFC 3629: no overlong forms, no
// surrogates, nothing beyond U+10FFFF), or 0 if there is none.
std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0u; };
    const unsigned first = byte(0);
    std::size_t n = 0;
    unsigned low = 0x80, high = 0xbf;  // the range of the second byte
    if (first < 0x80) return 1;
    if (first >= 0xc2 && first <= 0xdf) {
        n = 2;
    } else if (first >= 0xe0 && first <= 0xef) {
        n = 3;
        low = first == 0xe0 ? 0xa0 : low;
        high = first == 0xed ? 0x9f : high;
    } else if (first >= 0xf0 && first <= 0xf4) {
        n = 4;
        low = first == 0xf0 ? 0x90 : low;
        high = first == 0xf4 ? 0x8f : high;
    } else {
        return 0;
    }
    for (std::size_t k = 1; k < n; ++k) {
        const unsigned b = byte(k);
        if (b < (k == 1 ? low : 0x80u) || b > (k == 1 ? high : 0xbfu)) return 0;
    }
    return n;
}

// Tabs are the only control characters a line may hold. Non-ASCII text only on comment lines,
// and there as UTF-8 (as TOML requires): besides, toml++ 3.3 reaches __builtin_unreachable on
// some non-ASCII characters where it expects whitespace, a value or string content (found by
// fuzz/fuzz_case_reader, e.g. on `n_points=\u035b`), and it sees only accepted text. The lines
// of an array after its first are ASCII throughout, comments included.
void check_characters(std::string_view line, bool comment_line, bool in_array, const Place& at) {
    for (std::size_t i = 0; i < line.size();) {
        const auto byte = static_cast<unsigned char>(line[i]);
        if ((byte < 0x20 && byte != '\t') || byte == 0x7f)
            refuse(at, i, fmt::format("control character \\x{:02x} (a case file holds printable text, blanks and tabs)",
                                      byte));
        if (byte < 0x80) {
            ++i;
            continue;
        }
        if (!comment_line)
            refuse(at, i,
                   in_array ? "non-ASCII character (case files are ASCII, and inside an array its comments too)"
                            : "non-ASCII character (case files are ASCII; only comment lines, starting with #, may "
                              "hold other text)");
        const std::size_t n = utf8_sequence_length(line, i);
        if (n == 0) refuse(at, i, "invalid UTF-8 in a comment");
        i += n;
    }
}

// The end of the bare key that starts at line[start].
std::size_t lex_key(std::string_view line, std::size_t start, const Place& at) {
    const char first = line[start];
    if (first == '[') refuse(at, start, "table headers are not allowed (a case file holds `key = value` lines only)");
    if (first == '"' || first == '\'') refuse(at, start, "quoted keys are not allowed: write the key bare (radius = ...)");
    std::size_t end = start;
    while (end < line.size() && is_bare_key_char(line[end])) ++end;
    if (end == start) refuse(at, start, "expected a key (a name such as radius), a comment (#) or a blank line");
    return end;
}

// The lines of a case file, one after the other: numbered from 1, a CR before the LF dropped
// (CRLF, as TOML allows), each checked for its characters as it is handed out. Text given
// outside a file (`numbered` false: a --set) has no line numbers: its places are line 0.
class Lines {
public:
    Lines(std::string_view text, const std::string& source, bool numbered)
        : text_(text), source_(source), numbered_(numbered) {}
    // The next line, or nothing at the end of the text. `in_array`: a line inside an array,
    // ASCII throughout (its comments too).
    std::optional<std::string_view> next(bool in_array) {
        if (start_ > text_.size()) return std::nullopt;
        const std::size_t end = std::min(text_.find('\n', start_), text_.size());
        std::string_view line = text_.substr(start_, end - start_);
        start_ = end + 1;
        ++number_;
        if (end < text_.size() && line.ends_with('\r')) line.remove_suffix(1);
        const std::size_t first = skip_blanks(line, 0);
        check_characters(line, !in_array && first < line.size() && line[first] == '#', in_array, at());
        return line;
    }
    std::size_t number() const { return numbered_ ? number_ : 0; }
    Place at() const { return Place{source_, number(), 1, {}}; }
    const std::string& source() const { return source_; }

private:
    std::string_view text_;
    const std::string& source_;
    bool numbered_;
    std::size_t start_ = 0, number_ = 0;
};

// Whether a line inside an array starts a `key =` entry: the array was not closed.
bool looks_like_entry(std::string_view line, std::size_t i) {
    const std::size_t start = i;
    while (i < line.size() && is_bare_key_char(line[i])) ++i;
    return i > start && skip_blanks(line, i) < line.size() && line[skip_blanks(line, i)] == '=';
}

// The array whose `[` is line[i]; on return `line` and `i` are the line of its `]` and the byte
// after it. Numbers separated by commas, a trailing comma allowed; blanks, line ends and
// comments between them.
CaseValue lex_array(std::string_view& line, std::size_t& i, Lines& lines, std::string_view key) {
    const Place open{lines.source(), lines.number(), i + 1, key};
    CaseValue array{ValueType::array, "["};
    constexpr std::string_view unterminated = "unterminated array (the closing ] is missing)";
    bool after_number = false, new_line = false;
    for (i = skip_blanks(line, i + 1);; i = skip_blanks(line, i)) {
        if (i == line.size() || line[i] == '#') {
            const std::optional<std::string_view> next = lines.next(true);
            if (!next) refuse(open, 0, unterminated);
            line = *next;
            i = 0;
            new_line = true;
            continue;
        }
        const Place at{lines.source(), lines.number(), 1, key};
        // A `key =` line: the array was never closed.
        if (std::exchange(new_line, false) && looks_like_entry(line, i)) refuse(open, 0, unterminated);
        if (line[i] == ']') break;
        if (after_number && line[i] == ',') {
            after_number = false;
            ++i;
            continue;
        }
        if (after_number) refuse(at, i, "expected `,` or `]` after a number in an array");
        auto [item, length] = case_syntax::lex_array_number(line.substr(i), Place{at.source, at.line, i + 1, key});
        array.text += (array.items.empty() ? "" : ", ") + item.text;
        array.items.push_back(std::move(item));
        i += length;
        after_number = true;
    }
    if (array.items.empty()) refuse(open, 0, "empty arrays are not allowed (a list holds at least 2 velocities)");
    ++i;
    array.text += "]";
    return array;
}

// The `key = value` entry whose first non-blank byte is line[start].
CaseEntry lex_entry(std::string_view line, std::size_t start, Lines& lines) {
    const Place line_at = lines.at();
    const std::size_t key_end = lex_key(line, start, line_at);
    CaseEntry e;
    e.key = std::string(line.substr(start, key_end - start));
    e.line = line_at.line;
    e.key_column = start + 1;
    const Place at{line_at.source, line_at.line, 1, e.key};
    std::size_t i = skip_blanks(line, key_end);
    if (i < line.size() && line[i] == '.') refuse(at, i, "dotted keys are not allowed (a case file is flat)");
    if (i == line.size() || line[i] != '=') refuse(at, i, "expected `=` after the key");
    i = skip_blanks(line, i + 1);
    if (i == line.size() || line[i] == '#') refuse(at, i, "missing value after `=`");
    e.value_column = i + 1;
    if (line[i] == '[') {
        e.value = lex_array(line, i, lines, e.key);
    } else {
        auto [value, length] = case_syntax::lex_value(line.substr(i), Place{at.source, at.line, i + 1, e.key});
        e.value = std::move(value);
        i += length;
    }
    const Place end_at{at.source, lines.number(), 1, e.key};
    i = skip_blanks(line, i);
    if (i < line.size() && line[i] != '#')
        refuse(end_at, i, line[i] == '!' ? "unexpected text after the value (comments start with #)"
                                         : "unexpected text after the value");
    return e;
}

void refuse_duplicate(const std::vector<CaseEntry>& entries, const CaseEntry& e, const std::string& source) {
    const auto first = std::find_if(entries.begin(), entries.end(), [&](const CaseEntry& f) { return f.key == e.key; });
    if (first != entries.end())
        refuse(Place{source, e.line, e.key_column, e.key}, 0,
               fmt::format("duplicate key, first set at line {}", first->line));
}

// The entries of `text`, each key once; `numbered`: places with line and column (a file).
std::vector<CaseEntry> lex_entries(std::string_view text, const std::string& source, bool numbered) {
    std::vector<CaseEntry> entries;
    Lines lines(text, source, numbered);
    while (const std::optional<std::string_view> line = lines.next(false)) {
        const std::size_t first = skip_blanks(*line, 0);
        if (first == line->size() || (*line)[first] == '#') continue;
        CaseEntry e = lex_entry(*line, first, lines);
        refuse_duplicate(entries, e, source);
        entries.push_back(std::move(e));
    }
    return entries;
}

}  // namespace

std::vector<CaseEntry> lex_case(std::string_view text, const std::string& source) {
    return lex_entries(text, source, true);
}

CaseEntry lex_setting(std::string_view text, const std::string& source) {
    std::vector<CaseEntry> entries = lex_entries(text, source, false);
    if (entries.size() != 1)
        throw InputError(fmt::format("{}: expected one KEY=VALUE (a key of the case file, = and its value)", source));
    return std::move(entries.front());
}

}  // namespace microimpact
