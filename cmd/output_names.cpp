#include "output_names.hpp"

#include <cstdio>

#include <splice/ascii.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/input.hpp>

namespace splice::cmd {

using namespace splice::formats;

namespace {

// Extensions that name a format somebody will expect to find in the file:
// splice's own and the usual pictures. Writing another format under one of
// these names is a mistake; other extensions (.dat, .out) are the user's.
// (.pts is not among them: splice reads it, and `convert c.pts -o c.pts` is
// the refusal to overwrite the input, 73.)
constexpr std::string_view kKnownExtensions[] = {
    ".svg", ".json", ".csv", ".txt", ".bezier", ".path", ".d", ".png", ".pdf", ".ps", ".eps",
    ".tex", ".pgf", ".jpg", ".jpeg", ".gif", ".webp", ".tif", ".tiff", ".bmp", ".avif", ".heic", ".html", ".xml"};

bool known(std::string_view ext) {
    for (std::string_view k : kKnownExtensions)
        if (k == ext) return true;
    return false;
}

// "svg, path, bezier or json"
std::string names(const OutputNameRules& r) {
    std::string s;
    for (std::size_t i = 0; i < r.formats.size(); ++i)
        s += std::string(i == 0 ? "" : i + 1 == r.formats.size() ? " or " : ", ") + std::string(r.formats[i].name);
    return s;
}

}  // namespace

std::string output_extension(std::string_view path) {
    if (path == "-") return "";
    std::size_t slash = path.rfind('/');
    std::string_view base = slash == std::string_view::npos ? path : path.substr(slash + 1);
    std::size_t dot = base.rfind('.');
    if (dot == std::string_view::npos || dot == 0) return "";
    return ascii_lower(base.substr(dot));
}

std::optional<std::string_view> format_for_name(const OutputNameRules& rules, std::string_view path) {
    std::string ext = output_extension(path);
    if (ext.empty()) return std::nullopt;
    for (const auto& f : rules.formats)
        for (std::string_view e : f.extensions)
            if (e == ext) return f.name;
    return std::nullopt;
}

void check_output_name(const OutputNameRules& rules, const std::string& path, std::string_view chosen, bool named) {
    std::string ext = output_extension(path);
    if (ext.empty() || path.rfind("/dev/", 0) == 0) return;
    for (const auto& f : rules.formats)
        for (std::string_view e : f.extensions)
            if (e == ext) {
                if (f.name == chosen) return;
                // Several formats may share an extension (.txt): any of them is the name's.
                for (const auto& g : rules.formats)
                    if (g.name == chosen)
                        for (std::string_view ge : g.extensions)
                            if (ge == ext) return;
                std::fprintf(stderr, "splice: warning: %s: writing %s into a %s name (that is %s)\n",
                             display_name(path).c_str(), std::string(chosen).c_str(), ext.c_str(),
                             std::string(f.name).c_str());
                return;
            }
    if (!known(ext) && (!rules.binary || named)) return;
    throw Error(kExitUsage, display_name(path) + ": " + std::string(rules.command) + " writes " + names(rules) +
                                ", not " + ext.substr(1) + (rules.hint.empty() ? "" : "; " + std::string(rules.hint)));
}

std::string chosen_output_format(const OutputNameRules& rules, const std::string& to, const std::string& path,
                                 std::string_view fallback) {
    return !to.empty() ? to : std::string(format_for_name(rules, path).value_or(fallback));
}

std::string choose_output_format(const OutputNameRules& rules, const std::string& to, const std::string& path,
                                 std::string_view fallback) {
    std::string chosen = chosen_output_format(rules, to, path, fallback);
    check_output_name(rules, path, chosen, !to.empty());
    return chosen;
}

const OutputNameRules kConvertOutputs{
    "convert",
    {{"svg", {".svg"}}, {"path", {".path", ".d"}}, {"bezier", {".bezier", ".txt"}}, {"json", {".json"}},
     {"css", {".css"}}, {"smil", {".svg", ".smil"}}, {"waapi", {".json"}}},
    false,
    "to draw the curves as PNG or PDF: splice render"};

const OutputNameRules kFitOutputs{
    "fit",
    {{"svg", {".svg"}}, {"path", {".path", ".d"}}, {"bezier", {".bezier", ".txt"}}, {"json", {".json"}}, {"pts", {".pts"}}},
    false,
    "to draw the fit as PNG or PDF: splice render"};

const OutputNameRules kOffsetOutputs{
    "offset",
    {{"svg", {".svg"}}, {"path", {".path", ".d"}}, {"bezier", {".bezier", ".txt"}}, {"json", {".json"}}},
    false,
    "to draw the offset as PNG or PDF: splice render"};

const OutputNameRules kSampleOutputs{
    "sample", {{"text", {".txt"}}, {"csv", {".csv"}}, {"json", {".json"}}}, false, ""};

const OutputNameRules kFlattenOutputs{
    "flatten",
    {{"text", {".txt"}}, {"svg", {".svg"}}, {"json", {".json"}}, {"info", {".txt"}}},
    false,
    "to draw the polylines: --to svg, then splice render"};

const OutputNameRules kInfoOutputs{"info", {{"text", {".txt"}}, {"json", {".json"}}}, false, ""};

const OutputNameRules kRenderOutputs{
    "render",
    {{"png", {".png"}}, {"pdf", {".pdf"}}, {"ps", {".ps"}}, {"eps", {".eps"}}, {"svg", {".svg"}}, {"tikz", {".tex", ".pgf"}}},
    true,
    ""};

const OutputNameRules kCompareDiffOutputs{"compare --diff", {{"png", {".png"}}}, true, ""};

}  // namespace splice::cmd
