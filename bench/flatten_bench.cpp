// Flattening throughput and segment counts against the integral lower bound.
//
// The corpus imitates ../shared/bench/gen_corpus.py's cubic_*.svg: a smooth
// random walk (step ~6 units, heading turning slowly) folded into a
// 1000 × 1000 box, turned into C1 cubics (Catmull-Rom), seeded, so runs are
// comparable. Prints, per method and tolerance: segments, ratio to the
// continuous bound Σ∫√κ ds/√(8·TOL) and to the per-cubic bound
// Σ max(1, ⌈∫/√(8·TOL)⌉), best-of-5 time, ns per output segment, M segments/s.
//
// usage: flatten_bench [CUBICS] [--round DIGITS] [--write FILE.bezier] [--only METHOD TOL] [--reps N]
//   --only runs one row (e.g. `--only optimal 0.1`, for callgrind), --reps its repetitions (5);
//   --round rounds every coordinate to DIGITS decimals, as a file written with that many
//   does (each joint then has a small kink: the case of real files).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <splice/analysis.hpp>
#include <splice/bezier.hpp>
#include <splice/flatten.hpp>

using namespace splice;

namespace {

std::vector<CubicBezier> corpus(std::size_t n) {
    std::mt19937_64 rng(20240601);
    std::normal_distribution<double> turn(0.0, 0.35);
    std::uniform_real_distribution<double> step(3, 9);
    std::vector<Vec2> pts;
    Vec2 p{500, 500};
    double heading = 0;
    for (std::size_t i = 0; i < n + 3; ++i) {
        pts.push_back(p);
        heading += turn(rng);
        p = p + step(rng) * Vec2{std::cos(heading), std::sin(heading)};
        // Fold into the box: reflect the heading at the walls.
        if (p.x < 0 || p.x > 1000) { heading = M_PI - heading; p.x = std::clamp(p.x, 0.0, 1000.0); }
        if (p.y < 0 || p.y > 1000) { heading = -heading; p.y = std::clamp(p.y, 0.0, 1000.0); }
    }
    std::vector<CubicBezier> c;
    c.reserve(n);
    for (std::size_t i = 1; i + 2 < pts.size(); ++i)
        c.push_back({pts[i], pts[i] + (pts[i + 1] - pts[i - 1]) / 6.0, pts[i + 1] - (pts[i + 2] - pts[i]) / 6.0, pts[i + 1]});
    return c;
}

// Arc length against closed forms: parabola pieces y = x² (exact quadratics,
// elevated) and circles from n cubics (whose own error is the construction's).
void arc_length_accuracy() {
    auto F = [](double x) { return 0.5 * x * std::sqrt(1 + 4 * x * x) + 0.25 * std::asinh(2 * x); };
    double worst = 0;
    const double ranges[][2] = {{0, 1}, {-1, 1}, {0.25, 3}, {-2, 0.5}, {-10, 10}, {1e-3, 2e-3}};
    for (const auto& r : ranges) {
        Vec2 a{r[0], r[0] * r[0]}, b{r[1], r[1] * r[1]}, m{0.5 * (r[0] + r[1]), r[0] * r[1]};
        double exact = F(r[1]) - F(r[0]);
        worst = std::max(worst, std::fabs(arc_length(Bezier{{a, m, b}}.to_cubic()) - exact) / exact);
    }
    std::printf("arc length: parabola pieces, max relative error %.2g (target 1e-12)\n", worst);
    for (int n : {4, 8, 64, 1024}) {
        double r = 10, th = 2 * M_PI / n, k = 4.0 / 3 * std::tan(th / 4), len = 0;
        for (int i = 0; i < n; ++i) {
            double a0 = i * th, a1 = (i + 1) * th;
            Vec2 p0 = r * Vec2{std::cos(a0), std::sin(a0)}, p3 = r * Vec2{std::cos(a1), std::sin(a1)};
            Vec2 t0{-std::sin(a0), std::cos(a0)}, t1{-std::sin(a1), std::cos(a1)};
            len += arc_length({p0, p0 + r * k * t0, p3 - r * k * t1, p3});
        }
        std::printf("arc length: circle from %4d cubics, length / 2πr - 1 = %.2g\n", n, len / (2 * M_PI * r) - 1);
    }
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t n = 100000;
    const char* write = nullptr;
    const char* only_method = nullptr;
    double only_tol = 0;
    int reps = 5, digits = -1;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--write") == 0 && i + 1 < argc) write = argv[++i];
        else if (std::strcmp(argv[i], "--only") == 0 && i + 2 < argc) {
            only_method = argv[++i];
            only_tol = std::strtod(argv[++i], nullptr);
        } else if (std::strcmp(argv[i], "--reps") == 0 && i + 1 < argc) reps = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--round") == 0 && i + 1 < argc) digits = std::atoi(argv[++i]);
        else n = std::strtoull(argv[i], nullptr, 10);
    }
    auto chain = corpus(n);
    if (digits >= 0) {
        const double scale = std::pow(10.0, digits);
        auto r = [&](Vec2 p) { return Vec2{std::round(p.x * scale) / scale, std::round(p.y * scale) / scale}; };
        for (auto& c : chain) c = {r(c.p0), r(c.p1), r(c.p2), r(c.p3)};
    }
    if (!write && !only_method) arc_length_accuracy();
    if (write) {
        std::FILE* f = std::fopen(write, "w");
        if (!f) { std::perror(write); return 1; }
        for (const auto& c : chain)
            std::fprintf(f, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", c.p0.x, c.p0.y, c.p1.x, c.p1.y, c.p2.x,
                         c.p2.y, c.p3.x, c.p3.y);
        std::fclose(f);
        return 0;
    }
    auto t0 = std::chrono::steady_clock::now();
    ArcLengthTable table(chain);
    double arc_s = seconds_since(t0);
    std::printf("corpus: %zu cubics%s, arc length %.1f (%.0f ns per cubic at rel. tol 1e-12)\n", chain.size(),
                digits >= 0 ? (", rounded to " + std::to_string(digits) + " decimals").c_str() : "", table.total(),
                arc_s / chain.size() * 1e9);
    std::vector<double> dens(chain.size());
    for (std::size_t i = 0; i < chain.size(); ++i) dens[i] = density_integral(chain[i]);
    std::printf("%-10s %7s %10s %12s %12s %8s %8s %9s %8s %8s\n", "method", "tol", "segments", "bound", "bound/cubic",
                "ratio", "ratio/c", "best s", "ns/seg", "Mseg/s");
    for (double tol : {0.025, 0.1, 0.25}) {
        if (only_method && tol != only_tol) continue;
        double bound = 0, per_cubic = 0;
        for (double d : dens) {
            bound += d / std::sqrt(8 * tol);
            per_cubic += std::max(1.0, std::ceil(d / std::sqrt(8 * tol)));
        }
        for (FlattenMethod m : {FlattenMethod::optimal, FlattenMethod::subdivide, FlattenMethod::flatness}) {
            if (only_method && flatten_method_name(m) != only_method) continue;
            FlattenOptions o;
            o.method = m;
            o.tolerance = tol;
            std::vector<Vertex> out;
            out.reserve(chain.size() * 8);
            double best = 1e9;
            std::size_t segs = 0;
            for (int rep = 0; rep < reps; ++rep) {
                out.clear();
                auto t = std::chrono::steady_clock::now();
                flatten_append(chain, o, out);
                best = std::min(best, seconds_since(t));
                segs = out.size();
            }
            std::printf("%-10s %7g %10zu %12.0f %12.0f %8.4f %8.4f %9.4f %8.1f %8.1f\n",
                        std::string(flatten_method_name(m)).c_str(), tol, segs, bound, per_cubic, segs / bound,
                        segs / per_cubic, best, best / segs * 1e9, segs / best * 1e-6);
        }
    }
    return 0;
}
