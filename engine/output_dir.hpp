// Writes a run's files so that no reader sees a mix of two runs, and no two processes share
// an output folder:
//   * the folder is locked (flock on DIR/.ewhflex.lock) for the life of the object; a second
//     process gets an InputError naming the holder;
//   * leftovers of runs that died (staging folders and old-style .NAME.tmp-PID files whose
//     process is gone) are removed when the lock is taken;
//   * files are staged in a fresh hidden folder DIR/.ewhflex-staging-PID, each written,
//     flushed and closed with every error checked, and moved into place by commit(), which
//     first removes DIR/manifest.json and writes it again last, listing every committed file
//     with its SHA-256. A folder whose manifest is missing or does not match its files is
//     incomplete: readers (sweep resume, tools/plot.py) check it with complete().
// Files in DIR that the engine does not own are never touched.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ewhflex {

inline constexpr const char* MANIFEST_FILE = "manifest.json";
inline constexpr const char* LOCK_FILE = ".ewhflex.lock";

class OutputDir {
  public:
    // Creates the folder (and its parents), locks it, cleans leftovers and creates the staging
    // folder: an unusable --out (a file, not writable, under /proc, in use) is an InputError
    // here, before any simulation.
    explicit OutputDir(std::filesystem::path dir);
    ~OutputDir();  // removes the staging folder (and folders it created, if still empty)
    OutputDir(const OutputDir&) = delete;
    OutputDir& operator=(const OutputDir&) = delete;

    void stage(const std::string& name, const std::string& content);
    // Moves the staged files into place and rewrites the manifest (with `fingerprint`, the
    // definition the files were made from); may be called again with more files.
    void commit(const std::string& fingerprint = {});
    const std::filesystem::path& path() const { return dir_; }

    // Why `dir` does not hold a complete, committed set of files made from `fingerprint`
    // (empty: any), or nothing when it does.
    static std::optional<std::string> incomplete(const std::filesystem::path& dir,
                                                 const std::string& fingerprint = {});

    // Names in an output folder that belong to the engine besides the outputs themselves.
    static std::vector<std::string> own_names() { return {MANIFEST_FILE, LOCK_FILE}; }

  private:
    void lock();
    void clean_leftovers() const;
    std::string written_so_far() const;  // for messages: what earlier commits put in place

    std::filesystem::path dir_;
    std::filesystem::path staging_;
    std::filesystem::path created_root_;  // the outermost folder this object created, if any
    int lock_fd_ = -1;
    std::vector<std::pair<std::string, std::string>> staged_, committed_;  // name, SHA-256
};

}  // namespace ewhflex
