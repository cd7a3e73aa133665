#include <splice/formats/min_path.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <splice/distance.hpp>
#include <splice/formats/number.hpp>
#include <splice/quantize.hpp>

namespace splice::formats {
namespace {

using I = std::int64_t;
struct IP {
    I x = 0, y = 0;
    friend bool operator==(const IP&, const IP&) = default;
};

// Grid units beyond this are not exact in a double: that grid is refused.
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

// Path text with SVG's packing of numbers.
class Packer {
public:
    explicit Packer(int d) : d_(d) {}
    // The command `letter` (dropped when it repeats the last one) and its numbers.
    void command(char letter, std::initializer_list<I> args) { text_ += encode(letter, args, last_, had_dot_); }
    // What command() would append, without appending it.
    std::size_t cost(char letter, std::initializer_list<I> args) const {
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
    std::string encode(char letter, std::initializer_list<I> args, char& last, bool& dot) const {
        std::string s;
        bool after_number = last != 0 && last != 'Z';
        if (letter != last || last == 0) {
            s += letter;
            after_number = false;
        }
        // After M the implicit command is L (after m, l).
        last = letter == 'M' ? 'L' : letter == 'm' ? 'l' : letter;
        for (I k : args) {
            std::string n = grid_number(k, d_);
            bool has_dot = n.find('.') != std::string::npos;
            if (after_number && n[0] != '-' && !(n[0] == '.' && dot)) s += ' ';
            s += n;
            after_number = true;
            dot = has_dot;
        }
        return s;
    }

    int d_;
    std::string text_;
    char last_ = 0;
    bool had_dot_ = false;
};

// Segments as cubics, lines as CubicBezier::line; a closed subpath's
// closing line when its end is not its start.
class CubicCollector final : public PathSink {
public:
    std::vector<CubicBezier> cubics;
    void move_to(Vec2 p) override { cur_ = start_ = p; }
    void line_to(Vec2 p) override {
        cubics.push_back(CubicBezier::line(cur_, p));
        cur_ = p;
    }
    void cubic_to(Vec2 c1, Vec2 c2, Vec2 p) override {
        cubics.push_back({cur_, c1, c2, p});
        cur_ = p;
    }
    void close() override {
        if (!(cur_ == start_)) cubics.push_back(CubicBezier::line(cur_, start_));
        cur_ = start_;
    }

private:
    Vec2 cur_, start_;
};

}  // namespace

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

std::string MinPathOut::write(int d, bool lines) const {
    const double scale = std::pow(10.0, d), q = std::pow(10.0, -d);
    const double line_budget = lines ? tol_ - grid_error(q) : -1;
    bool ok = true;
    auto g = [&](Vec2 v) {
        double x = v.x * scale, y = v.y * scale;
        if (!(std::fabs(x) < kMaxUnits && std::fabs(y) < kMaxUnits)) ok = false;
        return ok ? IP{std::llround(x), std::llround(y)} : IP{};
    };
    Packer pk(d);
    IP cur, start, prev_c2;
    bool smooth = false;  // the previous command was C or S
    // The shorter of the absolute and relative forms.
    auto emit = [&](char abs, std::initializer_list<I> a, std::initializer_list<I> r) {
        char rel = static_cast<char>(abs + ('a' - 'A'));
        if (pk.cost(rel, r) < pk.cost(abs, a)) pk.command(rel, r);
        else pk.command(abs, a);
    };
    for (const Subpath& sp : subpaths_) {
        IP s = g(sp.start);
        if (pk.text().empty()) pk.command('M', {s.x, s.y});
        else emit('M', {s.x, s.y}, {s.x - cur.x, s.y - cur.y});
        cur = start = s;
        smooth = false;
        Vec2 exact_cur = sp.start;
        for (const Segment& seg : sp.segments) {
            IP p = g(seg.p);
            bool as_line = seg.line || (line_budget >= 0 && chord_deviation({exact_cur, seg.c1, seg.c2, seg.p}) <= line_budget);
            if (as_line) {
                if (p.y == cur.y && p.x != cur.x) emit('H', {p.x}, {p.x - cur.x});
                else if (p.x == cur.x && p.y != cur.y) emit('V', {p.y}, {p.y - cur.y});
                else emit('L', {p.x, p.y}, {p.x - cur.x, p.y - cur.y});
                smooth = false;
            } else {
                IP c1 = g(seg.c1), c2 = g(seg.c2);
                IP reflected = smooth ? IP{2 * cur.x - prev_c2.x, 2 * cur.y - prev_c2.y} : cur;
                if (c1 == reflected)
                    emit('S', {c2.x, c2.y, p.x, p.y}, {c2.x - cur.x, c2.y - cur.y, p.x - cur.x, p.y - cur.y});
                else
                    emit('C', {c1.x, c1.y, c2.x, c2.y, p.x, p.y},
                         {c1.x - cur.x, c1.y - cur.y, c2.x - cur.x, c2.y - cur.y, p.x - cur.x, p.y - cur.y});
                prev_c2 = c2;
                smooth = true;
            }
            cur = p;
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
    CubicCollector exact;
    for (const Subpath& sp : subpaths_) {
        exact.move_to(sp.start);
        for (const Segment& seg : sp.segments) seg.line ? exact.line_to(seg.p) : exact.cubic_to(seg.c1, seg.c2, seg.p);
        if (sp.closed) exact.close();
    }
    auto measure = [&](const std::string& text) {
        CubicCollector back;
        // Empty text is right only for an empty `d` (a grid that overflowed writes none).
        if (text.empty() != subpaths_.empty() || parse_path(text, back)) return HausdorffDistance{INFINITY, {}, {}, true};
        if (exact.cubics.empty() && back.cubics.empty()) return HausdorffDistance{};
        return hausdorff(exact.cubics, back.cubics);
    };
    std::string best;
    bool found = false;
    HausdorffDistance best_d{};
    const int d0 = safe_decimals(tol_);
    for (bool lines : {true, false}) {
        for (int d = d0; d >= d0 - 2; --d) {
            std::string t = write(d, lines);
            HausdorffDistance h = measure(t);
            if (!(h.distance <= tol_)) break;  // a coarser grid will not do better here
            if (!found || t.size() < best.size()) best = std::move(t), best_d = h, found = true;
        }
        if (found) break;
    }
    if (!found) {
        best = write_exact();
        best_d = measure(best);
        ++report_.exact;
    }
    ++report_.paths;
    if (best_d.distance > report_.distance || report_.paths == 1) {
        report_.distance = best_d.distance;
        report_.where = best_d.from;
        report_.path = std::string(name);
    }
    subpaths_.clear();
    return best;
}

void MinPathOut::flush(Output& out, std::string_view name) { out.write(minify(name)); }

}  // namespace splice::formats
