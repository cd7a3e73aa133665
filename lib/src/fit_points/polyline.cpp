// The polyline of fit_points (fit_points.hpp's step 1): arc lengths, points
// along it, its corners, and its runs between corners.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "internal.hpp"

namespace splice::detail {

// Cumulative chord lengths s[0] = 0 … s[n-1]; closed: s[n] = the whole loop.
std::vector<double> arc_lengths(std::span<const Vec2> p, bool closed) {
    std::vector<double> s(p.size() + (closed ? 1 : 0), 0.0);
    for (std::size_t i = 1; i < s.size(); ++i) s[i] = s[i - 1] + distance(p[i - 1], p[i % p.size()]);
    return s;
}

// The point at arc length t (wrapped when closed, clamped when open).
Vec2 point_at(std::span<const Vec2> p, const std::vector<double>& s, bool closed, double t) {
    double total = s.back();
    if (closed && total > 0) t -= std::floor(t / total) * total;
    t = std::clamp(t, 0.0, total);
    std::size_t j = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), t) - s.begin());
    if (j == 0) return p[0];
    if (j >= s.size()) return closed ? p[0] : p.back();
    double len = s[j] - s[j - 1];
    double f = len > 0 ? (t - s[j - 1]) / len : 0.0;
    return lerp(p[j - 1], p[j % p.size()], f);
}

// Corners: the turn between the chords over `window` before and after each
// point, and again over kConfirm times that (at least three samples each
// way); kept where both are above the threshold and the first is the largest
// within the window. A true corner turns as much at either scale; noise that
// moves points by up to e (the tolerance: Gaussian noise of σ = TOL/3 reaches
// it) tilts each chord of length w by up to atan(2e/w), so over 4·TOL the
// false turn stays below 2·atan(1/2) = 53°, under the default 60°. A point
// within 4·TOL of an open end is no corner (a chord there is cut short).
constexpr double kConfirm = 4;
std::vector<std::size_t> find_corners(std::span<const Vec2> p, bool closed, double window, double degrees) {
    std::vector<std::size_t> out;
    if (p.size() < 3 || degrees >= 180) return out;
    auto s = arc_lengths(p, closed);
    const double limit = degrees * std::numbers::pi / 180;
    auto turn_at = [&](std::size_t i, double w) {
        Vec2 a = point_at(p, s, closed, s[i] - w), b = point_at(p, s, closed, s[i] + w);
        Vec2 din = p[i] - a, dout = b - p[i];
        if (length(din) == 0 || length(dout) == 0) return 0.0;
        return std::fabs(std::atan2(cross(din, dout), dot(din, dout)));
    };
    std::vector<double> turn(p.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!closed && (i == 0 || i + 1 == p.size())) continue;
        // Near an open end a chord is cut short by the end, and the noise
        // then tilts it as much as a turn: no corner within the wider scale of an end.
        if (!closed && (s[i] < kConfirm * window || s.back() - s[i] < kConfirm * window)) continue;
        turn[i] = turn_at(i, window);
        if (!(turn[i] > limit)) continue;
        // The second scale spans three samples each way where they are sparser than the window.
        std::size_t prev = i > 0 ? i - 1 : p.size() - 1, next = i + 1 < p.size() ? i + 1 : 0;
        double gaps = (closed || (i > 0 && i + 1 < p.size())) ? length(p[i] - p[prev]) + length(p[next] - p[i]) : 0;
        if (!(turn_at(i, std::max(kConfirm * window, 1.5 * gaps)) > limit)) turn[i] = 0;  // noise, not a corner
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!(turn[i] > limit)) continue;
        bool largest = true;
        // Neighbours within the window (both ways, wrapping when closed).
        for (int dir : {-1, 1}) {
            for (std::size_t k = 1; k < p.size() && largest; ++k) {
                std::ptrdiff_t j = static_cast<std::ptrdiff_t>(i) + dir * static_cast<std::ptrdiff_t>(k);
                if (!closed && (j < 0 || j >= static_cast<std::ptrdiff_t>(p.size()))) break;
                std::size_t jj = static_cast<std::size_t>((j % static_cast<std::ptrdiff_t>(p.size()) +
                                                           static_cast<std::ptrdiff_t>(p.size())) %
                                                          static_cast<std::ptrdiff_t>(p.size()));
                double gap = std::fabs(s[jj] - s[i]);
                if (closed) gap = std::min(gap, s.back() - gap);
                if (gap > window) break;
                if (turn[jj] > turn[i] || (turn[jj] == turn[i] && jj < i)) largest = false;
            }
        }
        if (largest) out.push_back(i);
    }
    return out;
}

Runs split_at_corners(const std::vector<Vec2>& p, const std::vector<std::size_t>& corners, bool closed) {
    Runs r;
    if (closed) {
        std::size_t c0 = corners.front();
        r.rotation = c0;
        for (std::size_t i = 0; i <= p.size(); ++i) r.seq.push_back(p[(c0 + i) % p.size()]);
        for (std::size_t c : corners) r.cuts.push_back((c + p.size() - c0) % p.size());
        r.cuts.push_back(p.size());
    } else {
        r.seq = p;
        r.cuts.push_back(0);
        for (std::size_t c : corners) r.cuts.push_back(c);
        r.cuts.push_back(p.size() - 1);
    }
    return r;
}

}  // namespace splice::detail
