// Whole-file helpers for binary formats (PNG, PDF): read all, write atomically.
#pragma once

#include <string>
#include <vector>

namespace splice::formats {

// The whole file ("-": stdin). Missing or unreadable: Error 66; read error 74.
std::string read_binary(const std::string& path, std::size_t limit = 1u << 30);
bool file_exists(const std::string& path);
// Through Output: a temporary beside the target, renamed into place.
// `input` (may be empty) is refused as the target.
void write_atomically(const std::string& path, const std::string& bytes, const std::string& input = {});
// Throws Error(73) "TARGET: refusing to overwrite the input file" when the
// existing file `target` is one of `inputs` (same file, through links too).
// For commands that write beside several inputs (compare --diff, golden --junit).
void refuse_overwriting(const std::string& target, const std::vector<std::string>& inputs);

}  // namespace splice::formats
