// `splice --generate man|bash|zsh|fish [FILE]`: the man page and the shell
// completions, made from the CLI11 tree that --help prints (commands, their
// options and descriptions, the choice values of IsMember/Transformer checks),
// so they cannot drift from the options that exist. Hidden: the build runs it
// after linking (cmd/CMakeLists.txt) to write build/share/.
//
// Choice values are read from the validators' descriptions as --help prints
// them: CLI::IsMember(choice_names(kTable)) gives "{a,b,c}". A custom check
// offers its values to the completions the same way, by describing itself as
// "{a,b,c}" (Validator::description). Free text values (no check) complete
// as file names; numbers (checked) complete as nothing.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace splice::cmd {

// `args` are the words after --generate: the format, then optionally the file
// (default stdout; written atomically). Returns the exit status; a wrong
// format is Error(64).
int generate(CLI::App& app, const std::vector<std::string>& args);

}  // namespace splice::cmd
