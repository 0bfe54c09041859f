#include "file_text.hpp"

#include <fstream>
#include <sstream>

#include "input_error.hpp"

namespace ewhflex {

std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string(), 0, 0, "cannot be opened for reading");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

}  // namespace ewhflex
