#include "input_error.hpp"

#include <fmt/format.h>

namespace ewhflex {
namespace {

// Length of the valid UTF-8 sequence at s[i], or 0 (RFC 3629: no overlongs, no surrogates).
std::size_t utf8_length(std::string_view s, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
    const unsigned char c = b(0);
    std::size_t n = c < 0x80           ? 1
                    : (c >> 5) == 0x6  ? 2
                    : (c >> 4) == 0xE  ? 3
                    : (c >> 3) == 0x1E ? 4
                                       : 0;
    if (n == 0 || i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k)
        if ((b(k) & 0xC0) != 0x80) return 0;
    if (n == 2 && c < 0xC2) return 0;
    if (n == 3 && ((c == 0xE0 && b(1) < 0xA0) || (c == 0xED && b(1) >= 0xA0))) return 0;
    if (n == 4 && ((c == 0xF0 && b(1) < 0x90) || c > 0xF4 || (c == 0xF4 && b(1) >= 0x90))) return 0;
    return n;
}

std::string escape(std::string_view text, std::size_t limit, bool escape_quotes) {
    std::string out;
    std::size_t i = 0;
    while (i < text.size() && out.size() < limit) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        const std::size_t n = utf8_length(text, i);
        if (n == 0 || c < 0x20 || c == 0x7F || (escape_quotes && (c == '\'' || c == '\\'))) {
            out += fmt::format("\\x{:02X}", c);
            ++i;
        } else {
            out.append(text.substr(i, n));
            i += n;
        }
    }
    if (i < text.size()) out += fmt::format("... ({} bytes in all)", text.size());
    return out;
}

}  // namespace

std::string InputError::format(const std::string& file, int line, int column,
                               const std::string& message) {
    std::string where = printable(file);
    if (line > 0) where += fmt::format(":{}", line);
    if (line > 0 && column > 0) where += fmt::format(":{}", column);
    if (!file.empty()) where += ": ";
    return where + message;
}

std::string quote_value(std::string_view value) {
    std::string out(1, '\'');
    out += escape(value, MAX_QUOTED_BYTES, true);
    out += '\'';
    return out;
}

std::string printable(std::string_view text) {
    return escape(text, std::string_view::npos, false);
}

std::size_t utf8_valid_prefix(std::string_view text) {
    std::size_t i = 0;
    while (i < text.size()) {
        const std::size_t n = utf8_length(text, i);
        if (n == 0) return i;
        i += n;
    }
    return i;
}

}  // namespace ewhflex
