#include "csv_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "file_access.hpp"
#include "input_error.hpp"
#include "sha256.hpp"

namespace ewhflex {
namespace {

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t");
    return s.substr(first, last - first + 1);
}

std::vector<std::string> split_cells(std::string_view line) {
    std::vector<std::string> cells;
    std::size_t begin = 0;
    while (true) {
        const auto comma = line.find(',', begin);
        cells.emplace_back(trim(line.substr(begin, comma - begin)));
        if (comma == std::string_view::npos) break;
        begin = comma + 1;
    }
    return cells;
}

std::string join(std::span<const std::string_view> names) {
    std::string s;
    for (auto n : names) s += (s.empty() ? "" : ",") + std::string(n);
    return s;
}

std::string join(std::span<const std::string> names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
    return s;
}

// A carriage return not followed by a line feed: a file with CR-only (classic Mac OS) line
// ends reads as one long line, so name it rather than report a header without rows.
void refuse_bare_carriage_returns(const std::string& text, const std::string& path) {
    for (std::size_t cr = text.find('\r'); cr != std::string::npos; cr = text.find('\r', cr + 1)) {
        if (cr + 1 < text.size() && text[cr + 1] == '\n') continue;
        if (cr + 1 == text.size()) continue;  // a final CR after the last row is harmless
        const auto line = std::count(text.begin(), text.begin() + std::ptrdiff_t(cr), '\n') + 1;
        const bool no_lf = text.find('\n') == std::string::npos;
        throw InputError(path, int(line), 0,
                         no_lf ? "has CR-only line ends (carriage returns without line feeds, as "
                                 "classic Mac OS wrote them); expected LF or CRLF line ends"
                               : "has a carriage return without a line feed (CR-only line end); "
                                 "expected LF or CRLF line ends");
    }
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& path) {
    CsvTable t;
    t.path_ = path.string();
    if (auto problem = regular_file_problem(path))
        t.fail_file(*problem + (problem->starts_with("is a folder") ? " (a CSV file)" : ""));
    return parse(read_file(path), path);
}

CsvTable CsvTable::parse(std::string text, const std::filesystem::path& path) {
    CsvTable t;
    t.path_ = path.string();
    t.sha256_ = sha256_hex(text);  // of the bytes parsed, not of a second read
    if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
    if (text.find('\0') != std::string::npos)
        t.fail_file("contains NUL bytes: not a text CSV file (saved as UTF-16? expected UTF-8)");
    if (const std::size_t valid = utf8_valid_prefix(text); valid < text.size()) {
        const std::size_t line_start = text.rfind('\n', valid);
        const std::size_t column = valid - (line_start == std::string::npos ? 0 : line_start + 1);
        throw InputError(
            t.path_, int(std::count(text.begin(), text.begin() + std::ptrdiff_t(valid), '\n')) + 1,
            int(column) + 1,
            fmt::format("byte 0x{:02X} is not UTF-8 text; expected a UTF-8 CSV file",
                        static_cast<unsigned char>(text[valid])));
    }

    refuse_bare_carriage_returns(text, t.path_);
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    int blank_line = 0;
    while (std::getline(lines, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (trim(line).empty()) {
            if (blank_line == 0) blank_line = number;
            continue;
        }
        if (t.header_.empty() && line.front() == '#') continue;
        if (blank_line != 0)
            throw InputError(t.path_, blank_line, 0,
                             "blank line inside the table; expected one row per line");
        if (t.header_.empty()) {
            t.header_line_ = number;
            t.header_ = split_cells(line);
            continue;
        }
        CsvRow row{number, split_cells(line)};
        if (row.cells.size() != t.header_.size())
            throw InputError(t.path_, number, 0,
                             "row has " + std::to_string(row.cells.size()) + " cells, expected " +
                                 std::to_string(t.header_.size()) + " as in the header " +
                                 quote_value(join(t.header_)));
        t.rows_.push_back(std::move(row));
    }
    if (t.header_.empty()) t.fail_file("is empty; expected a header line and data rows");
    if (t.rows_.empty())
        throw InputError(t.path_, t.header_line_, 0, "has a header but no data rows");
    return t;
}

void CsvTable::expect_header(std::span<const std::string_view> expected) const {
    bool same = header_.size() == expected.size();
    for (std::size_t i = 0; same && i < expected.size(); ++i) same = header_[i] == expected[i];
    if (!same)
        throw InputError(
            path_, header_line_, 0,
            "header " + quote_value(join(header_)) + ", expected " + quote_value(join(expected)));
}

std::vector<std::string> CsvTable::header_after(std::span<const std::string_view> prefix) const {
    bool same = header_.size() > prefix.size();
    for (std::size_t i = 0; same && i < prefix.size(); ++i) same = header_[i] == prefix[i];
    if (!same)
        throw InputError(path_, header_line_, 0,
                         "header " + quote_value(join(header_)) + ", expected " +
                             quote_value(join(prefix)) + " followed by one or more column names");
    return {header_.begin() + std::ptrdiff_t(prefix.size()), header_.end()};
}

const std::string& CsvTable::text(const CsvRow& row, std::size_t column) const {
    if (row.cells[column].empty()) fail(row, column, "empty cell, expected a value");
    return row.cells[column];
}

double CsvTable::number(const CsvRow& row, std::size_t column) const {
    const std::string& cell = text(row, column);
    double value = 0.0;
    const char* end = cell.data() + cell.size();
    const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
    if (ec == std::errc::result_out_of_range && ptr == end)
        fail(row, column,
             "value " + quote_value(cell) +
                 " is out of range of a double (magnitude 1e-308 to 1.8e308, or 0); expected a "
                 "finite number");
    if (ec != std::errc{} || ptr != end)
        fail(row, column, "value " + quote_value(cell) + " is not a number");
    if (!std::isfinite(value))
        fail(row, column, "value " + quote_value(cell) + " is not a finite number");
    return value;
}

double CsvTable::number_in(const CsvRow& row, std::size_t column, double lo, double hi) const {
    const double value = number(row, column);
    if (value < lo || value > hi)
        fail(row, column,
             fmt::format("value {} is out of range, expected {} to {}",
                         quote_value(row.cells[column]), lo, hi));
    return value;
}

int CsvTable::integer_in(const CsvRow& row, std::size_t column, int lo, int hi) const {
    const std::string& cell = text(row, column);
    int value = 0;
    const char* end = cell.data() + cell.size();
    const auto [ptr, ec] = std::from_chars(cell.data(), end, value);
    if (ec == std::errc::result_out_of_range && ptr == end)
        fail(row, column,
             "value " + quote_value(cell) + " is out of range, expected " + std::to_string(lo) +
                 " to " + std::to_string(hi));
    if (ec != std::errc{} || ptr != end)
        fail(row, column, "value " + quote_value(cell) + " is not a whole number");
    if (value < lo || value > hi)
        fail(row, column,
             "value " + quote_value(cell) + " is out of range, expected " + std::to_string(lo) +
                 " to " + std::to_string(hi));
    return value;
}

void CsvTable::fail(const CsvRow& row, std::size_t column, const std::string& msg) const {
    throw InputError(path_, row.line, int(column) + 1,
                     "column " + quote_value(header_[column]) + ": " + msg);
}

void CsvTable::fail_header(const std::string& msg) const {
    throw InputError(path_, header_line_, 0, msg);
}

void CsvTable::fail_file(const std::string& msg) const {
    throw InputError(path_, 0, 0, msg);
}

}  // namespace ewhflex
