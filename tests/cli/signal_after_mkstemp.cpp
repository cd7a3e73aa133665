// A test-only preload library (never linked into splice): mkstemp as libc's,
// then, when SPLICE_TEST_SIGNAL_AFTER_MKSTEMP is "SIGNO:TEXT" and the
// created name holds TEXT, that signal raised at once, so that it arrives in
// the one window the cli_hostile_outputs signal case aims at: after the
// temporary exists and before splice's handler may know it (Output blocks
// termination signals across create-and-register, so the signal waits until
// the temporary is registered, and the handler removes it). The name is
// first appended to the file SPLICE_TEST_SIGNAL_MARKER, so the test knows
// the window was reached.
#include <dlfcn.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

int after(int fd, const char* name) {
    const char* s = std::getenv("SPLICE_TEST_SIGNAL_AFTER_MKSTEMP");
    const char* colon = s ? std::strchr(s, ':') : nullptr;
    if (fd < 0 || !colon || !std::strstr(name, colon + 1)) return fd;
    if (const char* marker = std::getenv("SPLICE_TEST_SIGNAL_MARKER")) {
        if (std::FILE* f = std::fopen(marker, "a")) {
            std::fprintf(f, "%s\n", name);
            std::fclose(f);
        }
    }
    std::raise(std::atoi(s));
    return fd;
}

}  // namespace

extern "C" int mkstemp(char* template_) {
    int (*real)(char*) = reinterpret_cast<int (*)(char*)>(dlsym(RTLD_NEXT, "mkstemp"));
    return after(real(template_), template_);
}

extern "C" int mkstemp64(char* template_) {
    int (*real)(char*) = reinterpret_cast<int (*)(char*)>(dlsym(RTLD_NEXT, "mkstemp64"));
    return after(real(template_), template_);
}
