#include <splice/formats/min_path.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>

#include <splice/distance.hpp>
#include <splice/formats/number.hpp>
#include <splice/quantize.hpp>

namespace splice::formats {
namespace {

using I = std::int64_t;

// Multiples of 10^-d beyond this many units are not exact in a double.
constexpr double kMaxUnits = 4e15;

// k · 10^-d as the shortest text SVG reads: no leading zero, no trailing zeros.
std::string grid_number(I k, int d) {
    if (k == 0) return "0";
    std::string s = k < 0 ? "-" : "";
    std::string digits = std::to_string(k < 0 ? -k : k);
    if (d <= 0) return s + digits + std::string(static_cast<std::size_t>(-d), '0');
    if (digits.size() <= static_cast<std::size_t>(d)) digits.insert(0, static_cast<std::size_t>(d) + 1 - digits.size(), '0');
    std::string whole = digits.substr(0, digits.size() - d), frac = digits.substr(digits.size() - d);
    while (!frac.empty() && frac.back() == '0') frac.pop_back();
    if (whole == "0") whole.clear();
    s += whole;
    if (!frac.empty()) s += '.' + frac;
    return s;
}

struct Num {
    std::string text;
    double value = 0;  // what a reader makes of text
};

// The shortest decimal text whose value lies in [lo, hi]: the fewest
// decimals that put a multiple of 10^-d in the interval, and of those the
// multiple nearest `target` (leaving the most of the budget to the rest).
std::optional<Num> shortest_in(double lo, double hi, double target) {
    if (!(lo <= hi)) return std::nullopt;
    if (lo <= 0 && 0 <= hi) return Num{"0", 0};
    double mag = std::max(std::fabs(lo), std::fabs(hi));
    if (!std::isfinite(mag)) return std::nullopt;
    for (int d = -static_cast<int>(std::floor(std::log10(mag))); d <= 20; ++d) {
        double scale = std::pow(10.0, d);
        double kl = std::ceil(lo * scale), kh = std::floor(hi * scale);
        if (!(std::fabs(kl) < kMaxUnits && std::fabs(kh) < kMaxUnits)) return std::nullopt;
        if (kl > kh) continue;
        I a = static_cast<I>(kl), b = static_cast<I>(kh);
        I k = std::clamp<I>(std::llround(target * scale), a, b);
        for (I c : {k, k + 1, k - 1}) {
            if (c < a || c > b) continue;
            std::string s = grid_number(c, d);
            double v = std::strtod(s.c_str(), nullptr);
            if (lo <= v && v <= hi) return Num{std::move(s), v};
        }
    }
    return std::nullopt;
}

// Path text with SVG's packing of numbers.
class Packer {
public:
    using Args = std::initializer_list<const std::string*>;
    // The command `letter` (dropped when it repeats the last one) and its numbers.
    void command(char letter, Args args) { text_ += encode(letter, args, last_, had_dot_); }
    // What command() would append, without appending it.
    std::size_t cost(char letter, Args args) const {
        char last = last_;
        bool dot = had_dot_;
        return encode(letter, args, last, dot).size();
    }
    void close() {
        text_ += 'Z';
        last_ = 'Z';
        had_dot_ = false;
    }
    std::string& text() { return text_; }

private:
    static std::string encode(char letter, Args args, char& last, bool& dot) {
        std::string s;
        bool after_number = last != 0 && last != 'Z';
        if (letter != last || last == 0) {
            s += letter;
            after_number = false;
        }
        // After M the implicit command is L (after m, l).
        last = letter == 'M' ? 'L' : letter == 'm' ? 'l' : letter;
        for (const std::string* n : args) {
            bool has_dot = n->find('.') != std::string::npos;
            if (after_number && (*n)[0] != '-' && !((*n)[0] == '.' && dot)) s += ' ';
            s += *n;
            after_number = true;
            dot = has_dot;
        }
        return s;
    }

