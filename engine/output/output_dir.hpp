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
#include <string_view>
#include <vector>

#include "sha256.hpp"

namespace ewhflex {

inline constexpr const char* MANIFEST_FILE = "manifest.json";
inline constexpr const char* LOCK_FILE = ".ewhflex.lock";

// A file written piece by piece into a staging folder (OutputDir::open_staged), so that a
// table larger than memory (a sweep's combined tables) is never held whole.
class StagedFile {
  public:
    StagedFile(std::filesystem::path path, std::string name);
    ~StagedFile();  // closes the file if finish() was not reached (an error unwinding)
    StagedFile(StagedFile&& other) noexcept;
    StagedFile(const StagedFile&) = delete;
    StagedFile& operator=(const StagedFile&) = delete;
    StagedFile& operator=(StagedFile&&) = delete;

    void append(std::string_view text);
    // Writes what is buffered, flushes the file to the disk and closes it: its SHA-256.
    std::string finish();
    const std::string& name() const { return name_; }

  private:
    void write_buffer();

    std::filesystem::path path_;
    std::string name_;
    int fd_ = -1;
    std::string buffer_;
    Sha256 sha_;
};

// A file of a folder written whole by write_folder_atomically().
struct FolderFile {
    std::string name;
    std::string text;
};

// Writes `folder` (a sweep's case folder) in one durable commit: its files and their
// manifest into a staging folder beside it, one fsync pass over them, then one rename that
// replaces any previous `folder` and an fsync of the parent. A reader sees the complete new
// folder or none (a previous one until the rename). The folder belongs to the engine: what
// it held before is removed.
void write_folder_atomically(const std::filesystem::path& folder,
                             const std::vector<FolderFile>& files, const std::string& fingerprint);

// The files of a complete folder made from `fingerprint` (empty: any), each read once and
// checked against the manifest, in the manifest's order; throws std::runtime_error naming
// the folder and what does not match otherwise.
std::vector<FolderFile> read_committed_folder(const std::filesystem::path& dir,
                                              const std::string& fingerprint);

// The text of the file `name` of the complete output folder `dir` (a run's battery.csv read
// back by `ewhflex battery`): the folder's manifest present, every file it lists with its
// SHA-256, and `name` among them. Throws InputError naming the folder or the file otherwise.
std::string read_committed_file(const std::filesystem::path& dir, const std::string& name);

// Writes `content` to `path` durably in one rename: a temporary .NAME.tmp-PID beside it
// (a leftover remove_leftovers() knows), flushed, then renamed over `path`. A reader sees the
// previous file or the whole new one, never a part.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// Removes what dead processes left in `dir` (staging folders, .NAME.tmp-PID files).
void remove_leftovers(const std::filesystem::path& dir);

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
    // A file to stage piece by piece; stage(file) finishes it and adds it to the commit.
    StagedFile open_staged(const std::string& name) const;
    void stage(StagedFile& file);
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
    std::string written_so_far() const;  // for messages: what earlier commits put in place

    std::filesystem::path dir_;
    std::filesystem::path staging_;
    std::filesystem::path created_root_;  // the outermost folder this object created, if any
    int lock_fd_ = -1;
    std::vector<std::pair<std::string, std::string>> staged_, committed_;  // name, SHA-256
};

}  // namespace ewhflex
