// The [data] table: the data files, resolved against the scenario file's folder.
#pragma once

#include <filesystem>

namespace ewhflex {

struct DataTable {
    std::filesystem::path classes_csv;
    std::filesystem::path areas_csv;
    std::filesystem::path ambient_csv;
    std::filesystem::path cold_water_csv;
    std::filesystem::path hot_water_share_csv;
};

}  // namespace ewhflex
