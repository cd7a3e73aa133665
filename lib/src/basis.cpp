#include <splice/basis.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

namespace splice {
namespace {

// ---- window matrices, in the notes' orientation (rows V, columns P) ----

// bezier-spline of degree d: pieces of d+1 points sharing joints, elevated
// exactly to cubics. Degree 1 (P0,P1):    V = [3 0; 2 1; 1 2; 0 3] / 3
//                    Degree 2 (P0,P1,P2): V = [3 0 0; 1 2 0; 0 2 1; 0 0 3] / 3
//                    Degree 3:            identity.
WindowMatrix bezier_spline_matrix(const BasisParams& p) {
    WindowMatrix m;
    m.size = p.degree + 1;
    m.step = p.degree;
    switch (p.degree) {
    case 1: {
        const double n[4][2] = {{3, 0}, {2, 1}, {1, 2}, {0, 3}};
        for (int r = 0; r < 4; ++r) for (int c = 0; c < 2; ++c) m.n[r][c] = n[r][c];
        m.denominator = 3;
        break;
    }
    case 2: {
        const double n[4][3] = {{3, 0, 0}, {1, 2, 0}, {0, 2, 1}, {0, 0, 3}};
        for (int r = 0; r < 4; ++r) for (int c = 0; c < 3; ++c) m.n[r][c] = n[r][c];
        m.denominator = 3;
        break;
    }
    default:
        for (int r = 0; r < 4; ++r) m.n[r][r] = 1;
        m.denominator = 1;
    }
    return m;
}

// Catmull-Rom with tension τ (the notes' "Tension control"):
//   V0 = P1, V1 = P1 + τ/3 (P2 − P0), V2 = P2 − τ/3 (P3 − P1), V3 = P2
//   N = [0 3 0 0; −τ 3 τ 0; 0 τ 3 −τ; 0 0 3 0], denominator 3.
WindowMatrix catmull_rom_matrix(const BasisParams& p) {
    const double t = p.tension;
    WindowMatrix m;
    const double n[4][4] = {{0, 3, 0, 0}, {-t, 3, t, 0}, {0, t, 3, -t}, {0, 0, 3, 0}};
    for (int r = 0; r < 4; ++r) for (int c = 0; c < 4; ++c) m.n[r][c] = n[r][c];
    m.denominator = 3;
    return m;
}

// Uniform cubic B-spline from de Boor points (the notes' M_B-spline):
//   N = [1 4 1 0; 0 4 2 0; 0 2 4 0; 0 1 4 1], denominator 6.
WindowMatrix bspline_matrix(const BasisParams&) {
    WindowMatrix m;
    const double n[4][4] = {{1, 4, 1, 0}, {0, 4, 2, 0}, {0, 2, 4, 0}, {0, 1, 4, 1}};
    for (int r = 0; r < 4; ++r) for (int c = 0; c < 4; ++c) m.n[r][c] = n[r][c];
    m.denominator = 6;
    return m;
}

MaybeDiagnostic overflow(std::ptrdiff_t index) {
    return Diagnostic{"arithmetic overflow: the coordinates are too large to convert", "point", index};
}

bool finite(const CubicBezier& c) {
    return is_finite(c.p0) && is_finite(c.p1) && is_finite(c.p2) && is_finite(c.p3);
}

// Emits segments with exactly shared joints, and checks for overflow.
class JointKeeper {
public:
    explicit JointKeeper(SegmentSink& sink, bool lines) : sink_(sink), lines_(lines) {}

    // `window_start` is the index of the first point of the window (for messages).
    MaybeDiagnostic emit(CubicBezier c, std::ptrdiff_t window_start) {
        if (count_ > 0) c.p0 = last_end_;
        if (!finite(c)) return overflow(window_start);
        if (count_ == 0) first_start_ = c.p0;
        last_end_ = c.p3;
        ++count_;
        if (lines_) sink_.line(c.p0, c.p3);
        else sink_.segment(c);
        return std::nullopt;
    }
    // Closed curves: the last segment ends exactly where the first began.
    MaybeDiagnostic emit_last(CubicBezier c, std::ptrdiff_t window_start) {
        c.p3 = first_start_;
        return emit(c, window_start);
    }

private:
    SegmentSink& sink_;
    bool lines_;
    long long count_ = 0;
    Vec2 first_start_{}, last_end_{};
};

std::string count_rule(const BasisSpec& spec, const WindowMatrix& m, bool closed) {
    int d = m.step;
    if (closed) return std::to_string(d) + "k points (" + std::to_string(d) + ", " + std::to_string(2 * d) + ", " +
                       std::to_string(3 * d) + ", …)";
    (void)spec;
    return std::to_string(d) + "k+1 points (" + std::to_string(d + 1) + ", " + std::to_string(2 * d + 1) + ", " +
           std::to_string(3 * d + 1) + ", …)";
}

// The generic window converter. Open curves stream: memory is one window.
// Closed curves keep their points: the first segment's window wraps around
// to the last point, which is known only at the end.
class WindowConverter final : public Converter {
public:
    WindowConverter(const BasisSpec& spec, const BasisParams& p, SegmentSink& sink)
        : spec_(spec), m_(spec.matrix(p)), closed_(p.closed),
          repeats_(p.ends == Ends::interpolate && !p.closed ? spec.end_repeats : 0),
          emit_(sink, m_.size == 2 && m_.step == 1 && spec.end_repeats == 0) {}

