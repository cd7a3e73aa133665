// How the graphics code reports failure (internal; not installed): inside,
// a Failure is thrown with its exit status; at each entry, guarded() turns it,
// an allocation failure or any other exception into a GraphicsStatus. A
// module's entries return that status, so no exception crosses into the
// binary (a module has its own libstdc++); graphics.cpp's calls rethrow it as
// Error.
#pragma once

#include <exception>
#include <new>
#include <string>

#include <splice/formats/graphics.hpp>

namespace splice::formats {

struct GraphicsStatus {
    int code = 0;  // 0 ok, else an exit status (65, 70, …)
    std::string message;
};

}  // namespace splice::formats

namespace splice::formats::graphics {

struct Failure {
    int code;
    std::string message;
};

[[noreturn]] inline void fail(int code, const std::string& message) { throw Failure{code, message}; }

template <class F>
GraphicsStatus guarded(F&& f) {
    try {
        f();
        return {};
    } catch (const Failure& e) {
        return {e.code, e.message};
    } catch (const std::bad_alloc&) {
        return {70, "out of memory"};
    } catch (const std::exception& e) {
        return {70, std::string("internal error: ") + e.what()};
    }
}

}  // namespace splice::formats::graphics
