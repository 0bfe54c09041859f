// What an output table's column is, without the accessor that writes it
// (table_columns.hpp): the part that the registry (output_tables.hpp), the README and the
// Python package see, kept apart so that a change to the writers rebuilds only the writers.
#pragma once

#include <string_view>

namespace ewhflex {

enum class CellFormat {
    label,     // a name: an RFC 4180 cell, read back as a string
    integer,   // a whole number, as it is
    fixed,     // a real number with `decimals` decimals (nan as "nan")
    optional,  // a real number in its shortest form, or an empty cell where it is NaN (missing)
};

// What a column is, without its accessor: what the registry, the README and Python see.
struct ColumnInfo {
    std::string_view name;
    std::string_view unit;  // empty for a key, a name or a plain number ("1" is a fraction)
    CellFormat format;
    int decimals = 0;  // for CellFormat::fixed
    bool key = false;  // a column a row is about: a dimension of the table
};

}  // namespace ewhflex
