// render -f tikz through the real binary, compiled for real: pdflatex
// (Debian's texlive-latex-base and texlive-pictures) sets the picture, splice
// rasterises the page with poppler, and the pixels are compared with
// splice's own PNG of the same figure at the same size; text aside (each
// node's box is left out, and pdftotext finds the labels on the page).
#include <doctest/doctest.h>

#include <cmath>
#include <regex>

#include "support.hpp"

namespace {

const std::string kSrc = SPLICE_SOURCE_DIR;
const std::string kDemo = kSrc + "/examples/demo.pts";

using test::sh;

// The picture in the smallest document, as a user \input's it: article,
// tikz, the page exactly the picture's box.
const std::string kWrapper =
    "\\documentclass{article}\n\\usepackage{tikz}\n\\begin{document}\n"
    "\\setbox0=\\hbox{\\input{fig.tex}}\n"
    "\\pdfpagewidth=\\wd0 \\pdfpageheight=\\ht0 \\pdfhorigin=0pt \\pdfvorigin=0pt\n"
    "\\shipout\\box0\n\\end{document}\n";

// pdflatex DIR/NAME.tex → DIR/NAME.pdf; the log on failure.
void pdflatex(const test::TempDir& dir, const std::string& name) {
    REQUIRE_MESSAGE(sh("command -v pdflatex >/dev/null") == 0,
                    "pdflatex is needed (Debian: texlive-latex-base texlive-pictures; make deps installs them)");
    int st = sh("cd '" + dir.path() + "' && pdflatex -interaction=nonstopmode -halt-on-error -no-shell-escape '" + name +
                ".tex' > latex.out 2>&1");
    if (st != 0) MESSAGE(test::slurp(dir.file("latex.out")));
    REQUIRE(st == 0);
}

struct Node {
    double x, y, size;  // bp, y up; font size in bp
    std::string anchor, body;
    bool turned = false;  // rotate=
};

std::vector<Node> nodes_of(const std::string& tex) {
    std::vector<Node> out;
    static const std::regex re(R"(\\node\[anchor=([a-z ]+),[^\n]*\\fontsize\{([0-9.]+)bp\}[^\n]*\] at \(([-0-9.]+),([-0-9.]+)\) \{([^\n]*)\};)");
    for (auto it = std::sregex_iterator(tex.begin(), tex.end(), re); it != std::sregex_iterator(); ++it)
        out.push_back({std::stod((*it)[3]), std::stod((*it)[4]), std::stod((*it)[2]), (*it)[1], (*it)[5],
                       it->str().find(",rotate=") != std::string::npos});
    return out;
}

// --ignore X,Y,W,H (px at 96 dpi) around each node of a picture `height` px tall:
// its width at most 0.75 em a character (DejaVu's digits 0.64, Computer Modern's 0.5).
std::vector<std::string> text_masks(const std::vector<Node>& nodes, double height_px) {
    std::vector<std::string> args;
    const double px = 96.0 / 72;
    for (const auto& n : nodes) {
        double s = n.size * px, w = 0.75 * s * static_cast<double>(n.body.size()) + 4;
        double x = n.x * px - (n.anchor == "base" ? w / 2 : n.anchor == "base east" ? w - 2 : 2);
        double base = height_px - n.y * px, top = base - 1.05 * s - 2, h = 1.45 * s + 4;
        if (n.turned) {  // any angle: the square the text turns in, about its anchor
            x = n.x * px - w;
            top = base - w;
            h = w = 2 * w;
        }
        if (x < 0) w += x, x = 0;
        if (top < 0) h += top, top = 0;
        args.push_back("--ignore");
        args.push_back(std::to_string(int(std::floor(x))) + "," + std::to_string(int(std::floor(top))) + "," +
                       std::to_string(int(std::ceil(w))) + "," + std::to_string(int(std::ceil(h))));
    }
    return args;
}

// "different: 1307 pixels differ (…)": the count.
long differing(const test::Run& r) {
    std::size_t at = r.out.find(" pixels differ");
    if (at == std::string::npos) return -1;
    std::size_t start = r.out.rfind(' ', at - 1);
    return std::stol(r.out.substr(start + 1, at - start - 1));
}

struct Outcome {
    test::Run against_png, against_pdf;  // compare's runs
    long png_pdf = -1;  // pixels splice's own PDF, rasterised alike, differs from its PNG in
};

// The figure as TikZ set by pdflatex and rasterised at the PNG's size
// (`splice render page.pdf`, poppler), compared with splice's PNG of the same
// figure, and with splice's own PDF of it rasterised alike; with `masks`,
// each text node's box is left out.
Outcome tikz_against_png(const test::TempDir& dir, const std::vector<std::string>& opt, std::string& tex,
                         bool masks = false) {
    auto render = [&](const std::string& out) {
        std::vector<std::string> a{"render", kDemo, "-o", dir.file(out)};
        a.insert(a.end(), opt.begin(), opt.end());
        auto r = test::run(a);
        REQUIRE_MESSAGE(r.status == 0, r.err);
    };
    render("fig.tex");
    render("fig.png");
    render("cairo.pdf");
    tex = test::slurp(dir.file("fig.tex"));
    dir.write("page.tex", kWrapper);
    pdflatex(dir, "page");
    test::Size s = test::png_size(dir.file("fig.png"));
    for (const char* pdf : {"page", "cairo"})
        REQUIRE(test::run({"render", dir.file(std::string(pdf) + ".pdf"), "-o", dir.file(std::string(pdf) + ".png"), "-w",
                           std::to_string(s.w), "-h", std::to_string(s.h)})
                    .status == 0);
    std::vector<std::string> mask;
    if (masks) mask = text_masks(nodes_of(tex), s.h);
    auto compare = [&](const std::string& a, const std::string& b, const std::string& ratio) {
        std::vector<std::string> c{"compare", dir.file(a), dir.file(b), "--threshold", "0.1", "--max-diff-ratio", ratio};
        c.insert(c.end(), mask.begin(), mask.end());
        return test::run(c);
    };
    Outcome o;
    // The PDF round trip (poppler against Cairo's image surface) moves edge pixels by itself
    // (about 1.5 % of a line figure's at threshold 0.1): the TikZ page may differ from the
    // PNG by no more than 3 % of the pixels, and by no more than splice's own PDF does plus 0.1 %.
    o.against_png = compare("page.png", "fig.png", "0.03");
    o.png_pdf = differing(compare("cairo.png", "fig.png", "1"));
    // Against splice's own PDF, rasterised the same way (line figures: the same picture within 0.1 %).
    o.against_pdf = compare("page.png", "cairo.png", "0.001");
    long n = differing(o.against_png);
    MESSAGE("TikZ page vs PNG: " << n << " px; Cairo PDF vs PNG: " << o.png_pdf << " px; TikZ vs Cairo PDF: "
                                 << o.against_pdf.out);
    CHECK(n >= 0);
    CHECK(o.png_pdf >= 0);
    CHECK(n <= o.png_pdf + static_cast<long>(0.001 * s.w * s.h));
    return o;
}

}  // namespace