    std::string text_;
    char last_ = 0;
    bool had_dot_ = false;
};

// A point written within a disc: its two numbers, where a reader puts it
// (origin + values), and how far that is from the exact point.
struct PointChoice {
    std::string x, y;
    Vec2 at;
    double error = 0;
};

// The shortest numbers for `target` within `r`, as offsets from `origin`
// (the origin for absolute commands, the current point for relative ones):
// x within r/√2 first (so y keeps at least as much), then y with what is
// left, then x again with what y left.
std::optional<PointChoice> choose_point(Vec2 target, double r, Vec2 origin) {
    auto pick = [&](double t, double o, double b) { return shortest_in(t - b - o, t + b - o, t - o); };
    auto nx = pick(target.x, origin.x, r / std::sqrt(2.0));
    if (!nx) return std::nullopt;
    double ex = std::fabs(origin.x + nx->value - target.x);
    auto ny = pick(target.y, origin.y, std::sqrt(std::max(0.0, r * r - ex * ex)));
    if (!ny) return std::nullopt;
    double ey = std::fabs(origin.y + ny->value - target.y);
    if (auto nx2 = pick(target.x, origin.x, std::sqrt(std::max(0.0, r * r - ey * ey))); nx2 && nx2->text.size() < nx->text.size())
        nx = std::move(nx2);
    Vec2 at{origin.x + nx->value, origin.y + ny->value};
    return PointChoice{std::move(nx->text), std::move(ny->text), at, distance(at, target)};
}

// `target` on the grid 10^-d as an offset from `origin`.
std::optional<PointChoice> round_point(Vec2 target, Vec2 origin, int d) {
    double scale = std::pow(10.0, d);
    double kx = std::round((target.x - origin.x) * scale), ky = std::round((target.y - origin.y) * scale);
    if (!(std::fabs(kx) < kMaxUnits && std::fabs(ky) < kMaxUnits)) return std::nullopt;
    std::string x = grid_number(static_cast<I>(kx), d), y = grid_number(static_cast<I>(ky), d);
    Vec2 at{origin.x + std::strtod(x.c_str(), nullptr), origin.y + std::strtod(y.c_str(), nullptr)};
    return PointChoice{std::move(x), std::move(y), at, distance(at, target)};
}

// Segments with their kind; a closed subpath's closing line when its end
// is not its start.
class SegmentCollector final : public PathSink {
public:
    struct Seg {
        CubicBezier c;
        bool line = false;
    };
    std::vector<Seg> segs;
    void move_to(Vec2 p) override { cur_ = start_ = p; }
    void line_to(Vec2 p) override {
        segs.push_back({CubicBezier::line(cur_, p), true});
        cur_ = p;
    }
    void cubic_to(Vec2 c1, Vec2 c2, Vec2 p) override {
        segs.push_back({{cur_, c1, c2, p}, false});
        cur_ = p;
    }
    void close() override {
        if (!(cur_ == start_)) line_to(start_);
        cur_ = start_;
    }
    std::vector<CubicBezier> cubics() const {
        std::vector<CubicBezier> v;
        v.reserve(segs.size());
        for (const Seg& s : segs) v.push_back(s.c);
        return v;
    }

private:
    Vec2 cur_, start_;
};

}  // namespace

std::string shortest_decimal_in(double lo, double hi, double target) {
    auto n = shortest_in(lo, hi, target);
    return n ? n->text : number_string(target);
}

MinPathOut::Subpath& MinPathOut::current() {
    if (subpaths_.empty() || subpaths_.back().closed) {
        // A drawing command after Z starts a new subpath at the old start.
        Vec2 s = subpaths_.empty() ? Vec2{} : subpaths_.back().start;
        subpaths_.push_back({s, {}, false});
    }
    return subpaths_.back();
}

void MinPathOut::move_to(Vec2 p) { subpaths_.push_back({p, {}, false}); }
void MinPathOut::line_to(Vec2 p) { current().segments.push_back({true, {}, {}, p}); }
void MinPathOut::cubic_to(Vec2 c1, Vec2 c2, Vec2 p) { current().segments.push_back({false, c1, c2, p}); }
void MinPathOut::close() { current().closed = true; }

void MinPathOut::flip_y(double sum) {
    auto f = [sum](Vec2& v) { v.y = sum - v.y; };
    for (Subpath& sp : subpaths_) {
        f(sp.start);
        for (Segment& s : sp.segments) f(s.c1), f(s.c2), f(s.p);
    }
}

std::string MinPathOut::write(double r) const {
    Packer pk;
    Vec2 cur, start, prev_c2;  // as a reader places them
    bool smooth = false;       // the previous command was C or S
    bool ok = true;
    const Vec2 zero{};
    for (const Subpath& sp : subpaths_) {
        // M: absolute or relative (the first one reads as absolute either way).
        {
            auto a = choose_point(sp.start, r, zero);
            auto b = pk.text().empty() ? std::nullopt : choose_point(sp.start, r, cur);
            if (!a && !b) return ok = false, std::string();
            bool rel = b && (!a || pk.cost('m', {&b->x, &b->y}) < pk.cost('M', {&a->x, &a->y}));
            const PointChoice& c = rel ? *b : *a;
            pk.command(rel ? 'm' : 'M', {&c.x, &c.y});
            cur = start = c.at;
        }
        smooth = false;
        Vec2 exact_cur = sp.start;
        for (std::size_t i = 0; i < sp.segments.size(); ++i) {
            const Segment& seg = sp.segments[i];
            const double e0 = distance(cur, exact_cur);
            // The best encoding found so far: its text cost and how to commit it.
            std::size_t best = SIZE_MAX;
            char letter = 0;
            std::vector<std::string> nums;
            Vec2 at, c2_at;
            bool as_cubic = false;
            auto offer = [&](char l, std::vector<std::string> n, Vec2 p, bool cubic, Vec2 c2 = {}) {
                std::size_t cost;
                switch (n.size()) {
                case 1: cost = pk.cost(l, {&n[0]}); break;
                case 2: cost = pk.cost(l, {&n[0], &n[1]}); break;
                case 4: cost = pk.cost(l, {&n[0], &n[1], &n[2], &n[3]}); break;
                default: cost = pk.cost(l, {&n[0], &n[1], &n[2], &n[3], &n[4], &n[5]}); break;
                }
                if (cost < best) best = cost, letter = l, nums = std::move(n), at = p, as_cubic = cubic, c2_at = c2;
            };
            // A line (the segment's own, or a cubic within `budget` of its
            // chord): L, H or V, absolute or relative, ending within rb.
            auto offer_line = [&](double rb) {
                for (bool rel : {false, true}) {
                    Vec2 o = rel ? cur : zero;
                    char d = rel ? 'a' - 'A' : 0;
                    if (auto p = choose_point(seg.p, rb, o)) offer(static_cast<char>('L' + d), {p->x, p->y}, p->at, false);
                    double ey = std::fabs(seg.p.y - cur.y), ex = std::fabs(seg.p.x - cur.x);
                    if (ey <= rb)
                        if (auto n = shortest_in(seg.p.x - std::sqrt(rb * rb - ey * ey) - o.x,
                                                 seg.p.x + std::sqrt(rb * rb - ey * ey) - o.x, seg.p.x - o.x))
                            offer(static_cast<char>('H' + d), {n->text}, {o.x + n->value, cur.y}, false);
                    if (ex <= rb)
                        if (auto n = shortest_in(seg.p.y - std::sqrt(rb * rb - ex * ex) - o.y,
                                                 seg.p.y + std::sqrt(rb * rb - ex * ex) - o.y, seg.p.y - o.y))
                            offer(static_cast<char>('V' + d), {n->text}, {cur.x, o.y + n->value}, false);
                }
            };
            if (seg.line) {
                // The closing line of a closed subpath is Z's to draw.
                if (sp.closed && i + 1 == sp.segments.size() && seg.p == sp.start && !(cur == start)) break;
                offer_line(r);
            } else {
                double dev = chord_deviation({exact_cur, seg.c1, seg.c2, seg.p});
                if (dev + e0 <= r) offer_line(r - dev);
                const CubicBezier exact_seg{exact_cur, seg.c1, seg.c2, seg.p};
                const int dc = static_cast<int>(std::floor(-std::log10(r))) - 1;
                for (bool rel : {false, true}) {
                    Vec2 o = rel ? cur : zero;
                    char d = rel ? 'a' - 'A' : 0;
                    auto p = choose_point(seg.p, r, o);
                    if (!p) continue;
                    // Control points on a grid of 10^-d1 and 10^-d2, the
                    // coarsest pair (fewest digits in all) whose parametric
                    // distance from the exact segment is within r: errors
                    // along the curve cost less than the per-point budget
                    // below assumes.
                    Vec2 reflected = smooth ? 2.0 * cur - prev_c2 : cur;
                    for (int sum = 2 * dc; sum <= 2 * dc + 6; ++sum) {
                        bool found = false;
                        for (int d1 = dc; d1 <= dc + 3; ++d1) {
                            int d2 = sum - d1;
                            if (d2 < dc || d2 > dc + 3) continue;
                            auto q1 = round_point(seg.c1, o, d1), q2 = round_point(seg.c2, o, d2);
                            if (!q1 || !q2) continue;
                            if (within_hausdorff_bound(exact_seg, {cur, q1->at, q2->at, p->at}, r)) {
                                offer(static_cast<char>('C' + d), {q1->x, q1->y, q2->x, q2->y, p->x, p->y}, p->at, true, q2->at);
                                found = true;
                            }
                            if (within_hausdorff_bound(exact_seg, {cur, reflected, q2->at, p->at}, r)) {
                                offer(static_cast<char>('S' + d), {q2->x, q2->y, p->x, p->y}, p->at, true, q2->at);
                                found = true;
                            }
                        }
                        if (found) break;
                    }
                    // Control points may move by c when the ends move by at
                    // most e ≤ r: the curve moves by at most max(e, e/4 + 3c/4).
                    double c = (4 * r - std::max(e0, p->error)) / 3;
                    auto q2 = choose_point(seg.c2, c, o);
                    if (!q2) continue;
                    if (distance(reflected, seg.c1) <= c)
                        offer(static_cast<char>('S' + d), {q2->x, q2->y, p->x, p->y}, p->at, true, q2->at);
                    if (auto q1 = choose_point(seg.c1, c, o))
                        offer(static_cast<char>('C' + d), {q1->x, q1->y, q2->x, q2->y, p->x, p->y}, p->at, true, q2->at);
                }
            }
            if (best == SIZE_MAX) return ok = false, std::string();
            switch (nums.size()) {
            case 1: pk.command(letter, {&nums[0]}); break;
            case 2: pk.command(letter, {&nums[0], &nums[1]}); break;
            case 4: pk.command(letter, {&nums[0], &nums[1], &nums[2], &nums[3]}); break;
            default: pk.command(letter, {&nums[0], &nums[1], &nums[2], &nums[3], &nums[4], &nums[5]}); break;
            }
            cur = at;
            prev_c2 = c2_at;
            smooth = as_cubic;
            exact_cur = seg.p;
        }
        if (sp.closed) {
            pk.close();
            cur = start;
            smooth = false;
        }
    }
    return ok ? std::move(pk.text()) : std::string();
}

std::string MinPathOut::write_exact() const {
    std::string s;
    auto num = [&](double v) {
        if (!s.empty() && s.back() != 'M' && s.back() != 'L' && s.back() != 'C' && s.back() != 'Z') s += ' ';
        s += number_string(v);
    };
    for (const Subpath& sp : subpaths_) {
        s += 'M';
        num(sp.start.x), num(sp.start.y);
        for (const Segment& seg : sp.segments) {
            s += seg.line ? 'L' : 'C';
            if (!seg.line) num(seg.c1.x), num(seg.c1.y), num(seg.c2.x), num(seg.c2.y);
            num(seg.p.x), num(seg.p.y);
        }
        if (sp.closed) s += 'Z';
    }
    return s;
}

std::string MinPathOut::minify(std::string_view name) {
    SegmentCollector exact;
    for (const Subpath& sp : subpaths_) {
        exact.move_to(sp.start);
        for (const Segment& seg : sp.segments) seg.line ? exact.line_to(seg.p) : exact.cubic_to(seg.c1, seg.c2, seg.p);
        if (sp.closed) exact.close();
    }
    // Text read back; nullopt when it does not parse.
    auto read_back = [&](const std::string& text) -> std::optional<SegmentCollector> {
        SegmentCollector back;
        if (text.empty() != subpaths_.empty() || parse_path(text, back)) return std::nullopt;
        return back;
    };
    // The bound, segment by segment, on the text as read back: the
    // parametric distance (quantize.hpp), or for a cubic written as a line
    // its chord deviation plus how far the ends moved. Infinity when the
    // segments do not pair up (then only a Hausdorff measurement can tell).
    auto bound = [&](const SegmentCollector& back, Vec2& where) -> double {
        if (back.segs.size() != exact.segs.size()) return INFINITY;
        double worst = 0;
        for (std::size_t i = 0; i < back.segs.size(); ++i) {
            const CubicBezier &e = exact.segs[i].c, &w = back.segs[i].c;
            double u = 0, h;
            if (exact.segs[i].line && back.segs[i].line) {
                double a = distance(e.p0, w.p0), b = distance(e.p3, w.p3);
                h = std::max(a, b), u = a >= b ? 0 : 1;
            } else {
                h = hausdorff_bound(e, w, &u);
                if (back.segs[i].line) h = std::min(h, chord_deviation(e) + std::max(distance(e.p0, w.p0), distance(e.p3, w.p3)));
            }
            if (h > worst || i == 0) worst = h, where = e.eval(u);
        }
        return worst;
    };
    std::string best;
    Vec2 where;
    double dist = INFINITY;
    // The tolerance less a hair for the reader's own rounding of c + offset;
    // halved when the text read back does not prove itself within tol.
    for (double r = tol_ * (1 - 1e-9), tries = 0; tries < 4 && !(dist <= tol_); r *= 0.5, ++tries) {
        best = write(r);
        auto back = read_back(best);
        if (!back) continue;
        dist = bound(*back, where);
        if (!(dist <= tol_) && back->segs.size() != exact.segs.size() && !exact.segs.empty()) {
            HausdorffDistance h = hausdorff(exact.cubics(), back->cubics());
            dist = h.distance, where = h.from;
        }
    }
    if (!(dist <= tol_)) {
        best = write_exact();
        auto back = read_back(best);
        HausdorffDistance h = back && !exact.segs.empty() ? hausdorff(exact.cubics(), back->cubics()) : HausdorffDistance{};
        dist = h.distance, where = h.from;
        ++report_.exact;
    }
    if (measure_ && !exact.segs.empty()) {
        auto back = read_back(best);
        if (back) {
            HausdorffDistance h = hausdorff(exact.cubics(), back->cubics());
            if (h.distance > report_.hausdorff) report_.hausdorff = h.distance;
        }
    }
    ++report_.paths;
    if (dist > report_.distance || report_.paths == 1) {
        report_.distance = dist;
        report_.where = where;
        report_.path = std::string(name);
    }
    subpaths_.clear();
    return best;
}

void MinPathOut::flush(Output& out, std::string_view name) { out.write(minify(name)); }

}  // namespace splice::formats
