// libFuzzer harness (a): CsvTable::read on a file holding the fuzzed bytes, then every typed
// accessor on every cell. InputError is the expected outcome for bad bytes; anything else
// (another exception, a sanitizer report, a broken invariant) is a finding.
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "csv_table.hpp"
#include "fuzz_common.hpp"
#include "input_error.hpp"

using ewhflex::CsvRow;
using ewhflex::CsvTable;
using ewhflex::InputError;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const fuzz::fs::path file = fuzz::scratch_dir() / "table.csv";
    fuzz::write_file(file, data, size);
    const std::vector<std::string> files{file.string()};
    try {
        const CsvTable t = CsvTable::read(file);
        if (t.header().empty()) fuzz::fail("a table without a header");
        if (t.rows().empty()) fuzz::fail("a table without rows");
        int previous_line = 0;
        for (const CsvRow& row : t.rows()) {
            if (row.cells.size() != t.header().size()) fuzz::fail("row and header sizes differ");
            if (row.line <= previous_line) fuzz::fail("row lines not increasing");
            previous_line = row.line;
        }

        static constexpr std::array<std::string_view, 2> two{"hour", "share_percent"};
        static constexpr std::array<std::string_view, 2> prefix{"area", "installed_mw"};
        try {
            t.expect_header(two);
        } catch (const InputError& e) {
            fuzz::check_message(e, files);
        }
        try {
            const auto rest = t.header_after(prefix);
            if (rest.size() + prefix.size() != t.header().size()) fuzz::fail("header_after size");
        } catch (const InputError& e) {
            fuzz::check_message(e, files);
        }

        for (const CsvRow& row : t.rows()) {
            for (std::size_t c = 0; c < row.cells.size(); ++c) {
                try {
                    if (t.text(row, c).empty()) fuzz::fail("text() returned an empty cell");
                } catch (const InputError& e) {
                    fuzz::check_message(e, files);
                }
                try {
                    if (!std::isfinite(t.number(row, c))) fuzz::fail("number() not finite");
                } catch (const InputError& e) {
                    fuzz::check_message(e, files);
                }
                try {
                    const double v = t.number_in(row, c, -60.0, 60.0);
                    if (!(v >= -60.0 && v <= 60.0)) fuzz::fail("number_in() out of range");
                } catch (const InputError& e) {
                    fuzz::check_message(e, files);
                }
                try {
                    const int v = t.integer_in(row, c, 0, 23);
                    if (v < 0 || v > 23) fuzz::fail("integer_in() out of range");
                } catch (const InputError& e) {
                    fuzz::check_message(e, files);
                }
            }
        }
    } catch (const InputError& e) {
        fuzz::check_message(e, files);
    }
    return 0;
}
