// splice: the single error boundary. Options are parsed by CLI11, the chosen
// subcommand runs, and every failure becomes one line on stderr and a
// sysexits(3) status: splice::formats::Error carries its own status, CLI11's
// parse errors are usage errors (64), anything else is internal (70).
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include <splice/choices.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/graphics.hpp>

#include "batch.hpp"
#include "commands.hpp"
#include "generate.hpp"
#include "signals.hpp"
#include "messages.hpp"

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
        if (!next) {
            std::vector<std::string> all;
            for (CLI::App* s : subs) all.push_back(s->get_name());
            return "unknown command \"" + a + "\"" + splice::did_you_mean(a, all) + " (" + path + " commands: " + names +
                   "; see " + path + " --help)";
        }
        at = next;
        path += " " + next->get_name();
    }
    return "";
}

// "splice 0.2.0", then the graphics libraries in use, those linked in and each
// module with its own, or why a module is missing.
std::string version_text() {
    std::string v = "splice " SPLICE_VERSION;  // CMake project(VERSION)
    try {
        auto g = splice::formats::graphics_versions();
        v += "\ngraphics: " + g.libraries;
        v += "\nlinked: " + g.linked;
        for (const auto& m : g.modules) v += "\nmodule: " + m.path + " (" + m.libraries + ")";
        return v;
    } catch (const splice::formats::Error& e) {
        return v + "\ngraphics: module missing: " + splice::cmd::one_line(e.what());
    }
}

// Every option name of `app` as typed: "--to", "-o", "--help".
std::vector<std::string> option_names(const CLI::App& app) {
    std::vector<std::string> out;
    for (const CLI::Option* opt : app.get_options()) {
        for (const auto& l : opt->get_lnames()) out.push_back("--" + l);
        for (const auto& s : opt->get_snames()) out.push_back("-" + s);
    }
    return out;
}

// The option of `app` nearest to `typed` ("--too" → "--to"; choices.hpp).
std::string nearest_option(const CLI::App& app, const std::string& typed) {
    return splice::nearest_name(typed, option_names(app));
}

// The subcommands (by path, "splice sample") that have an option `typed`.
void owners_of(CLI::App& at, const std::string& path, const std::string& typed, std::vector<std::string>& out) {
    for (CLI::App* s : at.get_subcommands({})) {
        std::string p = path + " " + s->get_name();
        if (s->get_option_no_throw(typed)) out.push_back(p);
        owners_of(*s, p, typed, out);
    }
}

