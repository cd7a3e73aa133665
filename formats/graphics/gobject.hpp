// GObject helpers of the modules that use GLib (rsvg.cpp, poppler.cpp).
// Internal; not installed.
#pragma once

#include <glib-object.h>

#include <string>

namespace splice::formats::graphics {

struct GObjectDeleter {
    void operator()(gpointer p) const {
        if (p) g_object_unref(p);
    }
};

// The error's message (then frees it).
inline std::string take(GError*& e) {
    std::string m = e && e->message ? e->message : "unknown error";
    if (e) g_error_free(e);
    e = nullptr;
    return m;
}

}  // namespace splice::formats::graphics
