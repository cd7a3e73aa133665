// The man page and the bash, zsh and fish completions, written from the CLI11
// tree: every visible subcommand (at any depth), its options with their
// descriptions and value types as --help shows them, and the choice values
// of IsMember/Transformer checks (CLI11 describes those as "{a,b,c}" or
// "{a->1,b->2}", which is what --help prints after the type name), and the
// .pts directives from the reader's help table (pts_reader.hpp). No list here
// names a command, an option or a directive: a new one appears by itself (the
// prose of the directives' section names the options that override them).
#include "generate.hpp"

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include <splice/formats/errors.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/pts_reader.hpp>

namespace splice::cmd {
namespace {

using formats::Error;

struct Opt {
    std::vector<std::string> shorts, longs;  // without dashes
    std::string name;                        // positionals: the name
    std::string description;
    std::string type;                   // "TEXT:{png,pdf}", "FLOAT:POSITIVE", "" for flags
    std::vector<std::string> choices;   // from IsMember/Transformer checks
    bool takes_value = false;
    bool repeatable = false;
    bool required = false;
    bool help = false;                  // the help flag (listed once, at the top)
    // A value with no check is free text: offer files (inputs, outputs, --diff).
    bool files() const { return takes_value && choices.empty() && (type == "TEXT" || type.empty()); }
};

struct Command {
    std::vector<std::string> path;  // {"splice", "golden", "check"}
    std::string description, footer;
    std::vector<Opt> options, positionals;
    std::vector<Command> subs;
    std::string joined(std::string_view sep) const {
        std::string s;
        for (const auto& p : path) s += (s.empty() ? "" : std::string(sep)) + p;
        return s;
    }
};

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        std::size_t at = s.find(sep, start);
        out.push_back(s.substr(start, at - start));
        if (at == std::string::npos) return out;
        start = at + 1;
    }
}

// The choice values in a full type name: each ":"-separated part "{a,b}" or
// "{a->1,b->2}" (keys only).
std::vector<std::string> choices_of(const std::string& type) {
    std::vector<std::string> out;
    for (const std::string& part : split(type, ':')) {
        if (part.size() < 2 || part.front() != '{' || part.back() != '}') continue;
        for (std::string v : split(part.substr(1, part.size() - 2), ',')) {
            if (auto arrow = v.find("->"); arrow != std::string::npos) v.erase(arrow);
            if (!v.empty()) out.push_back(v);
        }
    }
    return out;
}

// Newlines and tabs as spaces (a description on one line).
std::string flat(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\t') c = ' ';
    return s;
}

// Up to the first sentence end or paragraph (for completion menus).
std::string first_sentence(const std::string& d) {
    std::size_t cut = d.find("\n\n");
    for (const char* stop : {". ", ".\n"})
        if (auto at = d.find(stop); at < cut) cut = at;
    std::string s = flat(d.substr(0, cut));
    while (!s.empty() && (s.back() == '.' || s.back() == ' ')) s.pop_back();
    return s;
}

Command walk(CLI::App& app, std::vector<std::string> path) {
    Command c;
    c.path = std::move(path);
    c.description = app.get_description();
    c.footer = app.get_footer();
    for (CLI::Option* o : app.get_options()) {
        if (o->get_group().empty()) continue;  // hidden
        Opt x;
        x.shorts = o->get_snames();
        x.longs = o->get_lnames();
        x.name = o->get_name();
        x.description = flat(o->get_description());
        x.takes_value = o->get_items_expected_max() > 0;
        x.type = x.takes_value ? o->get_type_name() : "";
        x.choices = choices_of(x.type);
        x.repeatable = o->get_expected_max() > 1 || o->get_items_expected_max() > 1;
        x.required = o->get_required();
        x.help = o == app.get_help_ptr() || o == app.get_help_all_ptr();
        (o->nonpositional() ? c.options : c.positionals).push_back(std::move(x));
    }
    for (CLI::App* sub : app.get_subcommands([](CLI::App* a) { return !a->get_group().empty(); })) {
        std::vector<std::string> p = c.path;
        p.push_back(sub->get_name());
        c.subs.push_back(walk(*sub, std::move(p)));
    }
    return c;
}

template <class F>
void each_command(const Command& c, F&& f) {
    f(c);
    for (const Command& s : c.subs) each_command(s, f);
}

