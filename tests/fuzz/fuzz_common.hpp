// Shared helpers of the libFuzzer harnesses (docs/robustness.md): a private scratch folder
// per process, a copy of the data tables, and the checks every harness applies to the
// InputError it catches. Anything but an InputError escapes and crashes the harness.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "data_location.hpp"
#include "input_error.hpp"

namespace fuzz {

namespace fs = std::filesystem;

// A folder of this process, under /dev/shm when there is one (the harnesses write a file per
// input), removed at exit.
inline const fs::path& scratch_dir() {
    static const fs::path dir = [] {
        const char* base = std::getenv("EWHFLEX_FUZZ_TMP");
        fs::path root = base ? fs::path(base)
                             : (fs::is_directory("/dev/shm") ? fs::path("/dev/shm")
                                                             : fs::temp_directory_path());
        std::string tmpl = (root / "ewhflex-fuzz-XXXXXX").string();
        if (::mkdtemp(tmpl.data()) == nullptr) {
            std::perror("mkdtemp");
            std::abort();
        }
        static fs::path made = tmpl;
        std::atexit([] {
            std::error_code ec;
            fs::remove_all(made, ec);
        });
        return made;
    }();
    return dir;
}

inline void write_file(const fs::path& path, const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    out.close();
    if (!out) {
        std::fprintf(stderr, "fuzz harness: cannot write %s\n", path.c_str());
        std::abort();
    }
}

// The five tables of the default scenario, by their path under data/.
inline const std::vector<std::string>& data_files() {
    static const std::vector<std::string> files{
        "ewh_classes.csv", "areas.csv", "ambient_zone_month_hour.csv", "cold_water_monthly.csv",
        "hot_water/en12831_3_zero_01_05.csv"};
    return files;
}

// Copies the source tree's data tables into scratch_dir()/data once; returns that folder.
inline const fs::path& data_copy() {
    static const fs::path dir = [] {
        const fs::path src = ewhflex::data_dir().path;
        const fs::path dst = scratch_dir() / "data";
        for (const std::string& f : data_files()) {
            fs::create_directories((dst / f).parent_path());
            fs::copy_file(src / f, dst / f, fs::copy_options::overwrite_existing);
        }
        return dst;
    }();
    return dir;
}

// The contract's part a harness can check: the message is non-empty, printable in one
// line, and starts with the name of one of the files involved.
inline void check_message(const ewhflex::InputError& e, const std::vector<std::string>& files) {
    const std::string_view what = e.what();
    bool named = false;
    for (const std::string& f : files)
        if (!f.empty() && what.starts_with(f)) named = true;
    if (what.empty() || !named) {
        std::fprintf(stderr, "fuzz harness: InputError that names none of the input files: %s\n",
                     e.what());
        std::abort();
    }
    // Messages quote bounded, escaped excerpts (docs/robustness.md): one printable line.
    const bool control = std::any_of(what.begin(), what.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || c == 0x7F;
    });
    if (control || what.size() > 4096) {
        std::fprintf(stderr, "fuzz harness: message with control bytes or over 4 kB (%zu)\n",
                     what.size());
        std::abort();
    }
}

[[noreturn]] inline void fail(const char* what) {
    std::fprintf(stderr, "fuzz harness: invariant violated: %s\n", what);
    std::abort();
}

}  // namespace fuzz
