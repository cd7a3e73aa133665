#include <splice/rational.hpp>

namespace splice {

RationalBezier RationalBezier::polynomial(std::vector<Vec2> pts) {
    RationalBezier r;
    r.weights.assign(pts.size(), 1.0);
    r.points = std::move(pts);
    return r;
}

RationalBezier RationalBezier::from_homogeneous(const std::vector<Vec3>& h) {
    RationalBezier r;
    for (const Vec3& v : h) {
        r.points.push_back({v.x / v.w, v.y / v.w});
        r.weights.push_back(v.w);
    }
    return r;
}

bool RationalBezier::is_polynomial() const {
    for (double w : weights)
        if (w != weights.front()) return false;
    return true;
}

std::pair<Vec2, Vec2> RationalBezier::eval_with_derivative(double u) const {
    const int n = degree();
    // On the stack for every degree splice accepts (≤ 64): evaluation is the inner loop of fitting.
    constexpr std::size_t kStack = 65;
    Vec3 stack[kStack];
    std::vector<Vec3> heap;
    Vec3* v = stack;
    if (points.size() > kStack) {
        heap.resize(points.size());
        v = heap.data();
    }
    for (std::size_t i = 0; i < points.size(); ++i) v[i] = lift(points[i], weights[i]);
    // de Casteljau down to two points L = v[0], R = v[1]: H = lerp(L, R, u), H' = n (R − L).
    for (int count = n + 1; count > 2; --count)
        for (int i = 0; i + 1 < count; ++i) v[i] = lerp(v[i], v[i + 1], u);
    if (n == 0) return {points[0], Vec2{}};
    Vec3 h = lerp(v[0], v[1], u);
    Vec3 d{n * (v[1].x - v[0].x), n * (v[1].y - v[0].y), n * (v[1].w - v[0].w)};
    Vec2 q{h.x / h.w, h.y / h.w};
    Vec2 dq{(d.x - q.x * d.w) / h.w, (d.y - q.y * d.w) / h.w};
    if (u == 0) q = points.front();
    if (u == 1) q = points.back();
    return {q, dq};
}

}  // namespace splice
