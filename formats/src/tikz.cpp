// TikZ output of a Scene (tikz.hpp): the Cairo drawer's mapping
// (draw_scene.cpp) from user units to the page, written as TeX instead of
// drawn, so both come from one Scene and one framing.
#include <splice/formats/tikz.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include <splice/formats/errors.hpp>
#include <splice/formats/number.hpp>

namespace splice::formats {
namespace {

// A number in bp with at most 3 decimals (1/1000 bp is 1/750 px at 96
// dpi), no trailing zeros, never "-0", never an exponent (TeX reads none).
std::string num(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
    std::string s(buf, r.ptr);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

// A number in [0, 1] for colours and opacities (4 decimals: 1/255 needs 3).
std::string unit_num(double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, std::clamp(v, 0.0, 1.0), std::chars_format::fixed, 4);
    std::string s(buf, r.ptr);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
}

// TeX's special characters in text mode.
std::string escape(const std::string& text) {
    std::string s;
    for (char ch : text) {
        switch (ch) {
        case '\\': s += "\\textbackslash{}"; break;
        case '{': s += "\\{"; break;
        case '}': s += "\\}"; break;
        case '#': s += "\\#"; break;
        case '$': s += "\\$"; break;
        case '%': s += "\\%"; break;
        case '&': s += "\\&"; break;
        case '_': s += "\\_"; break;
        case '^': s += "\\^{}"; break;
        case '~': s += "\\~{}"; break;
        case '<': s += "\\textless{}"; break;
        case '>': s += "\\textgreater{}"; break;
        case '\n': s += ' '; break;
        default: s += ch;
        }
    }
    return s;
}

// A tick label ("-0.5", "12", "1.25"): set in math mode, so its minus is
// the document's minus sign, not a hyphen (as matplotlib's pgf backend does).
bool is_number(const std::string& t) {
    std::size_t i = t.empty() || t[0] != '-' ? 0 : 1;
    if (i == t.size()) return false;
    bool digit = false;
    for (; i < t.size(); ++i) {
        if (t[i] >= '0' && t[i] <= '9') digit = true;
        else if (t[i] != '.') return false;
    }
    return digit;
}

constexpr std::size_t kChunk = 2000;     // segments per \path of a long stroke
constexpr std::size_t kOnePath = 12000;  // about what pdflatex's main memory holds in one path

class Writer {
public:
    Writer(const Scene& scene, const RenderTarget& t, const TikzOptions& o) : scene_(scene), t_(t), o_(o) {
        ux_ = 72.0 / t.dpi;
        uy_ = 72.0 / t.y_dpi();
        sx_ = t.canvas.scale;
        sy_ = t.canvas.scale_y;
        k_ = 1;  // the scene's lengths are px already (resolve_lengths, which render calls first)
        width_ = t.canvas.width * ux_;
        height_ = t.canvas.height * uy_;
    }

    std::string write() {
        std::string body;
        if (t_.background.a > 0)
            body += "\\fill[" + fill_style(t_.background) + "] (0,0) rectangle (" + num(width_) + "," + num(height_) + ");\n";
        for (const auto& it : scene_.items) {
            if (it.kind == SceneItem::Kind::text) text(it, body);
            else path(it, body);
        }
        std::string out;
        out += "% " + header_name() + " drawn by splice render -f tikz: " + num(width_) + " x " + num(height_) +
               " bp (" + std::to_string(t_.canvas.px_width) + " x " + std::to_string(t_.canvas.px_height) +
               " px at " + number_string(t_.dpi) + " dpi), as its PNG and PDF.\n";
        if (o_.document) {
            out += "% A whole document: pdflatex FILE.tex writes FILE.pdf, its page the picture's size.\n"
                   "\\documentclass{article}\n\\usepackage{tikz}\n\\begin{document}\n"
                   "\\setbox0=\\hbox{%\n";
        } else {
            out += "% For \\input in a LaTeX document that loads tikz (\\usepackage{tikz}); text is set in that\n"
                   "% document's font.\n";
        }
        out += "\\begin{tikzpicture}[x=1bp,y=1bp,line cap=round,line join=round]\n";
        for (const auto& [rgb, name] : colours_)
            out += "\\definecolor{" + name + "}{rgb}{" + unit_num(std::get<0>(rgb)) + "," + unit_num(std::get<1>(rgb)) +
                   "," + unit_num(std::get<2>(rgb)) + "}\n";
        const std::string page = "(0,0) rectangle (" + num(width_) + "," + num(height_) + ")";
        out += "\\useasboundingbox " + page + ";\n\\begin{scope}\n\\clip " + page + ";\n";
        out += body;
        out += "\\end{scope}\n\\end{tikzpicture}";
        if (o_.document) {
            out += "}%\n\\pdfpagewidth=" + num(width_) + "bp \\pdfpageheight=" + num(height_) +
                   "bp \\pdfhorigin=0pt \\pdfvorigin=0pt\n\\shipout\\box0\n\\end{document}\n";
        } else {
            out += "%\n";  // no space after the picture when it is \input inside a box or a paragraph
        }
        return out;
    }

private:
    std::string header_name() const {
        std::string n;
        for (char ch : o_.name) n += ch == '\n' || ch == '\r' ? ' ' : ch;
        return n;
    }

