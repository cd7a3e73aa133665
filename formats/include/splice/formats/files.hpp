// Whole-file helpers for binary formats (PNG, PDF): read all, write atomically.
#pragma once

#include <string>
#include <vector>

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
// Throws Error(73) "TARGET: refusing to overwrite the input file" when the
// existing file `target` is one of `inputs` (same file, through links too).
// For commands that write beside several inputs (compare --diff, golden --junit).
void refuse_overwriting(const std::string& target, const std::vector<std::string>& inputs);

}  // namespace splice::formats