// The first option that the (sub)command it follows does not have, found
// before CLI11 parses: CLI11 would take the next word as a positional
// argument and complain about something else ("splice convert --too path
// t.pts": "arguments were not expected: t.pts --too"), or say that a
// subcommand is required ("splice --foo"). Returns the message, or "".
std::string unknown_option(CLI::App& app, int argc, char** argv) {
    CLI::App* at = &app;
    std::string path = "splice";
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--") break;
        if (a.size() < 2 || a[0] != '-') {
            // A subcommand name moves the check to its options; other words are
            // values, or a command that does not exist (unknown_command's).
            std::vector<CLI::App*> subs = at->get_subcommands({});
            auto next = std::find_if(subs.begin(), subs.end(), [&](CLI::App* s) { return s->check_name(a); });
            if (next == subs.end() && !subs.empty()) return "";
            if (next != subs.end()) at = *next, path += " " + (*next)->get_name();
            continue;
        }
        if ((a[1] >= '0' && a[1] <= '9') || a[1] == '.') continue;  // a negative number: a value
        std::string name = a[1] == '-' ? a.substr(0, a.find('=')) : a.substr(0, 2);  // -ofile, -j2: the -o, the -j
        if (const CLI::Option* opt = at->get_option_no_throw(name)) {
            // Its value, when not attached (--x=V, -oFILE), is the next word, even
            // one that starts with '-' (--threshold -nan is the value's error).
            bool attached = a[1] == '-' ? a.find('=') != std::string::npos : a.size() > 2;
            // render's -h is rsvg-convert's height: given without a number, the
            // user most likely wanted help.
            if (!attached && name == "-h" && path == "splice render" &&
                (i + 1 >= argc || at->get_option_no_throw(std::string(argv[i + 1]).substr(0, std::string(argv[i + 1]).find('=')))))
                return "-h is --height here and needs a value; help is --help or -?";
            if (!attached && opt->get_items_expected_min() > 0) ++i;
            continue;
        }
        std::string m = "unknown option " + name + (at == &app ? "" : " for " + path);
        // rsvg-convert -v prints its version; splice's -v is --verbose where a command has it.
        if (name == "-v" && path == "splice render" && argc == 3) return m + "; for the version use splice --version";
        if (std::string near = nearest_option(*at, name); !near.empty()) m += "; did you mean " + near + "?";
        std::vector<std::string> owners;
        owners_of(*at, path, name, owners);
        if (!owners.empty()) {
            m += "; " + name + " is an option of ";
            for (std::size_t k = 0; k < owners.size(); ++k) m += (k ? ", " : "") + owners[k];
            m += ": put it after the command";
        }
        return m + " (see " + path + " --help)";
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

// The commands, in the order of `splice --help`.
struct CommandSetup {
    const char* name;
    void (*setup)(CLI::App&);
};
constexpr CommandSetup kCommands[] = {
    {"convert", splice::cmd::setup_convert}, {"render", splice::cmd::setup_render},
    {"compare", splice::cmd::setup_compare}, {"golden", splice::cmd::setup_golden},
    {"sample", splice::cmd::setup_sample},   {"info", splice::cmd::setup_info},
    {"flatten", splice::cmd::setup_flatten}, {"distance", splice::cmd::setup_distance},
    {"fit", splice::cmd::setup_fit},         {"offset", splice::cmd::setup_offset},
};

// Standard output's last word, for every command and every path out of
// main (a result, a verdict line, JSON, --help and --version from CLI11):
// what stdio and iostreams still hold is written, and a write error on it
// at any time (a full disk, `> /dev/full`) is 74, as Output's own writes
// to stdout are (compare's "different", 1, too: its verdict was lost).
int with_stdout_checked(int status) {
    std::cout.flush();
    errno = 0;
    bool failed = std::fflush(stdout) != 0;
    int e = errno;
    failed = failed || std::ferror(stdout) || std::cout.fail();
    // A run that already failed said why in its one line, and keeps its status.
    if (!failed || (status != splice::formats::kExitOk && status != splice::formats::kExitDifferent)) return status;
    std::fprintf(stderr, "splice: <stdout>: write error%s%s\n", e ? ": " : "", e ? std::strerror(e) : "");
    return splice::formats::kExitIo;
}

int run(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) { return with_stdout_checked(run(argc, argv)); }

namespace {

int run(int argc, char** argv) {
    using splice::formats::Error;
    splice::cmd::install_signal_handlers();  // before any output or child: no temporary outlives a signal
    CLI::App app{kDescription, "splice"};
    app.set_version_flag("--version", version_text);
    app.require_subcommand(1);
    app.fallthrough(false);
    // Start-up: when the first argument names a command, only that
    // command's options are declared; CLI11 building all of them was a quarter
    // of a small `convert`. Anything else (--help, --version, a typo, the
    // generator) gets the whole tree.
    const CommandSetup* named = nullptr;
    if (argc >= 2)
        for (const CommandSetup& c : kCommands)
            if (argv[1] == std::string_view(c.name)) named = &c;
    if (named) named->setup(app);
    else
        for (const CommandSetup& c : kCommands) c.setup(app);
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
        // Hidden: the build writes the man page and completions with it (cmd/generate.cpp).
        if (argc >= 2 && std::string(argv[1]) == "--generate")
            return splice::cmd::generate(app, std::vector<std::string>(argv + 2, argv + argc));
        try {
            for (auto check : {unknown_option, unknown_command})
                if (std::string m = check(app, argc, argv); !m.empty()) {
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
            std::fprintf(stderr, "splice: %s\n", splice::cmd::one_line(e.what()).c_str());
            return splice::formats::kExitUsage;
        } catch (const CLI::ParseError& e) {
            std::fprintf(stderr, "splice: %s (see %s --help)\n", splice::cmd::one_line(e.what()).c_str(), command_path(app).c_str());
            return splice::formats::kExitUsage;
        }
        return splice::cmd::g_status;
    } catch (const Error& e) {
        std::fflush(stdout);
        std::fprintf(stderr, "splice: %s\n", splice::cmd::one_line(splice::cmd::message_of(e)).c_str());
        return e.exit_code();
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "splice: out of memory\n");
        return splice::formats::kExitSoftware;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "splice: internal error: %s\n", splice::cmd::one_line(e.what()).c_str());
        return splice::formats::kExitSoftware;
    }
}

}  // namespace
