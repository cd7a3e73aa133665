// splice: the single error boundary. Options are parsed by CLI11, the chosen
// subcommand runs, and every failure becomes one line on stderr and a
// sysexits(3) status: splice::formats::Error carries its own status, CLI11's
// parse errors are usage errors (64), anything else is internal (70).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <splice/formats/errors.hpp>

#include "commands.hpp"

namespace splice::cmd {
int g_status = 0;
}

namespace {

constexpr const char* kDescription =
    "splice turns parametric curves (Bézier, Catmull-Rom, B-spline, ...) into cubic Bézier\n"
    "segments and writes them as SVG, path data, Bézier text or JSON.\n\n"
    "Examples:\n"
    "  splice convert curve.pts -o curve.svg        # SVG document\n"
    "  splice convert --to path < curve.pts          # bare path data on stdout\n"
    "  printf '0 0\\n1 2\\n3 1\\n4 3\\n' | splice convert --to bezier\n"
    "  splice render curve.pts -o curve.png --width 400 --show points,polygon\n"
    "  splice compare out.png golden.png --diff diff.png  # golden-image checks\n"
    "  splice golden check golden/MANIFEST                 # a whole suite\n\n"
    "Exit status: 0 success, 64 usage, 65 bad input data, 66 input missing, 70 internal\n"
    "error, 73 output cannot be created, 74 I/O error.";

// Every error is one line: messages from libraries (librsvg, libxml, poppler)
// may hold newlines; they become "; " here, at the single error boundary.
std::string one_line(std::string m) {
    while (!m.empty() && (m.back() == '\n' || m.back() == '\r' || m.back() == ' ')) m.pop_back();
    std::string out;
    out.reserve(m.size());
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (m[i] != '\n' && m[i] != '\r') {
            out += m[i];
            continue;
        }
        while (i + 1 < m.size() && (m[i + 1] == '\n' || m[i + 1] == '\r' || m[i + 1] == ' ')) ++i;
        while (!out.empty() && out.back() == ' ') out.pop_back();
        if (!out.empty() && out.back() != ':' && out.back() != ';') out += ';';
        out += ' ';
    }
    return out;
}

// The first word that names no subcommand where one is expected
// ("splice bogus", "splice golden bogus"): CLI11 would only say that a
// subcommand is required. Returns the message, or "" when all is well.
std::string unknown_command(CLI::App& app, int argc, char** argv) {
    CLI::App* at = &app;
    std::string path = "splice";
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--") break;
        if (!a.empty() && a[0] == '-') continue;  // --help, --version (no option here takes a value)
        std::vector<CLI::App*> subs = at->get_subcommands({});
        if (subs.empty()) break;
        CLI::App* next = nullptr;
        std::string names;
        for (CLI::App* s : subs) {
            if (s->check_name(a)) next = s;
            names += (names.empty() ? "" : ", ") + s->get_name();
        }
        if (!next) return "unknown command \"" + a + "\" (" + path + " commands: " + names + "; see " + path + " --help)";
        at = next;
        path += " " + next->get_name();
    }
    return "";
}

// "splice render" for the deepest subcommand the parse reached.
std::string command_path(CLI::App& app) {
    std::string path = "splice";
    CLI::App* at = &app;
    for (;;) {
        std::vector<CLI::App*> parsed = at->get_subcommands();
        if (parsed.empty()) return path;
        at = parsed.front();
        path += " " + at->get_name();
    }
}

}  // namespace

int main(int argc, char** argv) {
    using splice::formats::Error;
    CLI::App app{kDescription, "splice"};
    app.set_version_flag("--version", "splice " SPLICE_VERSION);  // CMake project(VERSION)
    app.require_subcommand(1);
    app.fallthrough(false);
    splice::cmd::setup_convert(app);
    splice::cmd::setup_render(app);
    splice::cmd::setup_compare(app);
    splice::cmd::setup_golden(app);
    splice::cmd::setup_sample(app);
    splice::cmd::setup_info(app);
    splice::cmd::setup_flatten(app);
    splice::cmd::setup_distance(app);
    splice::cmd::setup_offset(app);
    // The top-level list shows each subcommand's first sentence; the rest of
    // its description (formats, examples) is the footer of its own --help.
    for (CLI::App* sub : app.get_subcommands({})) {
        std::string d = sub->get_description();
        std::size_t para = std::min(d.find("\n\n"), d.size());
        std::size_t cut = para, skip = 0;
        bool colon = false;
        for (const char* stop : {". ", ".\n", ": ", ":\n"})
            if (auto at = d.find(stop); at < cut) cut = at, skip = 2, colon = stop[0] == ':';
        std::string first = d.substr(0, cut);
        for (char& c : first)
            if (c == '\n') c = ' ';
        if (first.empty() || first.back() != '.') first += '.';
        // After a colon the sentence goes on: the footer repeats it whole.
        std::string rest = colon ? d : cut + skip < d.size() ? d.substr(cut + skip) : "";
        while (!rest.empty() && (rest.front() == '\n' || rest.front() == ' ')) rest.erase(0, 1);
        sub->description(first);
        if (!rest.empty()) sub->footer(rest);
    }
    try {
        try {
            if (std::string m = unknown_command(app, argc, argv); !m.empty()) {
                std::fprintf(stderr, "splice: %s\n", m.c_str());
                return splice::formats::kExitUsage;
            }
            app.parse(argc, argv);
        } catch (const CLI::CallForHelp& e) {
            return app.exit(e);
        } catch (const CLI::CallForAllHelp& e) {
            return app.exit(e);
        } catch (const CLI::CallForVersion& e) {
            return app.exit(e);
        } catch (const CLI::ValidationError& e) {
            // Our validators say what was expected and what was found: no hint needed.
            std::fprintf(stderr, "splice: %s\n", one_line(e.what()).c_str());
            return splice::formats::kExitUsage;
        } catch (const CLI::ParseError& e) {
            std::fprintf(stderr, "splice: %s (see %s --help)\n", one_line(e.what()).c_str(), command_path(app).c_str());
            return splice::formats::kExitUsage;
        }
        return splice::cmd::g_status;
    } catch (const Error& e) {
        std::fflush(stdout);
        std::fprintf(stderr, "splice: %s\n", one_line(e.what()).c_str());
        return e.exit_code();
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "splice: out of memory\n");
        return splice::formats::kExitSoftware;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "splice: internal error: %s\n", one_line(e.what()).c_str());
        return splice::formats::kExitSoftware;
    }
}
