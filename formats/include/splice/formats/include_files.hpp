// Where an `include` (of a .pts file) or an SVG's linked <image> may read,
// and the one resolver that decides it, over a file system that can be the
// real one (system_files()) or a fake one (unit_include_files, the
// include_files fuzz target).
//
// The policy (docs/reliability.md): a file may be read when its real path
// (every symbolic link resolved) is inside one of the allowed folders: the
// folder of the input named on the command line (standard input and
// in-memory input: the working directory), the working directory itself, and
// every folder given with --include-path. Never anything under /proc or
// /sys, whatever the folders; never a directory, device, FIFO or socket
// (checked before opening, so nothing blocks). A file that holds a NUL byte
// or invalid UTF-8 is refused before any of it is parsed, and no message
// quotes any of its bytes. The real path of the file actually opened must be
// the one that was checked (a link swapped in between is refused).
//
// Work is bounded: the bytes read through includes, summed over every
// inclusion (a file included twice counts twice), may not pass
// max(64 MiB, 10 × the top input's size), so an include bomb (ten includes
// of a file that includes ten, fifteen deep) fails at once at the include
// that crosses the bound. A file included many times is read once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace splice::formats {

// The file system as the resolver sees it.
class IncludeFiles {
public:
    using FileId = std::pair<std::uint64_t, std::uint64_t>;  // device, inode
    enum class Kind { regular, directory, other };
    struct Opened {
        Kind kind = Kind::regular;
        std::string opened;  // the real path of the file that was opened ("": unknown, trust `id`)
        FileId id{};
        std::string data;        // the whole file, when regular and not larger than the limit
        bool too_large = false;  // more than the limit: data is empty
    };

    virtual ~IncludeFiles() = default;
    // The working directory, absolute, its links resolved.
    virtual std::string working_directory() const = 0;
    // realpath(3): `path` (relative to the working directory) made absolute
    // with every link resolved. 0, or an errno (ENOENT, ELOOP, EACCES, …).
    virtual int real_path(const std::string& path, std::string& real) const = 0;
    // The kind and identity of `path` without following a last link (lstat).
    virtual int identify(const std::string& path, Kind& kind, FileId& id) const = 0;
    // Opens the regular file `real` (a real path: no link is followed) and
    // reads it whole, at most `limit` bytes. 0, or an errno.
    virtual int read_file(const std::string& real, std::size_t limit, Opened& out) const = 0;
};

// The real file system.
const IncludeFiles& system_files();

// A file system in memory, for tests and the fuzz target: absolute paths
// only, "/" separated, links by target (relative to the link's folder or
// absolute), no permissions.
class FakeFiles final : public IncludeFiles {
public:
    explicit FakeFiles(std::string cwd = "/work") : cwd_(std::move(cwd)) {}
    void add_file(const std::string& path, std::string data);
    void add_dir(const std::string& path);
    void add_link(const std::string& path, std::string target);
    void add_device(const std::string& path);
    // Swaps `path` for a link to `target` right after the next real_path of it
    // (what an attacker racing the check would do).
    void swap_after_check(const std::string& path, std::string target);

    std::string working_directory() const override { return cwd_; }
    int real_path(const std::string& path, std::string& real) const override;
    int identify(const std::string& path, Kind& kind, FileId& id) const override;
    int read_file(const std::string& real, std::size_t limit, Opened& out) const override;

private:
    struct Node {
        enum class Type { file, dir, link, device } type = Type::file;
        std::string data;  // file contents or link target
        std::uint64_t inode = 0;
    };
    const Node* find(const std::string& normal) const;
    int resolve(const std::string& path, bool follow_last, std::string& out, int depth) const;
    void add(const std::string& path, Node n);

    std::string cwd_;
    mutable std::map<std::string, Node> nodes_;  // by normalized absolute path
    mutable std::map<std::string, std::string> swaps_;
    std::uint64_t next_inode_ = 1;
};

// The allowed folders of one input and its budget; the cache of files read.
class IncludeResolver {
public:
    // `input`: the name of the input as given ("-" or "": standard input or
    // memory, whose folder is the working directory); `extra`: the
    // --include-path folders; `top_size`: the input's size in bytes (0 when unknown).
    IncludeResolver(const IncludeFiles& fs, const std::string& input, const std::vector<std::string>& extra,
                    std::size_t top_size);

    struct File {
        std::string real;
        IncludeFiles::FileId id{};
        std::string data;
    };
    // The outcome of one inclusion: `file` set, or `problem` (what follows
    // `include "NAME": ` in the located message; it quotes nothing of any
    // file) with its exit status.
    struct Result {
        const File* file = nullptr;
        std::string problem;
        int status = 0;
    };
    // `path`: the name as written, joined to the including file's folder.
    // `text`: refuse a NUL byte or invalid UTF-8 (includes; not images).
    Result open(const std::string& path, bool text = true);
    // Whether `path` is allowed (for SVG images, which librsvg then reads):
    // its real path in `real`, or a problem as open() words it.
    Result check(const std::string& path, std::string& real);

    // The bytes an input's includes may read in all (max(64 MiB, 10 × top_size)).
    std::size_t budget() const { return budget_; }
    // The allowed folders, real paths, in the order above (for messages and tests).
    const std::vector<std::string>& folders() const { return folders_; }

private:
    bool inside(const std::string& real) const;
    Result refuse_outside() const;

    const IncludeFiles& fs_;
    std::vector<std::string> folders_;
    std::size_t budget_ = 0, used_ = 0;
    std::map<std::string, std::unique_ptr<File>> cache_;  // by real path
    std::map<std::string, std::string> real_of_;          // path as joined → real path
};

// Whether a real path is under /proc or /sys.
bool is_system_path(std::string_view real);

}  // namespace splice::formats