std::vector<std::string> option_words(const Opt& o) {
    std::vector<std::string> w;
    for (const auto& s : o.shorts) w.push_back("-" + s);
    for (const auto& l : o.longs) w.push_back("--" + l);
    return w;
}

std::string join(const std::vector<std::string>& v, std::string_view sep) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? std::string(sep) : "") + v[i];
    return s;
}

// ---------------------------------------------------------------- man page

// Text for roff: backslashes, dashes (so options copy as typed), and
// non-ASCII characters as \[u00E9]-style escapes (troff reads bytes; man runs preconv,
// groff -man and mandoc alone do not).
std::string roff(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        auto ch = static_cast<unsigned char>(s[i]);
        if (ch == '\\') out += "\\e";
        else if (ch == '-') out += "\\-";
        else if (ch < 0x80) out += static_cast<char>(ch);
        else {
            // UTF-8 (our own help text): the lead byte says how many follow.
            int more = ch >= 0xF0 ? 3 : ch >= 0xE0 ? 2 : 1;
            unsigned cp = ch & (0x3Fu >> more);
            for (int k = 0; k < more && i + 1 < s.size(); ++k) cp = cp << 6 | (static_cast<unsigned char>(s[++i]) & 0x3Fu);
            char buf[16];
            std::snprintf(buf, sizeof buf, "\\[u%04X]", cp);
            out += buf;
        }
    }
    return out;
}

std::string roff_line(std::string_view s) {
    std::string r = roff(s);
    if (!r.empty() && (r[0] == '.' || r[0] == '\'')) r.insert(0, "\\&");
    return r;
}

// A help text: paragraphs split at blank lines, indented lines (examples,
// lists) kept as they are, the rest filled.
void man_text(std::string& m, const std::string& text) {
    bool literal = false, open = false;
    for (const std::string& line : split(text, '\n')) {
        bool blank = line.find_first_not_of(' ') == std::string::npos;
        bool indented = !blank && line[0] == ' ';
        if (literal && !indented) {
            m += ".fi\n.RE\n";
            literal = false;
        }
        if (blank) {
            open = false;
            continue;
        }
        if (indented && !literal) {
            m += ".RS 4\n.nf\n";
            literal = true;
        } else if (!indented && !open) {
            m += ".PP\n";
            open = true;
        }
        m += roff_line(indented ? line.substr(line.find_first_not_of(' ')) : line) + "\n";
    }
    if (literal) m += ".fi\n.RE\n";
}

std::string man_synopsis(const Command& c) {
    std::string s = "\\fB" + roff(c.joined(" ")) + "\\fR";
    if (!c.options.empty()) s += " [\\fIOPTIONS\\fR]";
    for (const Opt& p : c.positionals) {
        std::string n = "\\fI" + roff(p.name) + "\\fR" + (p.repeatable ? "\\&..." : "");
        s += " " + (p.required ? n : "[" + n + "]");
    }
    if (!c.subs.empty()) s += " \\fICOMMAND\\fR";
    return s;
}

// `skip_help`: the top level's help flag, listed once under OPTIONS; a
// command whose help flag is spelled otherwise lists its own.
void man_options(std::string& m, const std::vector<Opt>& opts, const std::vector<std::string>& skip_help = {}) {
    for (const Opt& o : opts) {
        if (o.help && option_words(o) == skip_help) continue;
        std::vector<std::string> names;
        for (const std::string& w : option_words(o)) names.push_back("\\fB" + roff(w) + "\\fR");
        if (names.empty()) names.push_back("\\fI" + roff(o.name) + "\\fR");
        m += ".TP\n" + join(names, ", ");
        if (o.takes_value && !o.type.empty()) m += " \\fI" + roff(o.type) + "\\fR";
        if (o.repeatable) m += " \\&...";
        m += "\n";
        if (!o.description.empty()) m += roff_line(o.description) + "\n";
    }
}

// The paragraph of `text` that starts with `head` ("Examples:"), without it.
std::string paragraph(const std::string& text, std::string_view head, std::string* rest) {
    std::string found;
    std::string others;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find("\n\n", start);
        std::string p = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (found.empty() && p.rfind(head, 0) == 0) found = p.substr(p.find('\n') == std::string::npos ? p.size() : p.find('\n') + 1);
        else others += (others.empty() ? "" : "\n\n") + p;
        if (end == std::string::npos) break;
        start = end + 2;
    }
    if (rest) *rest = others;
    return found;
}