    MaybeDiagnostic push(std::span<const double> r) override {
        Vec2 p{r[0], r[1]};
        if (closed_) {
            points_.push_back(p);
            ++n_;
            return std::nullopt;
        }
        if (n_ == 0)
            for (int i = 0; i < repeats_; ++i)
                if (auto d = push_sequence(p)) return d;
        last_ = p;
        ++n_;
        return push_sequence(p);
    }

    MaybeDiagnostic finish() override {
        if (closed_) return finish_closed();
        long long min = std::max<long long>(2, m_.size - 2LL * repeats_);
        if (n_ < min) return too_few(min);
        for (int i = 0; i < repeats_; ++i)
            if (auto d = push_sequence(last_)) return d;
        if ((seq_ - m_.size) % m_.step != 0)
            return Diagnostic{std::string(spec_.name) + " of degree " + std::to_string(m_.step) + " needs " +
                                  count_rule(spec_, m_, false) + ", got " + std::to_string(n_),
                              "", -1};
        return std::nullopt;
    }

private:
    MaybeDiagnostic too_few(long long min) const {
        return Diagnostic{std::string(spec_.name) + (closed_ ? " (closed)" : "") + " needs at least " +
                              std::to_string(min) + " points, got " + std::to_string(n_),
                          "", -1};
    }

    // Appends one point of the padded sequence and emits a window when one is complete.
    MaybeDiagnostic push_sequence(Vec2 p) {
        ring_[seq_ % 4] = p;
        ++seq_;
        if (seq_ < m_.size || (seq_ - m_.size) % m_.step != 0) return std::nullopt;
        Vec2 w[4];
        for (int j = 0; j < m_.size; ++j) w[j] = ring_[(seq_ - m_.size + j) % 4];
        std::ptrdiff_t first_point = std::max<long long>(0, seq_ - m_.size - repeats_);
        return emit_.emit(apply_window(m_, w), first_point);
    }

    MaybeDiagnostic finish_closed() {
        long long n = n_;
        long long min = m_.step == 1 ? 3 : m_.step;
        if (n < min) return too_few(min);
        if (n % m_.step != 0)
            return Diagnostic{std::string(spec_.name) + " (closed) of degree " + std::to_string(m_.step) + " needs " +
                                  count_rule(spec_, m_, true) + ", got " + std::to_string(n),
                              "", -1};
        long long segments = n / m_.step;
        for (long long i = 0; i < segments; ++i) {
            Vec2 w[4];
            long long start = i * m_.step + spec_.closed_offset;
            for (int j = 0; j < m_.size; ++j) w[j] = points_[static_cast<size_t>(((start + j) % n + n) % n)];
            CubicBezier c = apply_window(m_, w);
            std::ptrdiff_t at = static_cast<std::ptrdiff_t>(((start % n) + n) % n);
            auto d = i + 1 == segments ? emit_.emit_last(c, at) : emit_.emit(c, at);
            if (d) return d;
        }
        return std::nullopt;
    }

