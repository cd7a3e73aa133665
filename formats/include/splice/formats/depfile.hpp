// Depfiles: make rules naming what each output was made from, as gcc -MD
// writes them, so that a Makefile with `-include out.d` rebuilds a figure
// when an input or a file it includes changes.
//
//   out/a.png: a.pts shared/style.pts
//   shared/style.pts:
//
// One rule per output; then, as gcc -MP does, an empty rule for every
// prerequisite that is not a command-line input (an included file), so that
// deleting one makes make rebuild instead of failing with "No rule to make
// target". Names are escaped for make: `$` as "$$"; a blank, `#`, `:` and the
// wildcards `*`, `?`, `[` (and `%` in a target) with a backslash, the
// backslashes before one (or before the blank or colon after the name)
// doubled. A name make cannot read back — one with a line break, `=`, `;` or
// `|` (GNU make 4.3 has no quoting for them) — cannot be written (Error 64).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace splice::formats {

struct DepRule {
    std::string target;
    std::vector<std::string> inputs;    // the command-line inputs ("-" is left out)
    std::vector<std::string> included;  // files they included
};

// `path` escaped for a make rule (`target`: before the colon, where `%`
// would make a pattern), followed by a blank or a colon; a name make cannot
// read back (see above) is a SettingError (64, depfile).
std::string make_escape(std::string_view path, bool target = false);

// The depfile text for `rules` (see above).
std::string depfile_text(const std::vector<DepRule>& rules);

// Writes depfile_text(rules) to `path`, atomically (formats/output).
void write_depfile(const std::string& path, const std::vector<DepRule>& rules);

}  // namespace splice::formats
