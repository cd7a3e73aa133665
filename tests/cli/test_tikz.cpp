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
};

std::vector<Node> nodes_of(const std::string& tex) {
    std::vector<Node> out;
    static const std::regex re(R"(\\node\[anchor=([a-z ]+),[^\n]*\\fontsize\{([0-9.]+)bp\}[^\n]*\] at \(([-0-9.]+),([-0-9.]+)\) \{([^\n]*)\};)");
    for (auto it = std::sregex_iterator(tex.begin(), tex.end(), re); it != std::sregex_iterator(); ++it)
        out.push_back({std::stod((*it)[3]), std::stod((*it)[4]), std::stod((*it)[2]), (*it)[1], (*it)[5]});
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
        double base = height_px - n.y * px;
        args.push_back("--ignore");
        args.push_back(std::to_string(int(std::floor(x))) + "," + std::to_string(int(std::floor(base - 1.05 * s - 2))) + "," +
                       std::to_string(int(std::ceil(w))) + "," + std::to_string(int(std::ceil(1.45 * s + 4))));
    }
    return args;
}

// The figure as TikZ set by pdflatex and rasterised at the PNG's size, and
// as splice's PNG: the compare run (with `extra` arguments).
test::Run tikz_against_png(const test::TempDir& dir, const std::vector<std::string>& opt, std::string& tex,
                           bool masks = false) {
    std::vector<std::string> a{"render", kDemo, "-o", dir.file("fig.tex")}, b{"render", kDemo, "-o", dir.file("fig.png")};
    a.insert(a.end(), opt.begin(), opt.end());
    b.insert(b.end(), opt.begin(), opt.end());
    auto ra = test::run(a);
    REQUIRE_MESSAGE(ra.status == 0, ra.err);
    REQUIRE(test::run(b).status == 0);
    tex = test::slurp(dir.file("fig.tex"));
    dir.write("page.tex", kWrapper);
    pdflatex(dir, "page");
    test::Size s = test::png_size(dir.file("fig.png"));
    REQUIRE(test::run({"render", dir.file("page.pdf"), "-o", dir.file("page.png"), "-w", std::to_string(s.w), "-h",
                       std::to_string(s.h)})
                .status == 0);
    std::vector<std::string> c{"compare", dir.file("page.png"), dir.file("fig.png"), "--threshold", "0.1",
                               "--max-diff-ratio", "0.002", "--diff", dir.file("diff.png")};
    if (masks)
        for (const auto& m : text_masks(nodes_of(tex), s.h)) c.push_back(m);
    return test::run(c);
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
        CHECK_MESSAGE(r.status == 0, shown << ": " << r.out << r.err);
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
    CHECK_MESSAGE(r.status == 0, r.out << r.err);
    auto nodes = nodes_of(tex);
    REQUIRE(nodes.size() > 8);
    // Set by TeX in the document's font: the page's text holds each label.
    REQUIRE(sh("pdftotext '" + dir.file("page.pdf") + "' '" + dir.file("page.txt") + "'") == 0);
    std::string text = test::slurp(dir.file("page.txt"));
    for (const auto& n : nodes) {
        std::string label = n.body;
        if (label.front() == '$') label = label.substr(1, label.size() - 2);
        if (label.front() == '-') label = "\u2212" + label.substr(1);  // math minus
        CHECK_MESSAGE(text.find(label) != std::string::npos, label);
    }
    CHECK(tex.find("{V0}") != std::string::npos);
    // Unmasked, the labels differ (DejaVu against the document's font): the masks are what lets it pass.
    auto size = test::png_size(dir.file("fig.png"));
    CHECK(size.w == 480);
    CHECK(test::run({"compare", dir.file("page.png"), dir.file("fig.png"), "--threshold", "0.1", "--max-diff-ratio",
                     "0.002"})
              .status != 0);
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
