// The system calls behind system_files() (include_files.hpp), kept apart
// from namespace splice (their <fcntl.h> declares a function named splice).
#pragma once

#include <cstddef>
#include <string>

namespace splice_system {

struct ReadResult {
    int kind = 0;  // 0 regular, 1 directory, 2 anything else
    unsigned long long dev = 0, ino = 0;
    std::string opened;  // the opened file's path as the kernel has it ("": unknown)
    std::string data;
    bool too_large = false;
};

int working_directory(std::string& out);
int real_path(const std::string& path, std::string& out);
int identify(const std::string& path, int& kind, unsigned long long& dev, unsigned long long& ino);
int read_file(const std::string& real, std::size_t limit, ReadResult& out);

}  // namespace splice_system