// The .pts directives, one entry each, from the reader's help table.
void man_directives(std::string& m) {
    m += ".SH \"CONTROL-POINT FILES\"\n";
    man_text(m, "A .pts file is UTF-8 text, one item per line: a point (x y, separated by blanks or one comma; "
                "some bases take a third or fourth column) or a directive (a word and its values, case-insensitive). "
                "# starts a comment. Directives before the first point are the file's defaults; after a curve line "
                "they apply to that curve; after a curve's first point they are an error. --basis, --tension, "
                "--closed/--open, --ends and --tolerance override both.");
    m += ".PP\nThe directives:\n";
    for (const formats::PtsDirectiveHelp& d : formats::pts_directive_help())
        m += ".TP\n\\fB" + roff(d.name) + "\\fR \\fI" + roff(d.values) + "\\fR\n" + roff_line(d.meaning) + "\n";
}

// Where the reference is: the documents installed with the man page.
void man_documentation(std::string& m) {
    m += ".PP\nThe reference, one file per subject, is installed in \\fI" + roff(SPLICE_DOC_DIR) +
         "\\fR: README.md, and under docs/ pts.md (the control-point format), bases.md, svg\\-input.md, "
         "convert.md, render.md, compare.md, golden.md (the golden manifest format), analysis.md (sample, info, "
         "flatten, distance), fit.md, offset.md, batch.md (many inputs, depfiles, Makefiles), json.md (the JSON "
         "schemas), reliability.md (errors, exit statuses, limits, signals) and install.md.\n";
}

// The exit statuses, from the constants the commands exit with.
void man_exit_status(std::string& m) {
    m += ".SH EXIT STATUS\n";
    using namespace formats;
    const std::pair<int, const char*> statuses[] = {
        {kExitOk, "success"},
        {kExitDifferent, "compared and different: compare, distance \\-\\-max\\-distance, a golden case failed"},
        {kExitUsage, "usage error: an unknown command or option, a value out of range"},
        {kExitData, "the input data is invalid (the message names FILE:LINE:COL)"},
        {kExitNoInput, "an input file is missing or unreadable"},
        {kExitSoftware, "internal error (also: the graphics module cannot be loaded)"},
        {kExitCantCreate, "an output file cannot be created"},
        {kExitIo, "an I/O error while reading or writing"},
    };
    for (auto [code, what] : statuses) m += ".TP\n.B " + std::to_string(code) + "\n" + what + "\n";
}

