// The columns of an output table, declared once: name, unit, format and the accessor that
// reads the column's value from a row. The CSV header, the cells of every row, the README's
// output table (output_tables_markdown) and the Python package's units, dimensions and labels
// (ewhflex._ewhflex.output_columns) all come from such a list, so a column cannot be written
// under a name it is not read by.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "column_info.hpp"
#include "csv_write.hpp"

namespace ewhflex {

// A cell's value before it is written: what the accessor of its format returns. A name is
// held by value, so that an accessor returning a temporary string cannot leave it dangling.
using CellValue = std::variant<std::string, std::int64_t, double>;

template <class Row>
struct Column {
    ColumnInfo info;
    std::function<CellValue(const Row&)> value;
};

template <class Row>
using Columns = std::vector<Column<Row>>;

// The common shapes of a column, so that a declaration reads as name, unit, accessor. The
// accessor may return any string or number type: the value is converted to the format's.
template <class Row, class F>
Column<Row> key_label(std::string_view name, F get) {
    return {{name, "", CellFormat::label, 0, true},
            [get](const Row& r) -> CellValue { return std::string(get(r)); }};
}
template <class Row, class F>
Column<Row> label(std::string_view name, F get) {
    return {{name, "", CellFormat::label, 0, false},
            [get](const Row& r) -> CellValue { return std::string(get(r)); }};
}
template <class Row, class F>
Column<Row> key_integer(std::string_view name, std::string_view unit, F get) {
    return {{name, unit, CellFormat::integer, 0, true},
            [get](const Row& r) -> CellValue { return std::int64_t(get(r)); }};
}
template <class Row, class F>
Column<Row> integer(std::string_view name, std::string_view unit, F get) {
    return {{name, unit, CellFormat::integer, 0, false},
            [get](const Row& r) -> CellValue { return std::int64_t(get(r)); }};
}
// A real number with `decimals` decimals; fixed6, the tables' usual precision (a microwatt of
// a MW figure).
template <class Row, class F>
Column<Row> fixed(std::string_view name, std::string_view unit, int decimals, F get) {
    return {{name, unit, CellFormat::fixed, decimals, false},
            [get](const Row& r) -> CellValue { return double(get(r)); }};
}
template <class Row, class F>
Column<Row> fixed6(std::string_view name, std::string_view unit, F get) {
    return fixed<Row>(name, unit, 6, std::move(get));
}
// A key that may be missing (NaN: an empty cell), as a dispatch's rebound cap.
template <class Row, class F>
Column<Row> key_optional(std::string_view name, std::string_view unit, F get) {
    return {{name, unit, CellFormat::optional, 0, true},
            [get](const Row& r) -> CellValue { return double(get(r)); }};
}

template <class Row>
std::vector<ColumnInfo> column_infos(const Columns<Row>& columns) {
    std::vector<ColumnInfo> infos;
    for (const Column<Row>& c : columns) infos.push_back(c.info);
    return infos;
}

// The infos of the columns that `declare` returns, formed once: what a table's
// *_column_infos() returns for the registry.
template <auto declare>
const std::vector<ColumnInfo>& declared_infos() {
    static const std::vector<ColumnInfo> infos = column_infos(declare());
    return infos;
}

// Appends one cell as `info` formats it; throws std::bad_variant_access when the accessor
// returns another kind of value than its format writes (a declaration error the tests meet).
inline void append_cell(std::string& out, const ColumnInfo& info, const CellValue& value) {
    auto to = std::back_inserter(out);
    switch (info.format) {
        case CellFormat::label:
            out += csv_cell(std::get<std::string>(value));
            return;
        case CellFormat::integer:
            fmt::format_to(to, "{}", std::get<std::int64_t>(value));
            return;
        case CellFormat::fixed:
            fmt::format_to(to, "{:.{}f}", std::get<double>(value), info.decimals);
            return;
        case CellFormat::optional:
            if (!std::isnan(std::get<double>(value)))
                fmt::format_to(to, "{}", std::get<double>(value));
            return;
    }
}

// One CSV line of `row`, its cells in the order of `columns`.
template <class Row>
void append_row(std::string& out, const Columns<Row>& columns, const Row& row) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (i > 0) out += ',';
        append_cell(out, columns[i].info, columns[i].value(row));
    }
    out += '\n';
}

// The header line's names, comma-separated (without the line break).
template <class Infos>
std::string header_names(const Infos& infos) {
    std::string out;
    for (const ColumnInfo& c : infos) {
        if (!out.empty()) out += ',';
        out += c.name;
    }
    return out;
}

}  // namespace ewhflex
