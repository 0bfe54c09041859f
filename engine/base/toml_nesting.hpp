// A bound on the nesting of a TOML document, checked on the raw bytes before toml++ parses
// them: toml++ recurses once per level of a dotted key (a.a.a...), so a deep enough key
// overflows the stack (SIGSEGV) instead of failing. A scenario or sweep needs 4 levels.
#pragma once

#include <string>
#include <string_view>

namespace ewhflex {

inline constexpr int MAX_TOML_NESTING = 32;

// Throws InputError(file, line, column) at the first point where table headers, dotted keys,
// arrays and inline tables together nest deeper than MAX_TOML_NESTING. Strings and comments
// are skipped; the document is otherwise not checked (that is toml++'s job).
void check_toml_nesting(std::string_view text, const std::string& file);

}  // namespace ewhflex
