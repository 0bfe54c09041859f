#include "toml_nesting.hpp"

#include <fmt/format.h>

#include <vector>

#include "input_error.hpp"

namespace ewhflex {
namespace {

class NestingScanner {
  public:
    NestingScanner(std::string_view text, const std::string& file) : text_(text), file_(file) {}

    void run() {
        while (i_ < text_.size()) {
            const char c = text_[i_];
            if (c == '"' || c == '\'') {
                skip_string();
                continue;
            }
            if (c == '#') {
                while (i_ < text_.size() && text_[i_] != '\n') advance();
                continue;
            }
            if (c == '\n') {
                if (stack_.empty()) start_line();
            } else if (c == '[' && stack_.empty() && at_line_start_) {
                header();
                continue;
            } else if (c == '.' && in_key_) {
                ++key_parts_;
                check();
            } else if (c == '=' && in_key_) {
                in_key_ = false;
                pending_ = key_parts_;
                key_parts_ = 1;
            } else if ((c == '[' || c == '{') && !in_key_) {
                stack_.push_back({c, pending_});
                nested_keys_ += pending_;
                pending_ = 0;
                in_key_ = c == '{';
                key_parts_ = 1;
                check();
            } else if ((c == ']' || c == '}') && !stack_.empty()) {
                nested_keys_ -= stack_.back().key_parts;
                stack_.pop_back();
                in_key_ = false;
            } else if (c == ',' && !stack_.empty() && stack_.back().kind == '{') {
                in_key_ = true;
                key_parts_ = 1;
            }
            if (c != ' ' && c != '\t' && c != '\r' && c != '\n') at_line_start_ = false;
            advance();
        }
    }

  private:
    struct Level {
        char kind;
        int key_parts;  // parts of the dotted key whose value opened this level
    };

    void start_line() {
        in_key_ = true;
        key_parts_ = 1;
        pending_ = 0;
        at_line_start_ = true;
    }

    int depth() const {
        return header_parts_ + nested_keys_ + int(stack_.size()) + (in_key_ ? key_parts_ : 0);
    }

    void check() const {
        if (depth() > MAX_TOML_NESTING)
            throw InputError(file_, line_, column_,
                             fmt::format("keys, tables and arrays nest deeper than {} levels; "
                                         "expected a scenario or sweep file (at most a few levels)",
                                         MAX_TOML_NESTING));
    }

    // [a.b.c] or [[a.b.c]]: its parts are the depth of the keys that follow.
    void header() {
        header_parts_ = 0;
        key_parts_ = 1;
        in_key_ = true;
        while (i_ < text_.size() && text_[i_] == '[') advance();
        while (i_ < text_.size() && text_[i_] != ']' && text_[i_] != '\n') {
            if (text_[i_] == '"' || text_[i_] == '\'') {
                skip_string();
                continue;
            }
            if (text_[i_] == '.') {
                ++key_parts_;
                check();
            }
            advance();
        }
        header_parts_ = key_parts_;
        key_parts_ = 1;
        at_line_start_ = false;
    }

    void skip_string() {
        const char quote = text_[i_];
        const bool multi = text_.substr(i_, 3) == std::string(3, quote);
        const std::size_t open = multi ? 3 : 1;
        for (std::size_t k = 0; k < open; ++k) advance();
        while (i_ < text_.size()) {
            if (quote == '"' && text_[i_] == '\\') {
                advance();
                if (i_ < text_.size()) advance();
                continue;
            }
            if (!multi && text_[i_] == '\n') return;  // unterminated: toml++ reports it
            if (text_[i_] == quote && (!multi || text_.substr(i_, 3) == std::string(3, quote))) {
                for (std::size_t k = 0; k < open; ++k) advance();
                return;
            }
            advance();
        }
    }

    void advance() {
        if (text_[i_] == '\n') {
            ++line_;
            column_ = 1;
        } else {
            ++column_;
        }
        ++i_;
    }

    std::string_view text_;
    const std::string& file_;
    std::size_t i_ = 0;
    int line_ = 1, column_ = 1;
    std::vector<Level> stack_;
    int header_parts_ = 0, nested_keys_ = 0, key_parts_ = 1, pending_ = 0;
    bool in_key_ = true, at_line_start_ = true;
};

}  // namespace

void check_toml_nesting(std::string_view text, const std::string& file) {
    NestingScanner(text, file).run();
}

}  // namespace ewhflex
