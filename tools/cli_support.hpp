// The command line's values and errors in the engine's message form
// (`OPTION: what: expected ...`, docs/robustness.md): numbers are parsed here rather than by
// CLI11's validators, and CLI11's own parse errors are reworded.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace ewhflex {

// `text` of `option` as a whole number in [lo, hi]; nothing if the option was not given.
// Throws InputError("--option", ...) naming the value and the range.
std::optional<long long> whole_option(const std::string& option, const std::string& text,
                                      long long lo, long long hi);

// One line: where (the option, or "command line") and what was expected.
std::string cli_error_message(const CLI::ParseError& e);

// The message for a first argument that names no command of `app` ("ewhflex runn"), with the
// closest command; nothing when argv[1] is a command or an option. Checked before parsing,
// since CLI11 would take the word for a stray argument and report only "no command given".
std::optional<std::string> unknown_command(const CLI::App& app, int argc, char** argv);

// The message for an argument `--name=` with nothing after the '=' (CLI11 would take the next
// argument for its value), or nothing.
std::optional<std::string> empty_equals_value(int argc, char** argv);

// Throws InputError naming the first option of `command` (and of the subcommand that ran)
// given an empty value (`--heaters ''`): an empty value is never the same as no option.
void refuse_empty_values(const CLI::App& command);

}  // namespace ewhflex
