// fit_bench: the corpus and the measure of bench/fit_compare (splice fit
// against npm fit-curve and paper.js Path.simplify).
//
//   fit_bench corpus DIR [FONT]   writes DIR/NAME.txt (x y per line; NAME ends
//                                 in "-closed" for loops): circles, spirals,
//                                 a hand-drawn-like stroke, each with and
//                                 without noise, and DejaVu glyph outlines
//                                 flattened (when built with FreeType)
//   fit_bench measure POINTS BEZIER [closed]
//                                 prints "SEGMENTS MAX_ERROR": the Hausdorff
//                                 measure of the fit guarantee (points → curve,
//                                 curve → polyline; splice::measure_fit) of
//                                 cubics given as Bézier text (8 numbers a line)
//   fit_bench time POINTS TOL [closed]
//                                 prints the median seconds of 5 in-process
//                                 splice::fit_points runs (reading excluded,
//                                 like the peers' times in bench/fit_peers.js)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <splice/fit_points.hpp>
#include <splice/flatten.hpp>

#ifdef SPLICE_BENCH_FREETYPE
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#endif

namespace {

using splice::CubicBezier;
using splice::Vec2;

void write(const std::string& path, const std::vector<Vec2>& pts) {
    std::ofstream f(path);
    f.precision(10);
    for (Vec2 p : pts) f << p.x << ' ' << p.y << '\n';
}

std::vector<Vec2> noisy(std::vector<Vec2> pts, double sigma, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0, sigma);
    for (auto& p : pts) p.x += n(rng), p.y += n(rng);
    return pts;
}

#ifdef SPLICE_BENCH_FREETYPE
struct Outline {
    std::vector<std::vector<CubicBezier>> contours;
    Vec2 at;
};
Vec2 v(const FT_Vector* p) { return {static_cast<double>(p->x) / 64, static_cast<double>(p->y) / 64}; }
int move_to(const FT_Vector* to, void* u) {
    auto* o = static_cast<Outline*>(u);
    o->contours.emplace_back();
    o->at = v(to);
    return 0;
}
int line_to(const FT_Vector* to, void* u) {
    auto* o = static_cast<Outline*>(u);
    o->contours.back().push_back(CubicBezier::line(o->at, v(to)));
    o->at = v(to);
    return 0;
}
int conic_to(const FT_Vector* c, const FT_Vector* to, void* u) {
    auto* o = static_cast<Outline*>(u);
    Vec2 q = v(c), e = v(to);
    o->contours.back().push_back({o->at, o->at + (2.0 / 3) * (q - o->at), e + (2.0 / 3) * (q - e), e});
    o->at = e;
    return 0;
}
int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* u) {
    auto* o = static_cast<Outline*>(u);
    o->contours.back().push_back({o->at, v(c1), v(c2), v(to)});
    o->at = v(to);
    return 0;
}

void glyphs(const std::string& dir, const char* font) {
    FT_Library lib;
    FT_Face face;
    if (FT_Init_FreeType(&lib) || FT_New_Face(lib, font, 0, &face)) {
        std::fprintf(stderr, "fit_bench: cannot open %s: glyphs skipped\n", font);
        return;
    }
    FT_Set_Char_Size(face, 0, 1000 * 64, 72, 72);  // about 1000 units a glyph
    FT_Outline_Funcs funcs{move_to, line_to, conic_to, cubic_to, 0, 0};
    for (char ch : std::string("aegS&@")) {
        if (FT_Load_Char(face, static_cast<FT_ULong>(ch), FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP)) continue;
        Outline o;
        FT_Outline_Decompose(&face->glyph->outline, &funcs, &o);
        int k = 0;
        for (const auto& c : o.contours) {
            if (c.empty()) continue;
            splice::FlattenOptions fl;
            fl.tolerance = 0.5;
            std::vector<Vec2> pts;
            for (const auto& vx : splice::flatten(c, fl)) pts.push_back(vx.p);
            if (pts.size() > 1 && pts.back() == pts.front()) pts.pop_back();
            write(dir + "/glyph-" + (ch == '&' ? std::string("amp") : ch == '@' ? std::string("at") : std::string(1, ch)) +
                      std::to_string(k++) + "-closed.txt",
                  pts);
        }
    }
    FT_Done_Face(face);
    FT_Done_FreeType(lib);
}
#endif