TEST_CASE("tikz: a figure without text, set by pdflatex, is splice's PNG") {
    test::TempDir dir;
    // Markers (dots, joint squares), a dashed polygon, colours; uniform, stretched and y-up frames.
    for (std::vector<std::string> opt : {std::vector<std::string>{"-w", "400", "--show", "points,polygon,joints"},
                                         {"-w", "300", "-h", "220", "--y-up", "--show", "points,hull,tangents"},
                                         {"-w", "360", "--stroke", "steelblue", "--stroke-width", "3", "--dash", "9,4",
                                          "-b", "#fffbe6"}}) {
        std::string tex, shown;
        for (const auto& o : opt) shown += o + " ";
        auto r = tikz_against_png(dir, opt, tex);
        CHECK_MESSAGE(r.against_png.status == 0, shown << ": " << r.against_png.out << r.against_png.err);
        CHECK_MESSAGE(r.against_pdf.status == 0, shown << ": " << r.against_pdf.out << r.against_pdf.err);
        CHECK(tex.find("\\begin{tikzpicture}") != std::string::npos);
        CHECK(tex.find(".. controls (") != std::string::npos);  // curves stay cubics
        CHECK(tex.find("\\node") == std::string::npos);
        CHECK(tex.find("\\documentclass") == std::string::npos);  // the picture alone, for \input
    }
}

