// Exact power-of-two rescaling, the scale robustness of analysis, distance
// and flatten. Not installed.
//
// The kernels square and multiply coordinate differences (|Q'|², Q'×Q'',
// (Q − p)·Q'), which overflow for coordinates around 1e154 and underflow
// below about 1e-160. Multiplying every coordinate by 2^-k changes no
// rounding (each +, −, ×, ÷ and √ of IEEE arithmetic commutes with a power of
// two while nothing over- or underflows), so a kernel run on the copy scaled
// to unit size gives bit for bit what it gives at ordinary scales, and its
// result is scaled back with the degree of homogeneity: length ×2^k,
// curvature ×2^-k, squared quantities ×2^2k. Only coordinates far below the
// curve's own size (under 2^-1000 of it) can lose bits, to subnormals.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include <splice/cubic_bezier.hpp>

namespace splice::detail {

// Half the largest coordinate difference between the points added and `origin`;
// halving keeps |a − b| finite for coordinates near ±1.8e308.
class Extent {
public:
    explicit Extent(Vec2 origin) : o_(origin) {}
    void add(Vec2 a) { h_ = std::max({h_, half_diff(a.x, o_.x), half_diff(a.y, o_.y)}); }
    void add(const CubicBezier& c) { add(c.p0); add(c.p1); add(c.p2); add(c.p3); }
    // k with the extent in [2^(k-1), 2^k): scaling by 2^-k brings it to [½, 1).
    // 0 for coincident points (or NaN), which are then left as they are.
    int exponent() const { return h_ > 0 && std::isfinite(h_) ? std::ilogb(h_) + 2 : 0; }

private:
    static double half_diff(double a, double b) {
        double d = a - b;
        return std::isinf(d) ? std::fabs(0.5 * a - 0.5 * b) : 0.5 * std::fabs(d);
    }
    Vec2 o_;
    double h_ = 0;
};

// p·2^k. A product with 2^k is as exact as ldexp (both round only into
// subnormals) and much cheaper; ldexp where 2^k itself is not a normal double.
inline Vec2 scaled(Vec2 p, int k) {
    if (k == 0) return p;
    if (k >= -1022 && k <= 1023) {
        const double f = std::ldexp(1.0, k);
        return {p.x * f, p.y * f};
    }
    return {std::ldexp(p.x, k), std::ldexp(p.y, k)};
}
inline CubicBezier scaled(const CubicBezier& c, int k) {
    if (k == 0) return c;
    if (k >= -1022 && k <= 1023) {
        const double f = std::ldexp(1.0, k);
        return {c.p0 * f, c.p1 * f, c.p2 * f, c.p3 * f};
    }
    return {scaled(c.p0, k), scaled(c.p1, k), scaled(c.p2, k), scaled(c.p3, k)};
}

inline int exponent_of(const CubicBezier& c) {
    Extent e(c.p0);
    e.add(c);
    return e.exponent();
}

// 2^(k/2), for quantities homogeneous of degree ½ (∫√κ ds); k may be odd.
inline double sqrt_pow2(int k) {
    int h = k >= 0 ? k / 2 : -((-k + 1) / 2);  // floor(k / 2)
    return std::ldexp(k - 2 * h ? M_SQRT2 : 1.0, h);
}

}  // namespace splice::detail
