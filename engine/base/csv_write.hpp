// Writing CSV cells (RFC 4180): a cell holding a comma, a double quote, CR or LF is written
// in double quotes with its quotes doubled; every other cell as it is.
#pragma once

#include <string>
#include <string_view>

namespace ewhflex {

inline std::string csv_cell(std::string_view text) {
    if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

}  // namespace ewhflex