TEST_CASE("tikz: a plot's labels are TeX nodes, the rest is splice's PNG") {
    test::TempDir dir;
    std::string tex;
    auto r = tikz_against_png(dir, {"-w", "480", "-h", "320", "--show", "axes,grid,points,labels"}, tex, true);
    CHECK_MESSAGE(r.against_png.status == 0, r.against_png.out << r.against_png.err);
    // Text aside, the plot is the PNG within 0.1 % (its grid lines closer to the PNG than
    // Cairo's own PDF's, which poppler snaps: issue 20's PDF round trip).
    long n = differing(r.against_png), pixels = 480 * 320;
    CHECK(n >= 0);
    CHECK(n <= pixels / 1000);
    auto nodes = nodes_of(tex);
    REQUIRE(nodes.size() > 8);
    // Set by TeX in the document's font: the page's text holds each label.
    REQUIRE(sh("pdftotext '" + dir.file("page.pdf") + "' '" + dir.file("page.txt") + "'") == 0);
    std::string text = test::slurp(dir.file("page.txt"));
    for (const auto& node : nodes) {
        std::string label = node.body;
        if (label.front() == '$') label = label.substr(1, label.size() - 2);
        if (label.front() == '-') label = "\u2212" + label.substr(1);  // math minus
        CHECK_MESSAGE(text.find(label) != std::string::npos, label);
    }
    CHECK(tex.find("{P0}") != std::string::npos);  // --show labels: the points' names
    // Unmasked, the labels differ (DejaVu against the document's font): the masks are what lets it pass.
    CHECK(test::png_size(dir.file("fig.png")).w == 480);
    long unmasked = differing(test::run({"compare", dir.file("page.png"), dir.file("fig.png"), "--threshold", "0.1"}));
    MESSAGE("unmasked: " << unmasked << " px");
    CHECK(unmasked > n + 500);
}

TEST_CASE("tikz: --tikz-document compiles alone, its page the PDF's size") {
    test::TempDir dir;
    REQUIRE(test::run({"render", kDemo, "-f", "tikz", "--tikz-document", "-o", dir.file("alone.tex"), "-w", "300"}).status ==
            0);
    REQUIRE(test::run({"render", kDemo, "-o", dir.file("cairo.pdf"), "-w", "300"}).status == 0);
    pdflatex(dir, "alone");
    auto page = [&](const std::string& pdf) {
        REQUIRE(sh("pdfinfo '" + pdf + "' | grep 'Page size' > '" + dir.file("size.txt") + "'") == 0);
        return test::slurp(dir.file("size.txt"));
    };
    std::string a = page(dir.file("alone.pdf")), b = page(dir.file("cairo.pdf"));
    double aw = 0, ah = 0, bw = 0, bh = 0;
    REQUIRE(std::sscanf(a.c_str(), "Page size: %lf x %lf", &aw, &ah) == 2);
    REQUIRE(std::sscanf(b.c_str(), "Page size: %lf x %lf", &bw, &bh) == 2);
    CHECK(std::fabs(aw - bw) < 0.01);
    CHECK(std::fabs(ah - bh) < 0.01);
    CHECK(std::fabs(aw - 225) < 0.01);  // 300 px at 96 dpi
}

