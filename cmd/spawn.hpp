// Runs a program and waits for it (for the golden runner). Declared outside
// namespace splice: its TU includes <fcntl.h>, which declares ::splice().
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <vector>

// The children a signal stops before splice dies (signals.hpp; defined in
// signals.cpp, which can name namespace splice). Call both with signals
// blocked around the spawn, so no signal falls between the fork and the
// registration. register returns the slot for unregister.
std::size_t splice_register_child(pid_t pid);
void splice_unregister_child(std::size_t slot);
// True once a signal that ends splice has arrived: no child may start then
// (splice_run_and_wait refuses; a child registered as it arrived is sent
// SIGTERM by register itself).
bool splice_stopping();

// Runs argv[0] with argv, stdin from /dev/null, stdout and stderr into
// `log_path` (truncated). Returns the exit status, 128 + signal when killed,
// or -1 (with errno) when it could not be started: errno is ECANCELED when a
// signal ending splice has arrived (nothing is started then).
int splice_run_and_wait(const std::vector<std::string>& argv, const std::string& log_path);
