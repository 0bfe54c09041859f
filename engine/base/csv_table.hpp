// A small, strict CSV reader for the engine's input tables: '#' comment lines before the
// header, one header line, comma-separated cells without quoting. A UTF-8 byte-order mark and
// Windows line endings are accepted; everything else that is off is an InputError that names
// the file, line, column and value.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ewhflex {

struct CsvRow {
    int line = 0;  // 1-based line in the file
    std::vector<std::string> cells;
};

class CsvTable {
  public:
    static CsvTable read(const std::filesystem::path& path);
    // The table in `text`, already read from `path` (named in messages): a file read back
    // after its manifest check (output_dir.hpp, read_committed_file).
    static CsvTable parse(std::string text, const std::filesystem::path& path);

    // Throws unless the header is exactly `expected` (names and order).
    void expect_header(std::span<const std::string_view> expected) const;
    // Throws unless the header starts with `prefix`; returns the names after it.
    std::vector<std::string> header_after(std::span<const std::string_view> prefix) const;

    const std::vector<std::string>& header() const { return header_; }
    const std::vector<CsvRow>& rows() const { return rows_; }
    const std::string& path() const { return path_; }
    int header_line() const { return header_line_; }
    const std::string& sha256() const { return sha256_; }  // of the file's bytes as read

    // Cell accessors: each names the column and what was expected when the cell is bad.
    double number(const CsvRow& row, std::size_t column) const;
    double number_in(const CsvRow& row, std::size_t column, double lo, double hi) const;
    int integer_in(const CsvRow& row, std::size_t column, int lo, int hi) const;
    const std::string& text(const CsvRow& row, std::size_t column) const;

    [[noreturn]] void fail(const CsvRow& row, std::size_t column, const std::string& msg) const;
    [[noreturn]] void fail_file(const std::string& msg) const;
    [[noreturn]] void fail_header(const std::string& msg) const;

  private:
    std::string path_;
    std::string sha256_;
    int header_line_ = 0;
    std::vector<std::string> header_;
    std::vector<CsvRow> rows_;
};

}  // namespace ewhflex