TEST_CASE("tikz: names, formats and refusals") {
    test::TempDir dir;
    for (const char* name : {"a.tex", "a.pgf", "a.TEX"}) {
        REQUIRE(test::run({"render", kDemo, "-o", dir.file(name)}).status == 0);
        CHECK(test::slurp(dir.file(name)).find("\\begin{tikzpicture}") != std::string::npos);
    }
    auto r = test::run({"render", kDemo, "-f", "TikZ"});  // stdout, any case
    CHECK(r.status == 0);
    CHECK(r.out.find("\\end{tikzpicture}") != std::string::npos);
    // -o DIR/ with -f tikz: DIR/NAME.tex
    REQUIRE(test::run({"render", kDemo, "-f", "tikz", "-o", dir.file("out") + "/"}).status == 0);
    CHECK(test::slurp(dir.file("out/demo.tex")).find("tikzpicture") != std::string::npos);
    // SVG input is drawn by librsvg: no TikZ of it, and nothing written.
    std::string svg = dir.write("f.svg", "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'/>");
    r = test::run({"render", svg, "-o", dir.file("f.tex")});
    CHECK(r.status == 64);
    CHECK(test::one_line_error(r));
    CHECK(r.err.find("TikZ is written from control points") != std::string::npos);
    CHECK(test::slurp(dir.file("f.tex")).empty());
    r = test::run({"render", kDemo, "--tikz-document", "-o", dir.file("x.png")});
    CHECK(r.status == 64);
    CHECK(r.err.find("--tikz-document applies to TikZ output") != std::string::npos);
    // convert writes no TikZ: a .tex name is refused there, pointing at render.
    r = test::run({"convert", kDemo, "-o", dir.file("c.tex")});
    CHECK(r.status == 64);
    CHECK(r.err.find("splice render") != std::string::npos);
    // A picture too large for TeX's lengths is refused before anything is written.
    r = test::run({"render", kDemo, "-o", dir.file("huge.tex"), "-w", "30000"});
    CHECK(r.status == 65);
    CHECK(test::one_line_error(r));
    CHECK(r.err.find("beyond the largest length TeX holds") != std::string::npos);
    CHECK(test::slurp(dir.file("huge.tex")).empty());
}

TEST_CASE("tikz: titles, axis titles, a legend and free text (the figure's texts) are nodes too") {
    test::TempDir dir;
    std::string tex;
    std::string pts = dir.write("titled.pts", "title \"Waves & #1\"\nxlabel t (s)\nylabel amplitude\nlegend\n"
                                             "curve sine\n0 0\n1 1\n2 0\n3 -1\n4 0\n"
                                             "curve cosine\n0 1\n1 0\n2 -1\n3 0\n4 1\n"
                                             "text 2 0 \"peak_1\" north-west\n");
    auto render = [&](const std::string& out) {
        auto r = test::run({"render", pts, "-o", dir.file(out), "-w", "400", "-h", "300", "--show", "axes,legend"});
        REQUIRE_MESSAGE(r.status == 0, r.err);
    };
    render("fig.tex");
    render("fig.png");
    tex = test::slurp(dir.file("fig.tex"));
    CHECK(tex.find("{Waves \\& \\#1}") != std::string::npos);  // TeX's specials escaped
    CHECK(tex.find("{peak\\_1}") != std::string::npos);
    CHECK(tex.find(",rotate=90") != std::string::npos);          // the y title, upright
    CHECK(tex.find("{sine}") != std::string::npos);               // the legend's entries
    dir.write("page.tex", kWrapper);
    pdflatex(dir, "page");
    REQUIRE(test::run({"render", dir.file("page.pdf"), "-o", dir.file("page.png"), "-w", "400", "-h", "300"}).status == 0);
    REQUIRE(sh("pdftotext '" + dir.file("page.pdf") + "' '" + dir.file("page.txt") + "'") == 0);
    std::string text = test::slurp(dir.file("page.txt"));
    // (OT1's \_ is a rule, not a glyph: the note reads "peak 1" to pdftotext.)
    for (std::string t : {"Waves & #1", "t (s)", "amplitude", "sine", "cosine", "peak"})
        CHECK_MESSAGE(text.find(t) != std::string::npos, t);
    std::vector<std::string> c{"compare", dir.file("page.png"), dir.file("fig.png"), "--threshold", "0.1"};
    for (const auto& m : text_masks(nodes_of(tex), 300)) c.push_back(m);
    auto r = test::run(c);
    long n = differing(r);
    MESSAGE("titled figure, text masked: " << r.out);
    CHECK(n >= 0);
    CHECK(n <= 400 * 300 / 100);  // the paths (legend box and samples, curves, axes) as the PNG's within 1 %
}
