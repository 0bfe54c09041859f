#include "py_tables.hpp"

#include "output_tables.hpp"

namespace py = pybind11;

namespace ewhflex::python {
namespace {

const char* format_name(CellFormat f) {
    switch (f) {
        case CellFormat::label:
            return "label";
        case CellFormat::integer:
            return "integer";
        case CellFormat::fixed:
            return "fixed";
        case CellFormat::optional:
            return "optional";
    }
    return "";
}

// {table name without .csv: [{name, unit (None without), format, key}, ...]} in the order
// of the registry and of each table's columns.
py::dict output_columns() {
    py::dict tables;
    for (const OutputTable& t : output_tables()) {
        if (t.columns.empty()) continue;
        py::list columns;
        for (const ColumnInfo& c : t.columns) {
            py::dict d;
            d["name"] = std::string(c.name);
            d["unit"] = c.unit.empty() ? py::object(py::none()) : py::str(std::string(c.unit));
            d["format"] = format_name(c.format);
            d["key"] = c.key;
            columns.append(d);
        }
        std::string name(t.name);
        tables[py::str(name.substr(0, name.rfind('.')))] = columns;
    }
    return tables;
}

}  // namespace

void bind_tables(py::module_& m) {
    m.def("output_columns", &output_columns,
          "Every output table's columns as the engine declares them: name, unit, format, key.");
}

}  // namespace ewhflex::python