int corpus(const std::string& dir, const char* font) {
    const double pi = std::numbers::pi;
    std::vector<Vec2> circle, spiral, stroke;
    for (int i = 0; i < 400; ++i) {
        double a = 2 * pi * i / 400;
        circle.push_back({500 + 300 * std::cos(a), 500 + 300 * std::sin(a)});
    }
    for (int i = 0; i < 1500; ++i) {
        double t = 8 * pi * i / 1500;
        spiral.push_back({500 + 12 * t * std::cos(t), 500 + 12 * t * std::sin(t)});
    }
    // A hand-drawn-like stroke: a smooth random walk sampled unevenly, with tremor.
    std::mt19937 rng(20240601);
    std::uniform_real_distribution<double> uni(-1, 1);
    double x = 100, y = 500, a = 0, w = 0;
    for (int i = 0; i < 1200; ++i) {
        w = 0.9 * w + 0.02 * uni(rng);
        a += w;
        double step = 2 + 1.5 * uni(rng);
        x += step * std::cos(a), y += step * std::sin(a);
        stroke.push_back({x + 0.3 * uni(rng), y + 0.3 * uni(rng)});
    }
    write(dir + "/circle-closed.txt", circle);
    write(dir + "/circle-noisy-closed.txt", noisy(circle, 1.0, 1));
    write(dir + "/spiral.txt", spiral);
    write(dir + "/spiral-noisy.txt", noisy(spiral, 1.0, 2));
    write(dir + "/stroke.txt", stroke);
    write(dir + "/stroke-noisy.txt", noisy(stroke, 1.5, 3));
#ifdef SPLICE_BENCH_FREETYPE
    glyphs(dir, font);
#else
    (void)font;
    std::fprintf(stderr, "fit_bench: built without FreeType: glyphs skipped\n");
#endif
    return 0;
}

std::vector<double> numbers(const std::string& line) {
    std::istringstream in(line);
    std::vector<double> v;
    double d;
    while (in >> d) v.push_back(d);
    return v;
}

std::vector<Vec2> read_points(const char* path) {
    std::vector<Vec2> pts;
    std::ifstream pf(path);
    std::string line;
    while (std::getline(pf, line))
        if (auto v = numbers(line); v.size() >= 2) pts.push_back({v[0], v[1]});
    return pts;
}

int time_fit(const char* points, double tol, bool closed) {
    std::vector<Vec2> pts = read_points(points);
    splice::FitDataOptions o;
    o.tolerance = tol;
    o.closed = closed;
    std::vector<double> t;
    std::size_t count = 0;
    for (int i = 0; i < 5; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        count += splice::fit_points(pts, o).segments.size();
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    std::printf("%.6f\n", t[2]);
    return count > 0 ? 0 : 1;
}

int measure(const char* points, const char* bezier, bool closed) {
    std::vector<Vec2> pts = read_points(points);
    std::vector<CubicBezier> curve;
    std::ifstream bf(bezier);
    std::string line;
    while (std::getline(bf, line))
        if (auto v = numbers(line); v.size() == 8) curve.push_back({{v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}, {v[6], v[7]}});
    auto e = splice::measure_fit(curve, pts, closed);
    std::printf("%zu %.6g\n", curve.size(), e.worst());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "corpus" && argc >= 3) return corpus(argv[2], argc > 3 ? argv[3] : "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
    if (mode == "time" && argc >= 4) return time_fit(argv[2], std::stod(argv[3]), argc > 4 && std::string(argv[4]) == "closed");
    if (mode == "measure" && argc >= 4) return measure(argv[2], argv[3], argc > 4 && std::string(argv[4]) == "closed");
    std::fprintf(stderr, "usage: fit_bench corpus DIR [FONT] | measure POINTS BEZIER [closed] | time POINTS TOL [closed]\n");
    return 64;
}