std::string man_page(const Command& root) {
    std::string m;
    m += ".\\\" The splice(1) man page, generated by `splice --generate man` from the\n";
    m += ".\\\" options --help prints (cmd/generate.cpp): do not edit.\n";
    m += ".TH SPLICE 1 \"\" \"splice " SPLICE_VERSION "\" \"User Commands\"\n";
    std::string description;
    std::string examples = paragraph(root.description, "Examples:", &description);
    paragraph(std::string(description), "Exit status:", &description);  // the table below says it
    std::string name = first_sentence(description);
    if (name.rfind("splice ", 0) == 0) name.erase(0, 7);
    // The one-line summary without its parenthetical asides.
    for (std::size_t open; (open = name.find(" (")) != std::string::npos;) {
        std::size_t close = name.find(')', open);
        if (close == std::string::npos) break;
        name.erase(open, close + 1 - open);
    }
    m += ".SH NAME\nsplice \\- " + roff(name) + "\n";
    m += ".SH SYNOPSIS\n";
    each_command(root, [&](const Command& c) {
        if (c.subs.empty() || c.path.size() == 1) m += man_synopsis(c) + "\n.br\n";
    });
    m += ".SH DESCRIPTION\n";
    man_text(m, description);
    m += ".SH OPTIONS\n";
    man_options(m, root.options);
    std::vector<std::string> root_help;
    for (const Opt& o : root.options)
        if (o.help) root_help = option_words(o);
    m += ".SH COMMANDS\n";
    each_command(root, [&](const Command& c) {
        if (c.path.size() == 1) return;
        m += ".SS \"" + roff(c.joined(" ")) + "\"\n";
        m += man_synopsis(c) + "\n";
        // After a colon the footer repeats the first sentence whole (main.cpp).
        std::string lead = c.description;
        if (!lead.empty() && lead.back() == '.') lead.pop_back();
        if (c.footer.rfind(lead, 0) != 0 || lead.empty()) man_text(m, c.description);
        if (!c.footer.empty()) man_text(m, c.footer);
        bool listed = !c.positionals.empty();
        for (const Opt& o : c.options) listed = listed || !o.help || option_words(o) != root_help;
        if (listed) {
            m += ".PP\nArguments and options:\n";
            man_options(m, c.positionals);
            man_options(m, c.options, root_help);
        }
        if (!c.subs.empty()) {
            m += ".PP\nCommands:\n";
            for (const Command& s : c.subs) m += ".TP\n\\fB" + roff(s.path.back()) + "\\fR\n" + roff_line(first_sentence(s.description)) + "\n";
        }
    });
    man_directives(m);
    man_exit_status(m);
    if (!examples.empty()) {
        m += ".SH EXAMPLES\n";
        man_text(m, examples);
    }
    m += ".SH ENVIRONMENT\n";
    m += ".TP\n.B SOURCE_DATE_EPOCH\nThe creation date written into PDF and PostScript output; without it they carry no "
         "date, so output is reproducible.\n";
    m += ".TP\n.B SPLICE_GRAPHICS_MODULE\nThe directory to load the graphics modules from before the installed ones (a "
         "file's path means its directory).\n";
    m += ".SH FILES\n";
    m += ".TP\n.I " + roff(SPLICE_MODULE_DIR) +
         "/libsplice\\-*.so\nThe graphics modules, each loaded on first need: libsplice\\-cairo.so (Cairo; render of "
         "curves), libsplice\\-rsvg.so (librsvg; SVG input), libsplice\\-poppler.so (poppler; PDF input), "
         "libsplice\\-png.so (libpng; compare and golden). Each is looked for beside the binary, then at \\fI" +
         roff(SPLICE_MODULE_RELDIR) + "\\fR relative to the binary's directory, then here. "
         "\\fBsplice \\-\\-version\\fR names the ones found and the library versions in use.\n";
    m += ".SH SEE ALSO\n\\fBrsvg\\-convert\\fR(1), \\fBpkg\\-config\\fR(1)\n";
    man_documentation(m);
    return m;
}

// ---------------------------------------------------------------- bash

// Names (commands, options, choice values) go into shell strings unescaped:
// refuse one that would need quoting rather than write a broken script.
const std::vector<std::string>& plain(const std::vector<std::string>& words) {
    for (const std::string& w : words)
        for (char ch : w)
            if (ch == '\'' || ch == '"' || ch == '\\' || ch == '$' || ch == '`' || ch == ' ')
                throw Error(formats::kExitSoftware, "--generate: a name that needs quoting: " + w);
    return words;
}

std::string words_list(const std::vector<std::string>& words) { return join(plain(words), " "); }

// case alternatives, each double-quoted so that "-?" is not a pattern.
std::string case_pattern(const std::vector<std::string>& words) {
    std::string s;
    for (const std::string& w : plain(words)) s += (s.empty() ? "\"" : "|\"") + w + "\"";
    return s;
}

