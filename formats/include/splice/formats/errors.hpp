// Errors: the exception hierarchy of formats/, each carrying its exit status.
//
// Exit statuses follow sysexits(3): 64 usage, 65 bad data, 66 input missing
// or unreadable, 70 internal error, 73 output cannot be created, 74 I/O
// error. The message is complete and one line: "FILE:LINE:COL: message" for
// text inputs, "FILE: message" otherwise; cmd/ prefixes "splice: ".
//
// formats/ names no command-line option. An error about a limit or another
// setting the caller chose is a SettingError: it says which setting and its
// value, and its message names settings as a program sets them
// ("max_pixels"), so that cmd/ can word the same message with its options
// ("--max-pixels").
#pragma once

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace splice::formats {

enum ExitCode : int {
    kExitOk = 0,
    kExitDifferent = 1,
    kExitUsage = 64,
    kExitData = 65,
    kExitNoInput = 66,
    kExitSoftware = 70,
    kExitCantCreate = 73,
    kExitIo = 74,
};

class Error : public std::runtime_error {
public:
    Error(int exit_code, const std::string& message) : std::runtime_error(message), code_(exit_code) {}
    int exit_code() const { return code_; }

private:
    int code_;
};

// The settings an error can be about.
enum class Setting {
    max_pixels,      // the most pixels a picture or a decoded PNG may have
    max_input_size,  // the most bytes an input read whole may have
    size,            // the picture's width, height or zoom (value: its px per unit, or its size)
    margin,          // the frame's margin around the curves
    dpi,             // a target's resolution
    basis,           // the basis applied over a file's own (value: its name)
    depfile,         // the make rules written for outputs and inputs (value: the path that cannot be one)
};

// How formats/' messages name a setting.
constexpr std::string_view setting_name(Setting s) {
    switch (s) {
    case Setting::max_pixels: return "max_pixels";
    case Setting::max_input_size: return "max_input_size";
    case Setting::size: return "width, height or zoom";
    case Setting::margin: return "margin";
    case Setting::dpi: return "dpi";
    case Setting::basis: return "basis";
    case Setting::depfile: return "depfile";
    }
    return "setting";
}

// A SettingError as plain data (it crosses a graphics module's boundary so).
struct SettingNote {
    struct Name {
        std::size_t at;   // setting_name(setting) starts at this offset of the message
        Setting setting;
    };
    Setting setting{};   // the setting the error is about
    std::string value;   // its value as text: "1000", "1e+300", a basis's name
    std::vector<Name> names;  // every place the message names a setting, in order
};

// A part of a message: text, or a setting's name.
using SettingPart = std::variant<std::string_view, Setting>;

// The message made of `parts`, each Setting as setting_name() says it; where
// each is named is appended to `names`.
inline std::string setting_message(std::initializer_list<SettingPart> parts, std::vector<SettingNote::Name>& names) {
    std::string m;
    for (const SettingPart& p : parts) {
        if (const Setting* s = std::get_if<Setting>(&p)) {
            names.push_back({m.size(), *s});
            m += setting_name(*s);
        } else {
            m += std::get<std::string_view>(p);
        }
    }
    return m;
}

class SettingError : public Error {
public:
    // What `setting` (at `value`) caused, said in `parts`:
    //   SettingError(kExitData, Setting::dpi, "1e+300", {"cannot draw: ", Setting::dpi, " 1e+300 is …"})
    SettingError(int exit_code, Setting setting, std::string value, std::initializer_list<SettingPart> parts)
        : SettingError(exit_code, SettingNote{setting, std::move(value), {}}, parts) {}
    // `message` names settings where `note` says.
    SettingError(int exit_code, const std::string& message, SettingNote note)
        : Error(exit_code, message), note_(std::move(note)) {}

    Setting setting() const { return note_.setting; }
    const std::string& value() const { return note_.value; }
    const SettingNote& note() const { return note_; }

    // The same message with each setting named by `name_of` (cmd/: its option).
    std::string worded(std::string_view (*name_of)(Setting)) const {
        std::string_view m = what();
        std::string out;
        std::size_t from = 0;
        for (const SettingNote::Name& n : note_.names) {
            if (n.at < from || n.at > m.size()) break;  // not this message's: keep the rest as it is
            out.append(m.substr(from, n.at - from)).append(name_of(n.setting));
            from = std::min(m.size(), n.at + setting_name(n.setting).size());
        }
        return out.append(m.substr(from));
    }

private:
    SettingError(int exit_code, SettingNote note, std::initializer_list<SettingPart> parts)
        : Error(exit_code, setting_message(parts, note.names)), note_(std::move(note)) {}

    SettingNote note_;
};

// "token" in double quotes, control characters and invalid UTF-8 escaped
// (\t, \xNN), shortened to about 40 characters with "…".
std::string quote(std::string_view token);

// "FILE:LINE:COL: message".
std::string located(std::string_view file, long long line, long long column, std::string_view message);

// 1-based column of a byte offset within a line, counting UTF-8 characters.
long long column_of(std::string_view line, std::size_t offset);

}  // namespace splice::formats
