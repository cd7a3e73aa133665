#include <splice/nurbs.hpp>

#include "basis_internal.hpp"
#include "format_short.hpp"

#include <cmath>
#include <string>

namespace splice {

using detail::format_short;

std::vector<double> clamped_uniform_knots(int n, int p) {
    std::vector<double> k;
    int inner = n - p;  // number of spans
    for (int i = 0; i <= p; ++i) k.push_back(0);
    for (int i = 1; i < inner; ++i) k.push_back(i);
    for (int i = 0; i <= p; ++i) k.push_back(inner);
    return k;
}

std::vector<double> uniform_knots(int n, int p) {
    std::vector<double> k;
    for (int i = 0; i <= n + p; ++i) k.push_back(i);
    return k;
}

MaybeDiagnostic check_knots(std::span<const double> t, int p) {
    const auto m = static_cast<std::ptrdiff_t>(t.size());
    for (std::ptrdiff_t i = 0; i < m; ++i) {
        if (!std::isfinite(t[i])) return Diagnostic{"knots must be finite numbers", "knots", i};
        if (i > 0 && t[i] < t[i - 1])
            return Diagnostic{"knots must be non-decreasing, found " + format_short(t[i]) + " after " +
                                  format_short(t[i - 1]),
                              "knots", i};
    }
    std::ptrdiff_t run = 1;
    for (std::ptrdiff_t i = 1; i <= m; ++i) {
        if (i < m && t[i] == t[i - 1]) { ++run; continue; }
        std::ptrdiff_t first = i - run;
        bool interior = first > p && i - 1 < m - p - 1;
        if (run > p + 1 || (interior && run > p))
            return Diagnostic{"knot " + format_short(t[first]) + " is repeated " + std::to_string(run) +
                                  " times; degree " + std::to_string(p) + " allows at most " +
                                  std::to_string(interior ? p : p + 1) +
                                  (interior ? " inside the curve (more would break it apart)" : " at an end"),
                              "knots", first + (interior ? p : p + 1)};
        run = 1;
    }
    return std::nullopt;
}

MaybeDiagnostic check_nurbs(const Nurbs& c, std::string_view what) {
    const auto n = static_cast<long long>(c.points.size());
    const std::string name(what);
    if (n < 2) return Diagnostic{name + " needs at least 2 points, got " + std::to_string(n), "", -1};
    if (c.degree < 1 || c.degree > kMaxDegree)
        return Diagnostic{"degree must be between 1 and " + std::to_string(kMaxDegree) + ", got " +
                              std::to_string(c.degree),
                          "degree", -1};
    if (c.degree > n - 1)
        return Diagnostic{name + " of degree " + std::to_string(c.degree) + " needs at least " +
                              std::to_string(c.degree + 1) + " points (degree + 1), got " + std::to_string(n),
                          "degree", -1};
    long long want = n + c.degree + 1;
    if (static_cast<long long>(c.knots.size()) != want)
        return Diagnostic{name + " of degree " + std::to_string(c.degree) + " with " + std::to_string(n) +
                              " points needs " + std::to_string(want) + " knots (points + degree + 1), got " +
                              std::to_string(c.knots.size()),
                          "knots", -1};
    if (auto d = check_knots(c.knots, c.degree)) return d;
    if (!(c.knots[static_cast<std::size_t>(c.degree)] < c.knots[static_cast<std::size_t>(n)]))
        return Diagnostic{"the knots leave the curve empty: knot " + std::to_string(c.degree + 1) + " (" +
                              format_short(c.knots[static_cast<std::size_t>(c.degree)]) + ") must be less than knot " +
                              std::to_string(n + 1) + " (" + format_short(c.knots[static_cast<std::size_t>(n)]) + ")",
                          "knots", c.degree};
    return std::nullopt;
}

std::vector<RationalBezier> Nurbs::to_bezier_pieces() const {
    const int p = degree;
    const int n = static_cast<int>(points.size());
    const std::vector<double>& t = knots;
    std::vector<Vec3> ctrl(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) ctrl[i] = lift(points[i], weights[i]);
    std::vector<RationalBezier> pieces;
    std::vector<Vec3> d(static_cast<std::size_t>(p) + 1), bez(static_cast<std::size_t>(p) + 1);
    std::vector<double> args(static_cast<std::size_t>(p));
    for (int i = p; i < n; ++i) {
        double a = t[i], b = t[i + 1];
        if (!(a < b)) continue;
        for (int j = 0; j <= p; ++j) {
            // Blossom b(a × (p − j), b × j) by de Boor's triangle on span i.
            for (int r = 0; r < p; ++r) args[r] = r < p - j ? a : b;
            for (int k = 0; k <= p; ++k) d[k] = ctrl[i - p + k];
            for (int r = 1; r <= p; ++r) {
                double u = args[r - 1];
                for (int k = p; k >= r; --k) {
                    int idx = i - p + k;  // index of the control point d[k] stands for
                    double lo = t[idx], hi = t[idx + p - r + 1];
                    double alpha = (u - lo) / (hi - lo);
                    d[k] = lerp(d[k - 1], d[k], alpha);
                }
            }
            bez[j] = d[p];
        }
        RationalBezier piece = RationalBezier::from_homogeneous(bez);
        // Pieces with equal control weights are polynomial; keep them exactly so.
        pieces.push_back(std::move(piece));
    }
    return pieces;
}

}  // namespace splice