std::string bash_script(const Command& root) {
    std::string s;
    s += "# bash completion for splice; generated by `splice --generate bash` from the options --help\n";
    s += "# prints (cmd/generate.cpp): do not edit.\n\n";
    s += "_splice_words() { mapfile -t COMPREPLY < <(compgen -W \"$1\" -- \"$cur\"); }\n";
    s += "_splice_files() {\n    compopt -o filenames 2>/dev/null\n"
         "    mapfile -t -O \"${#COMPREPLY[@]}\" COMPREPLY < <(compgen -f -- \"$cur\")\n}\n\n";
    s += "_splice() {\n";
    s += "    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}\n";
    s += "    # --opt=value: COMP_WORDBREAKS splits at '='.\n";
    s += "    if [[ $cur == = ]]; then cur=; elif [[ $prev == = && $COMP_CWORD -ge 2 ]]; then prev=${COMP_WORDS[COMP_CWORD-2]}; fi\n";
    s += "    local path=splice skip= i w\n";
    s += "    COMPREPLY=()\n";
    s += "    for ((i = 1; i < COMP_CWORD; i++)); do\n";
    s += "        w=${COMP_WORDS[i]}\n";
    s += "        if [[ -n $skip ]]; then skip=; continue; fi\n";
    s += "        case \"$path/$w\" in\n";
    std::vector<std::string> descend, valued;
    each_command(root, [&](const Command& c) {
        for (const Command& sub : c.subs) descend.push_back(c.joined("/") + "/" + sub.path.back());
        for (const Opt& o : c.options)
            if (o.takes_value)
                for (const std::string& w : option_words(o)) valued.push_back(c.joined("/") + "/" + w);
    });
    if (!descend.empty()) s += "            " + case_pattern(descend) + ") path=$path/$w ;;\n";
    if (!valued.empty()) s += "            " + case_pattern(valued) + ") skip=1 ;;\n";
    s += "        esac\n    done\n";
    s += "    local opts= subs= files=\n";
    s += "    case $path in\n";
    each_command(root, [&](const Command& c) {
        s += "        " + c.joined("/") + ")\n";
        std::vector<std::string> opts, subs;
        for (const Opt& o : c.options)
            for (const std::string& w : option_words(o)) opts.push_back(w);
        for (const Command& sub : c.subs) subs.push_back(sub.path.back());
        s += "            opts=\"" + words_list(opts) + "\"\n";
        if (!subs.empty()) s += "            subs=\"" + words_list(subs) + "\"\n";
        bool files = false;
        for (const Opt& p : c.positionals) files = files || p.files();
        if (files) s += "            files=1\n";
        std::string values;
        for (const Opt& o : c.options) {
            if (!o.takes_value) continue;
            std::string pattern = case_pattern(option_words(o));
            if (!o.choices.empty()) values += "                " + pattern + ") _splice_words \"" + words_list(o.choices) + "\"; return ;;\n";
            else if (o.files()) values += "                " + pattern + ") _splice_files; return ;;\n";
            else values += "                " + pattern + ") return ;;  # " + o.type + "\n";
        }
        if (!values.empty()) s += "            case $prev in\n" + values + "            esac\n";
        s += "            ;;\n";
    });
    s += "    esac\n";
    s += "    if [[ $cur == -* ]]; then _splice_words \"$opts\"; return; fi\n";
    s += "    [[ -n $subs ]] && _splice_words \"$subs\"\n";
    s += "    [[ -n $files ]] && _splice_files\n";
    s += "    return 0\n}\n\ncomplete -F _splice splice\n";
    return s;
}

// ---------------------------------------------------------------- zsh

// Text inside a single-quoted zsh word, with `special` characters
// backslashed for _arguments (']' in a [description], ':' in a message or a
// _describe name).
std::string zsh_text(const std::string& d, std::string_view special = "[]\\") {
    std::string out;
    for (char ch : d) {
        if (ch == '\'') out += "'\\''";
        else if (special.find(ch) != std::string_view::npos) out += std::string("\\") + ch;
        else out += ch;
    }
    return out;
}
constexpr std::string_view kZshColon = ":\\";

std::string zsh_function(const Command& c) { return "_" + c.joined("_"); }

std::string zsh_action(const Opt& o) {
    if (!o.choices.empty()) return "(" + words_list(o.choices) + ")";
    if (o.files()) return "_files";
    return " ";
}

