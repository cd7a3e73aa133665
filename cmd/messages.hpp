// How the CLI words formats/' errors. formats/ names a setting as a program
// sets it (SettingError: "max_pixels"); here each is the option that sets it
// ("--max-pixels"). Every place in cmd/ that prints an error or passes its
// message on takes it from message_of, so that no message shows formats/'
// own names.
#pragma once

#include <string>
#include <string_view>

#include <splice/formats/errors.hpp>

namespace splice::cmd {

// The option that sets `s`: "--max-pixels", "--width, --height or --zoom", …
std::string_view option_of(formats::Setting s);

// e.what(), with the options' names for a SettingError's settings.
std::string message_of(const formats::Error& e);

}  // namespace splice::cmd