    // The picture's point (bp, y up) of a device point (px, y down).
    std::string point(double px, double py) const {
        double x = px * ux_, y = height_ - py * uy_;
        check(x);
        check(y);
        return "(" + num(x) + "," + num(y) + ")";
    }
    void check(double v) const {
        if (!(std::fabs(v) <= kTikzMaxBp))
            throw Error(kExitData, o_.name + ": cannot write TikZ: a point lands " + number_string(v, 6) +
                                       " bp from the picture's corner, beyond the largest length TeX holds (16383 pt); "
                                       "draw it smaller (-w, -h or -z)");
    }
    // User units → device px, as draw_scene.cpp's geometry matrix.
    void device(Vec2 p, double& x, double& y) const {
        const Frame& f = scene_.frame;
        x = (p.x - f.x) * sx_;
        y = scene_.y_up ? (f.y + f.height - p.y) * sy_ : (p.y - f.y) * sy_;
    }
    std::string user_point(const SceneItem& it, Vec2 p) const {
        double x, y;
        if (it.marker) {  // pen units around the device position of `at`, x right and y down
            device(it.at, x, y);
            return point(x + k_ * p.x, y + k_ * p.y);
        }
        device(p, x, y);
        return point(x, y);
    }

    std::string colour(const Color& c) {
        auto key = std::make_tuple(c.r, c.g, c.b);
        auto found = colours_.find(key);
        if (found != colours_.end()) return found->second;
        std::string name = "splice" + std::to_string(colours_.size());
        colours_.emplace(key, name);
        return name;
    }
    std::string fill_style(const Color& c) {
        std::string s = "fill=" + colour(c);
        if (c.a < 1) s += ",fill opacity=" + unit_num(c.a);
        return s;
    }

