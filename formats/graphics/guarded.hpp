// How the graphics code reports failure (internal; not installed): inside,
// a Failure is thrown with its exit status; at each entry, guarded() turns it,
// an allocation failure or any other exception into a GraphicsStatus. A
// module's entries return that status, so no exception crosses into the
// binary (a module has its own libstdc++); graphics.cpp's calls rethrow it as
// Error.
#pragma once

#include <exception>
#include <new>
#include <optional>
#include <string>

#include <splice/formats/errors.hpp>
#include <splice/formats/graphics.hpp>

namespace splice::formats {

struct GraphicsStatus {
    int code = 0;  // 0 ok, else an exit status (65, 70, …)
    std::string message;
    std::optional<SettingNote> setting;  // set: the message is a SettingError's
};

}  // namespace splice::formats

namespace splice::formats::graphics {

struct Failure {
    int code;
    std::string message;
    std::optional<SettingNote> setting = std::nullopt;  // set: the message names settings (a SettingError's)
};

[[noreturn]] inline void fail(int code, const std::string& message) { throw Failure{code, message}; }

// A SettingError's Failure: what `setting` (at `value`) caused, said in `parts`.
[[noreturn]] inline void fail(int code, Setting setting, std::string value, std::initializer_list<SettingPart> parts) {
    SettingNote note{setting, std::move(value), {}};
    std::string message = setting_message(parts, note.names);
    throw Failure{code, std::move(message), std::move(note)};
}

template <class F>
GraphicsStatus guarded(F&& f) {
    try {
        f();
        return {};
    } catch (const Failure& e) {
        return {e.code, e.message, e.setting};
    } catch (const std::bad_alloc&) {
        return {70, "out of memory"};
    } catch (const std::exception& e) {
        return {70, std::string("internal error: ") + e.what()};
    }
}

}  // namespace splice::formats::graphics
