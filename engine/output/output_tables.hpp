// The one list of the files a run writes: name, columns (declared beside each table's writer),
// writer, size estimate and description. Run, sweep (its combined tables), `ewhflex --help` and the
// README's output table all come from it (tests/test_output_tables.cpp compares the README with
// it). To add an output, add one entry to output_tables() in output_tables.cpp.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "column_info.hpp"
#include "inputs.hpp"
#include "model_run.hpp"
#include "result_tables.hpp"

namespace ewhflex {

struct Scenario;

// What a writer may use.
struct TableContext {
    const Scenario& scenario;
    const Inputs& inputs;
    const ModelRun& run;
    RunInfo info;
};

struct OutputTable {
    std::string_view name;  // file name in the output folder
    // The table's columns, declared with their writers (table_columns.hpp); empty for a file
    // that is not a table.
    std::span<const ColumnInfo> columns;
    std::string_view description;  // one line, Markdown, for --help and the README
    bool combined;                 // a sweep writes a long table of it with case columns
    // The data rows of a table (without the header), or the whole content of another file.
    std::string (*write)(const TableContext&);
    // Rows (or, with columns empty, bytes) that a scenario will write, for size estimates.
    std::uint64_t (*estimated_rows)(const Scenario&, const Inputs&);
    std::uint64_t bytes_per_row;  // typical, measured on the paper's case
    // Whether a run of the scenario writes this file; null: every run does.
    bool (*written_for)(const Scenario&) = nullptr;
};

const std::vector<OutputTable>& output_tables();
// The entries a run of `s` writes, in their order.
std::vector<const OutputTable*> output_tables_for(const Scenario& s);
// The entry named `name`; throws std::out_of_range if there is none.
const OutputTable& output_table(std::string_view name);

// The header line of `table` (its column names, without the line break).
std::string table_header(const OutputTable& table);
// The header line and the rows of `table` (or the file's content).
std::string table_text(const OutputTable& table, const TableContext& context);

// Bytes the tables of one run of `s` will take, estimated.
std::uint64_t estimated_output_bytes(const Scenario& s, const Inputs& in);

// The output table of the README (`| file | columns | what |` rows) and of `--help`.
std::string output_tables_markdown();
std::string output_tables_help();

}  // namespace ewhflex