    const BasisSpec& spec_;
    WindowMatrix m_;
    bool closed_;
    int repeats_;
    JointKeeper emit_;
    Vec2 ring_[4];
    long long seq_ = 0;  // points of the padded sequence so far
    long long n_ = 0;    // input points so far
    Vec2 last_{};
    std::vector<Vec2> points_;  // closed only
};

// bezier: one Bézier curve through all points; degree = points − 1.
// Degrees 1 to 3 are exact (elevation); higher degrees need a fit (not in this basis yet).
class SingleBezierConverter final : public Converter {
public:
    explicit SingleBezierConverter(SegmentSink& sink) : sink_(sink) {}
    MaybeDiagnostic push(std::span<const double> r) override {
        if (points_.size() == 4)
            return Diagnostic{"bezier: degree above 3 (more than 4 points) is not supported; "
                              "use bezier-spline for a chain of cubics",
                              "point", static_cast<std::ptrdiff_t>(points_.size())};
        points_.push_back({r[0], r[1]});
        return std::nullopt;
    }
    MaybeDiagnostic finish() override {
        if (points_.size() < 2)
            return Diagnostic{"bezier needs at least 2 points, got " + std::to_string(points_.size()), "", -1};
        int degree = static_cast<int>(points_.size()) - 1;
        WindowMatrix m = bezier_spline_matrix(BasisParams{.degree = degree});
        JointKeeper emit(sink_, degree == 1);
        return emit.emit(apply_window(m, points_.data()), 0);
    }

private:
    SegmentSink& sink_;
    std::vector<Vec2> points_;
};

std::unique_ptr<Converter> make_single_bezier(const BasisSpec&, const BasisParams&, SegmentSink& sink) {
    return std::make_unique<SingleBezierConverter>(sink);
}

const BasisSpec kBases[] = {
    {"bezier", "one Bézier curve through de Casteljau, degree = points − 1 (1 to 3)", 0, false, 2, 0, 0, false,
     nullptr, make_single_bezier},
    {"bezier-spline", "C0 chain of Bézier pieces sharing joints: 3k+1 points (degree 3), 3k closed", 0, false, 2, 0, 0,
     true, bezier_spline_matrix, nullptr},
    {"catmull-rom", "C1 interpolating spline with tension τ (`tension`, default 0.5)", 1, true, 2, 1, -1, true,
     catmull_rom_matrix, nullptr},
    {"bspline", "C2 uniform cubic B-spline from de Boor points", 2, false, 2, 2, -1, true, bspline_matrix, nullptr},
};

}  // namespace

CubicBezier apply_window(const WindowMatrix& m, const Vec2* w) {
    Vec2 v[4];
    for (int r = 0; r < 4; ++r) {
        // A row with one entry equal to the denominator copies that point
        // exactly; so does an affine row whose points are all the same.
        int first = -1;
        bool same = true;
        for (int j = 0; j < m.size; ++j) {
            if (m.n[r][j] == 0) continue;
            if (first < 0) first = j;
            else same = same && w[j] == w[first];
        }
        if (first >= 0 && same && (m.affine || m.n[r][first] == m.denominator)) {
            v[r] = w[first];
            continue;
        }
        double x = 0, y = 0;
        for (int j = 0; j < m.size; ++j) {
            x += m.n[r][j] * w[j].x;
            y += m.n[r][j] * w[j].y;
        }
        v[r] = m.denominator == 1 ? Vec2{x, y} : Vec2{x / m.denominator, y / m.denominator};
    }
    return {v[0], v[1], v[2], v[3]};
}

std::span<const BasisSpec> bases() { return kBases; }

const BasisSpec* find_basis(std::string_view name) {
    for (const auto& b : kBases) {
        if (b.name.size() != name.size()) continue;
        bool same = true;
        for (size_t i = 0; i < name.size() && same; ++i)
            same = std::tolower(static_cast<unsigned char>(name[i])) == b.name[i];
        if (same) return &b;
    }
    return nullptr;
}

std::string basis_names() {
    std::string s;
    for (const auto& b : kBases) {
        if (!s.empty()) s += ", ";
        s += b.name;
    }
    return s;
}

MaybeDiagnostic validate(const BasisSpec& spec, const BasisParams& p) {
    if (!std::isfinite(p.tension)) return Diagnostic{"tension must be a finite number", "tension", -1};
    if (spec.matrix == bezier_spline_matrix && (p.degree < 1 || p.degree > 3))
        return Diagnostic{"bezier-spline degree must be 1, 2 or 3, got " + std::to_string(p.degree), "degree", -1};
    if (p.closed && !spec.closable) return Diagnostic{std::string(spec.name) + " cannot be closed", "closed", -1};
    return std::nullopt;
}

std::unique_ptr<Converter> make_converter(const BasisSpec& spec, const BasisParams& p, SegmentSink& sink) {
    if (spec.make) return spec.make(spec, p, sink);
    return std::make_unique<WindowConverter>(spec, p, sink);
}

}  // namespace splice