std::string zsh_script(const Command& root) {
    std::string s = "#compdef splice\n";
    s += "# zsh completion for splice; generated by `splice --generate zsh` from the options --help\n";
    s += "# prints (cmd/generate.cpp): do not edit.\n";
    std::vector<const Command*> all;
    each_command(root, [&](const Command& c) { all.push_back(&c); });
    for (auto it = all.rbegin(); it != all.rend(); ++it) {
        const Command& c = **it;
        s += "\n" + zsh_function(c) + "() {\n";
        if (!c.subs.empty()) s += "    local curcontext=$curcontext state line\n    typeset -A opt_args\n";
        s += "    _arguments -s -S" + std::string(c.subs.empty() ? "" : " -C") + " \\\n";
        for (const Opt& o : c.options) {
            std::vector<std::string> words = option_words(o);
            // Brace items quoted: an unquoted -? would be a glob.
            std::string names = words.size() == 1 ? words[0] : "{'" + join(words, "','") + "'}";
            std::string guard = o.help ? "'(- *)'" : o.repeatable ? "'*'" : words.size() > 1 ? "'(" + join(words, " ") + ")'" : "";
            std::string spec = guard + (words.size() == 1 ? "'" + names : names + "'") + "[" + zsh_text(o.description) + "]";
            // The message: the type as --help shows it; "value" over a list of choices.
            std::string message = o.type.empty() || !o.choices.empty() ? "value" : o.type;
            if (o.takes_value) spec += ":" + zsh_text(message, kZshColon) + ":" + zsh_action(o);
            s += "        " + spec + "' \\\n";
        }
        int n = 0;
        for (const Opt& p : c.positionals) {
            std::string at = p.repeatable ? "*" : std::to_string(++n);
            s += "        '" + at + ":" + zsh_text(p.name, kZshColon) + ":" + zsh_action(p) + "' \\\n";
        }
        if (!c.subs.empty()) s += "        '1: :->command' \\\n        '*:: :->argument' \\\n";
        s += "        && return\n";
        if (!c.subs.empty()) {
            s += "    case $state in\n        command)\n            local -a commands\n            commands=(\n";
            for (const Command& sub : c.subs)
                s += "                '" + zsh_text(sub.path.back(), kZshColon) + ":" + zsh_text(first_sentence(sub.description), "") + "'\n";
            s += "            )\n            _describe -t commands command commands ;;\n";
            s += "        argument)\n            case $words[1] in\n";
            for (const Command& sub : c.subs) s += "                " + sub.path.back() + ") " + zsh_function(sub) + " ;;\n";
            s += "            esac ;;\n    esac\n";
        }
        s += "}\n";
    }
    s += "\n_splice \"$@\"\n";
    return s;
}

// ---------------------------------------------------------------- fish

std::string fish_quote(const std::string& t) {
    std::string out = "'";
    for (char ch : t) {
        if (ch == '\'' || ch == '\\') out += '\\';
        out += ch;
    }
    return out + "'";
}

std::string fish_script(const Command& root) {
    std::string s;
    s += "# fish completion for splice; generated by `splice --generate fish` from the options --help\n";
    s += "# prints (cmd/generate.cpp): do not edit.\n\n";
    s += "complete -c splice -f\n\n";
    s += "# The command path typed so far (\"splice golden check\").\n";
    s += "function __splice_path\n    set -l words (commandline -opc)\n    set -e words[1]\n    set -l path splice\n";
    s += "    for w in $words\n        switch \"$path $w\"\n            case";
    each_command(root, [&](const Command& c) {
        for (const Command& sub : c.subs) s += " " + fish_quote(sub.joined(" "));
    });
    s += "\n                set path \"$path $w\"\n        end\n    end\n    echo $path\nend\n";
    each_command(root, [&](const Command& c) {
        std::string when = "complete -c splice -n " + fish_quote("test (__splice_path) = " + fish_quote(c.joined(" ")));
        s += "\n";
        for (const Command& sub : c.subs)
            s += when + " -a " + fish_quote(sub.path.back()) + " -d " + fish_quote(first_sentence(sub.description)) + "\n";
        for (const Opt& o : c.options) {
            std::string line = when;
            for (const std::string& sn : o.shorts) line += " -s " + fish_quote(sn);
            for (const std::string& ln : o.longs) line += " -l " + fish_quote(ln);
            if (!o.choices.empty()) line += " -x -a " + fish_quote(words_list(o.choices));
            else if (o.files()) line += " -r -F";
            else if (o.takes_value) line += " -x";
            s += line + " -d " + fish_quote(o.description) + "\n";
        }
        bool files = false;
        for (const Opt& p : c.positionals) files = files || p.files();
        if (files) s += when + " -F\n";
    });
    return s;
}

}  // namespace

int generate(CLI::App& app, const std::vector<std::string>& args) {
    if (args.empty() || args.size() > 2)
        throw Error(formats::kExitUsage, "--generate: expected man, bash, zsh or fish, then optionally a FILE");
    Command root = walk(app, {"splice"});
    const std::string& what = args[0];
    std::string text = what == "man"    ? man_page(root)
                       : what == "bash" ? bash_script(root)
                       : what == "zsh"  ? zsh_script(root)
                       : what == "fish" ? fish_script(root)
                                        : throw Error(formats::kExitUsage, "--generate: expected man, bash, zsh or fish, found " + what);
    formats::Output out(args.size() == 2 ? args[1] : "-", true);
    out.write(text);
    out.commit();
    return 0;
}

}  // namespace splice::cmd
