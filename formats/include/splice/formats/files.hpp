// Whole-file helpers for binary formats (PNG, PDF): read all, write atomically.
#pragma once

#include <string>
#include <vector>

#include <sys/stat.h>

namespace splice::formats {

// The whole file ("-": stdin). Missing or unreadable: Error 66; read error 74.
std::string read_binary(const std::string& path, std::size_t limit = 1u << 30);
bool file_exists(const std::string& path);
// A PNG file's bytes for decode_png: the signature is checked on the first
// bytes (65 at once for anything else, /dev/zero included), and at most as
// many bytes are read as a PNG of `max_pixels` pixels can take stored
// uncompressed (4.1 bytes a pixel and 1 MiB), never the whole of a huge file
// (more: a SettingError, 65, max_pixels).
std::string read_png_file(const std::string& path, long long max_pixels);
// Through Output: a temporary beside the target, renamed into place.
// `input` (may be empty) is refused as the target.
void write_atomically(const std::string& path, const std::string& bytes, const std::string& input = {});

// ---- No output replaces anything that was read ----
// The one check every command uses (Output's constructor, batches, the
// .pts reader's include, golden): outputs are compared with what a run reads
// and with each other here, nowhere else.

// Whether `a` and `b` name one file: the same device and inode when both
// exist (through symbolic links and hard links), else the same path once
// resolved (symbolic links of the folders, "." and ".."), so two names of an
// output that does not exist yet are one. "-" and "" are no file.
bool same_file(const std::string& a, const std::string& b);

// The first of `files` that is the existing file `st` describes (same device
// and inode), or nullptr.
const std::string* same_file_among(const struct stat& st, const std::vector<std::string>& files);

// Throws Error(64) "TARGET: refusing to overwrite the input file[ INPUT (the
// same file)]" when the existing regular file `target` is one of `inputs`
// (same_file; INPUT named when spelled otherwise). Devices and FIFOs
// (/dev/stdout) are written, never replaced: not refused.
void refuse_overwriting(const std::string& target, const std::vector<std::string>& inputs);

// Creates `path` and its parents (mkdir -p); Error 73 when it cannot. The
// one helper for every output's folder.
void make_dirs(const std::string& path);

}  // namespace splice::formats
