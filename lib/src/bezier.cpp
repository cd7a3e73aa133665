#include <splice/bezier.hpp>

#include <cassert>
#include <cmath>

namespace splice {

double binomial(int n, int k) {
    if (k < 0 || k > n) return 0;
    if (k > n - k) k = n - k;
    double r = 1;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
    return r;  // each partial product is C(n-k+i, i): an integer, exact below 2^53
}

double bernstein(int n, int i, double u) {
    if (i < 0 || i > n) return 0;
    return binomial(n, i) * std::pow(u, i) * std::pow(1 - u, n - i);
}

Vec2 Bezier::eval(double u) const {
    std::vector<Vec2> v = points;
    for (size_t level = v.size(); level > 1; --level)
        for (size_t i = 0; i + 1 < level; ++i) v[i] = lerp(v[i], v[i + 1], u);
    return v.empty() ? Vec2{} : v[0];
}

Vec2 Bezier::eval_bernstein(double u) const {
    Vec2 sum{};
    int n = degree();
    for (int i = 0; i <= n; ++i) sum += bernstein(n, i, u) * points[i];
    return sum;
}

Bezier Bezier::derivative() const {
    Bezier d;
    int n = degree();
    for (int i = 0; i < n; ++i) d.points.push_back(static_cast<double>(n) * (points[i + 1] - points[i]));
    return d;
}

std::pair<Bezier, Bezier> Bezier::split(double u) const {
    std::vector<Vec2> v = points;
    Bezier left, right;
    size_t n = v.size();
    left.points.resize(n);
    right.points.resize(n);
    for (size_t level = 0; level < n; ++level) {
        left.points[level] = v[0];
        right.points[n - 1 - level] = v[n - 1 - level];
        for (size_t i = 0; i + 1 < n - level; ++i) v[i] = lerp(v[i], v[i + 1], u);
    }
    return {left, right};
}

Bezier Bezier::elevate() const {
    Bezier e;
    int n = degree();
    e.points.push_back(points.front());
    for (int i = 1; i <= n; ++i) {
        double a = static_cast<double>(i) / (n + 1);
        e.points.push_back(a * points[i - 1] + (1 - a) * points[i]);
    }
    e.points.push_back(points.back());
    return e;
}

CubicBezier Bezier::to_cubic() const {
    assert(degree() >= 1 && degree() <= 3);
    const auto& p = points;
    switch (degree()) {
    case 1: return {p[0], (2.0 * p[0] + p[1]) / 3.0, (p[0] + 2.0 * p[1]) / 3.0, p[1]};
    case 2: return {p[0], (p[0] + 2.0 * p[1]) / 3.0, (2.0 * p[1] + p[2]) / 3.0, p[2]};
    default: return {p[0], p[1], p[2], p[3]};
    }
}

}  // namespace splice
