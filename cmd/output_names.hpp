// Output formats and names: every command that takes -o chooses what it
// writes here, and checks the name against it, so that `convert -o x.png`
// (SVG text in a .png name) or `render -o x.jpg` is refused in the same words
// everywhere, and `--to csv -o x.json` warns. Commands with one fixed format
// or a --to default (sample, flatten, info) check only; convert, fit, offset
// and render choose with choose_output_format; compare checks its diff image.
// Extensions compare case-insensitively (x.SVG is SVG).
//
// The rule, for an output NAME that is not "-" and has an extension:
//   - an extension of the format about to be written: fine;
//   - an extension of another format the command writes: a warning,
//     "NAME: writing csv into a .json name (that is json)" (a command that
//     follows the extension, as convert does without --to, never meets it);
//   - an extension of a format splice knows (svg, json, csv, png, pdf, …) or
//     of a common picture format (jpg, gif, webp, tiff, …) that the command
//     does not write: usage error (64) naming what the command writes, and the
//     rules' hint (e.g. "to draw it as PNG or PDF: splice render");
//   - any other extension: fine for text commands (a table in data.dat), and
//     for binary ones (`binary`) when --to named the format; otherwise a
//     usage error.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace splice::cmd {

struct WrittenFormat {
    std::string_view name;                    // as --to says it: "svg", "png", "text"
    std::vector<std::string_view> extensions;  // lower case, with the dot: ".svg"
};

struct OutputNameRules {
    std::string_view command;            // "convert", "compare --diff"
    std::vector<WrittenFormat> formats;  // what it writes
    bool binary = false;                 // unknown extensions are errors too
    std::string_view hint;               // appended to the error ("" for none)
};

// The lower-case extension of the last path component, with its dot (".png"),
// or "" (none, a dot file, or "-").
std::string output_extension(std::string_view path);

// The format whose extension `path` has among the command's, if any.
std::optional<std::string_view> format_for_name(const OutputNameRules& rules, std::string_view path);

// Applies the rule above: throws Error(64), or prints "splice: warning: …" on
// stderr, or returns. `chosen` is the format about to be written; `named`:
// the user named it (--to).
void check_output_name(const OutputNameRules& rules, const std::string& path, std::string_view chosen,
                       bool named = false);

// The format a command writes: `to` (its --to, "" when not given), else the
// one `path`'s extension names among the command's, else `fallback`; then
// checked with check_output_name. The one choice of convert, fit, offset and
// render.
std::string choose_output_format(const OutputNameRules& rules, const std::string& to, const std::string& path,
                                 std::string_view fallback);
// The same choice, unchecked (no warning, no error).
std::string chosen_output_format(const OutputNameRules& rules, const std::string& to, const std::string& path,
                                 std::string_view fallback);

// The rules of every command that takes -o, and of compare's diff image.
extern const OutputNameRules kConvertOutputs, kFitOutputs, kOffsetOutputs, kSampleOutputs, kFlattenOutputs, kInfoOutputs,
    kRenderOutputs, kCompareDiffOutputs;

}  // namespace splice::cmd
