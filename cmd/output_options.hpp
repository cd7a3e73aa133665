// The options of every command that writes a result: -o/--output,
// --precision and --json, declared once so that they read the same
// everywhere (as curve_options.hpp does for the curve options). What a
// command writes under the name -o gives is output_names.hpp's.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace splice::cmd {

// -o/--output FILE ("-", the default: standard output; written atomically).
// `folders`: a folder (DIR/ or an existing directory) gives one output per
// input (batch.hpp).
void add_output_option(CLI::App* sub, std::string& output, bool folders = false);

// Where --precision 0 (not given) leaves a number: the shortest form that
// reads back exactly, or, in the text tables of info and distance, 8 digits,
// or (flatten) the vertex grid of cmd/flatten.cpp.
enum class PrecisionDefault { shortest, eight_in_text, flatten_grid };

// --precision N: significant digits, 1 to 17.
void add_precision_option(CLI::App* sub, int& precision, PrecisionDefault by_default = PrecisionDefault::shortest);

// --json: JSON of `schema` instead of the command's usual output; `note`
// ("" for none) says more.
void add_json_flag(CLI::App* sub, bool& json, std::string_view schema, std::string_view note = {});

// --y-up[=false] (render, convert): y grows upwards. `y_up` is set only when
// the flag is given (true, or the value after '='; the last one wins), so
// unset leaves the file's `y-up` and the commands' defaults in charge.
void add_y_up_flag(CLI::App* sub, std::optional<bool>& y_up, const std::string& help);

}  // namespace splice::cmd
