// How the graphics module's entry points report failure (internal; not
// installed): inside, a Failure is thrown with its exit status; at the entry,
// guarded() turns it, an allocation failure or any other exception into a
// GraphicsStatus, so no exception crosses into the binary (which has its own
// libstdc++).
#pragma once

#include <exception>
#include <new>
#include <optional>
#include <string>

#include <splice/formats/graphics.hpp>

namespace splice::formats::graphics_module {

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

}  // namespace splice::formats::graphics_module