    void path(const SceneItem& it, std::string& out) {
        const bool fill = !it.fill.none, stroke = !it.stroke.none && it.stroke_width > 0;
        if (!fill && !stroke) return;
        std::string style;
        if (fill) style = fill_style(it.fill.color);
        if (stroke) {
            const double px = ux_;  // bp per device px along x (the pen is round: draw_scene.cpp)
            if (!style.empty()) style += ",";
            style += "draw=" + colour(it.stroke.color);
            if (it.stroke.color.a < 1) style += ",draw opacity=" + unit_num(it.stroke.color.a);
            style += ",line width=" + num(it.stroke_width * k_ * px) + "bp";
            if (!it.dash.empty()) {
                // An odd count repeats, as in SVG and Cairo.
                std::vector<double> d = it.dash;
                if (d.size() % 2) d.insert(d.end(), it.dash.begin(), it.dash.end());
                style += ",dash pattern=";
                for (std::size_t i = 0; i < d.size(); ++i)
                    style += std::string(i ? " " : "") + (i % 2 ? "off " : "on ") + num(d[i] * k_ * px) + "bp";
            }
        }
        // TeX keeps a whole path in its main memory (5 million words: about
        // 15,000 cubics): an opaque, solid, unfilled stroke is written as
        // paths of kChunk segments, which round caps join as round joins do.
        const bool split = !fill && it.dash.empty() && it.stroke.color.a >= 1;
        if (!split) {
            std::size_t n = 0;
            for (const auto& sp : it.subpaths) n += sp.segments.size();
            if (n > kOnePath)
                std::fprintf(stderr,
                             "splice: warning: %s: a filled, dashed or translucent curve of %zu segments is one TikZ path, "
                             "more than pdflatex's memory holds (about %zu; lualatex grows its memory)\n",
                             o_.name.c_str(), n, kOnePath);
        }
        const std::string open = "\\path[" + style + "] ";
        std::string geometry;
        std::size_t count = 0;
        for (const auto& sp : it.subpaths) {
            if (sp.segments.empty()) continue;
            geometry += (geometry.empty() ? "" : "\n  ") + user_point(it, sp.segments.front().c.p0);
            bool cut = false;  // a closed subpath cut in pieces ends at its start, capped, not by `cycle`
            for (const auto& s : sp.segments) {
                if (split && ++count % kChunk == 0) {
                    cut = true;
                    std::string from = user_point(it, s.c.p0);
                    out += open + geometry + ";\n";
                    geometry = from;
                }
                if (s.line) geometry += " -- " + user_point(it, s.c.p3);
                else
                    geometry += "\n  .. controls " + user_point(it, s.c.p1) + " and " + user_point(it, s.c.p2) + " .. " +
                                user_point(it, s.c.p3);
            }
            if (sp.closed && !cut) geometry += " -- cycle";
        }
        if (geometry.empty()) return;
        out += open + geometry + ";\n";
    }

    void text(const SceneItem& it, std::string& out) {
        if (it.text.empty()) return;
        double x, y;
        device(it.at, x, y);
        // As draw_scene.cpp: about the point moved by (dx, dy), turned by `angle`
        // counter-clockwise, the baseline `down` em below the point along the text's own down.
        using V = SceneItem::VAlign;
        const double em = it.font_size * k_, turn = it.angle * M_PI / 180;
        const double down = it.valign == V::top      ? 0.76 * em
                            : it.valign == V::middle ? 0.38 * em
                            : it.valign == V::bottom ? -0.24 * em
                                                     : 0;
        x += it.dx * k_ + down * std::sin(turn);
        y += it.dy * k_ + down * std::cos(turn);
        const double size = it.font_size * k_ * ux_;
        std::string anchor = it.align == 0 ? "base west" : it.align == 0.5 ? "base" : it.align == 1 ? "base east" : "";
        std::string body = is_number(it.text) ? "$" + it.text + "$" : escape(it.text);
        if (anchor.empty()) {  // another fraction of the width to the left of the point: measured by TeX
            anchor = "base west";
            body = "\\setbox0=\\hbox{" + body + "}\\hspace*{-" + unit_num(it.align) + "\\wd0}\\box0";
        }
        std::string style = "anchor=" + anchor + ",inner sep=0pt,outer sep=0pt,text=" + colour(it.color);
        if (it.color.a < 1) style += ",text opacity=" + unit_num(it.color.a);
        if (it.angle != 0) style += ",rotate=" + num(it.angle);  // about the anchor
        style += ",font=\\fontsize{" + num(size) + "bp}{" + num(1.2 * size) + "bp}\\selectfont";
        out += "\\node[" + style + "] at " + point(x, y) + " {" + body + "};\n";
    }

    const Scene& scene_;
    const RenderTarget& t_;
    const TikzOptions& o_;
    double ux_ = 1, uy_ = 1, sx_ = 1, sy_ = 1, k_ = 1, width_ = 0, height_ = 0;
    std::map<std::tuple<double, double, double>, std::string> colours_;
};

}  // namespace

std::string write_tikz(const Scene& scene, const RenderTarget& target, const TikzOptions& options) {
    return Writer(scene, target, options).write();
}

}  // namespace splice::formats
