// The control-point text format (.pts): reader and converter driver.
//
// read_pts() reads a .pts input line by line, applies the file's directives,
// the curve's directives and the command line's overrides, runs each curve
// through its basis converter and hands the results to a CurveHandler as it
// goes: one curve's segments stream through without the file being held in
// memory (closed curves and global bases keep their own points).
//
// Grammar (one item per line; `#` starts a comment; blank lines ignored;
// UTF-8, LF or CRLF, optional BOM):
//   point     := number sep number [sep number …]    sep := spaces/tabs, or one comma
//   directive := word [argument …]
//   curve     := "curve" [name …]
// Directives (each takes the values shown):
//   basis NAME · tension τ · degree p · closed [true|false] · ends interpolate|free|natural|clamped|not-a-knot
//   continuity c · bias b · alpha a · tolerance TOL · knots t0 t1 … · start-tangent dx dy · end-tangent dx dy
// A basis with a weight column (nurbs, rational-bezier) takes `x y` or `x y w`
// per line (w defaults to 1); hermite takes `x y dx dy`.
// Directives before the first point are file defaults; after a `curve` line
// they apply to that curve; a directive after a curve's first point is an
// error. Errors are Error(65) with "FILE:LINE:COL: message".
//
// Style directives (`splice render` draws with them, over its command-line
// defaults; `convert` writes them into its SVG as presentation attributes):
//   stroke COLOR|none   stroke-width W (> 0)   fill COLOR|none
//   dash L [L …] | dash none   (dash lengths ≥ 0, not all 0, in input units)
//   y-up [true|false]   (the whole figure's y grows upwards; before the first curve;
//                        render draws it like --y-up, convert's SVG flips y)
// Colors as in color.hpp (#rgb, #rrggbb, #rrggbbaa, CSS names).
//
// `include FILE` (anywhere, the rest of the line is the name) reads FILE's
// lines in place, as if written there. FILE is relative to the including
// file's directory; for standard input (or in-memory input), to the current
// directory. Only where include_files.hpp allows: inside the input's folder,
// the working directory or a PtsOptions::include_path folder, links
// resolved; never /proc or /sys; UTF-8 text without NUL bytes; the included
// bytes of one input bounded (an include bomb fails at once). Located errors
// (65) at the include line: forbidden by PtsOptions, outside the allowed
// folders (the message names --include-path and quotes nothing of the
// file), nested deeper than 16 files, missing or unreadable, a directory, a
// device, FIFO or socket (refused before opening, so nothing blocks), a
// symbolic link loop, a file already being read (a cycle), past the bound.
// Errors inside an included file are located there, with "(included from
// F:L)" naming the nearest file that included it.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <splice/formats/curve_handler.hpp>
#include <splice/formats/input.hpp>

namespace splice::formats {

class IncludeFiles;  // include_files.hpp

struct PtsOptions {
    bool includes = true;  // false: `include` is an error (fuzzing, untrusted text)
    // When set, receives the path of every included file, in reading order
    // (as opened: relative to the current directory unless absolute).
    // Every included file is recorded here and nowhere else: depfiles (and
    // any check of what a run read) take this list.
    std::vector<std::string>* dependencies = nullptr;
    // Folders an include may read besides the input's and the working
    // directory (--include-path).
    std::vector<std::string> include_path;
    // The file system includes are read from (null: the real one); tests
    // and the include_files fuzz target pass a FakeFiles.
    const IncludeFiles* files = nullptr;
    // The file the command is writing (-o), when there is one, and the others
    // it writes (--depfile): an include naming one of them is refused (64),
    // as the input itself is, so no output can overwrite a file it is made
    // from.
    std::string output;
    std::vector<std::string> also_written;
};

// Throws Error: 65 for bad data, 64 for a bad override (an unknown basis: a
// SettingError for basis), 66/74 for reading.
void read_pts(LineReader& in, const Overrides& overrides, CurveHandler& handler, const PtsOptions& options = {});

// The directives the reader knows, in the order of its table, each with the
// values it takes and what it means in one line (the man page lists them;
// docs/pts.md says more). unit_pts_reader checks that the names are the
// reader's own, in the same order.
struct PtsDirectiveHelp {
    std::string_view name, values, meaning;
};
std::span<const PtsDirectiveHelp> pts_directive_help();
std::vector<std::string_view> pts_directive_names();

// Parses one .pts number token exactly as the reader does: a finite decimal
// (`.5`, `5.`, `+1e1`); nullopt for anything else (NaN, inf, hex, junk, 1e400).
std::optional<double> parse_number(std::string_view token);

}  // namespace splice::formats
