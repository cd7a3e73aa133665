// Path data: every command (absolute and relative), every number form, the
// reflection rules, Z then relative moves, the error rule with its messages,
// and a seeded property test: one random path written many equivalent ways
// gives the same segments. Also arcs (lib/arc.hpp) and affine transforms.
#include <doctest/doctest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <splice/affine.hpp>
#include <splice/arc.hpp>
#include <splice/formats/path_data.hpp>

#include "support.hpp"

using namespace splice;
using namespace splice::formats;

namespace {

// Records the simplified stream as text: "M x,y", "L x,y", "C x,y x,y x,y", "Z".
struct Record final : PathSink {
    std::vector<std::string> ops;
    std::vector<std::vector<Vec2>> pts;
    static std::string f(Vec2 p) {
        std::ostringstream s;
        s << p.x << ',' << p.y;
        return s.str();
    }
    void move_to(Vec2 p) override { add("M " + f(p), {p}); }
    void line_to(Vec2 p) override { add("L " + f(p), {p}); }
    void cubic_to(Vec2 a, Vec2 b, Vec2 p) override { add("C " + f(a) + ' ' + f(b) + ' ' + f(p), {a, b, p}); }
    void close() override { add("Z", {}); }
    void add(std::string s, std::vector<Vec2> p) {
        ops.push_back(std::move(s));
        pts.push_back(std::move(p));
    }
    std::string str() const {
        std::string r;
        for (const auto& o : ops) r += (r.empty() ? "" : " | ") + o;
        return r;
    }
};

std::string simplify(const std::string& d, std::optional<PathError>* err = nullptr) {
    Record r;
    auto e = parse_path(d, r);
    if (err) *err = e;
    else if (e) FAIL_CHECK("unexpected error: " << e->message << " at " << e->offset);
    return r.str();
}

double num(const std::string& s) {
    PathCursor c(s);
    double v = -999;
    REQUIRE(c.number(v));
    CHECK(c.at_end());
    return v;
}

std::string error_message(const std::string& d, std::size_t* offset = nullptr) {
    std::optional<PathError> e;
    simplify(d, &e);
    if (!e) return "(no error)";
    if (offset) *offset = e->offset;
    return e->message;
}

}  // namespace

TEST_CASE("numbers: every form of SVG's number grammar, exactly rounded") {
    CHECK(num("0") == 0);
    CHECK(num("12") == 12);
    CHECK(num("-12") == -12);
    CHECK(num("+12") == 12);
    CHECK(num(".5") == 0.5);
    CHECK(num("-.5") == -0.5);
    CHECK(num("5.") == 5);
    CHECK(num("1e3") == 1000);
    CHECK(num("1E3") == 1000);
    CHECK(num("1e-3") == 0.001);
    CHECK(num("1.5e+2") == 150);
    CHECK(num("0.1") == 0.1);
    CHECK(num("0.000123") == 0.000123);
    CHECK(num("123456789012345678901234") == 123456789012345678901234.0);  // > 19 digits: from_chars
    CHECK(num("1e-300") == 1e-300);
    CHECK(num("3.14159265358979323846") == 3.14159265358979323846);
    CHECK(num("4.9e-324") == 4.9e-324);
    CHECK(num("1e-400") == 0);  // underflow reads as zero; overflow is an error (below)
    CHECK(num("0000000000000000000000012.5") == 12.5);  // > 19 digits with leading zeros
    // Random decimals agree with from_chars (the fast path rounds correctly).
    for (int i = 0; i < 2000; ++i) {
        std::ostringstream s;
        s.precision(static_cast<int>(test::uniform(1, 17)));
        double v = test::uniform(-1e6, 1e6) * std::pow(10.0, std::floor(test::uniform(-20, 20)));
        s << v;
        double expect = std::strtod(s.str().c_str(), nullptr);
        CHECK_MESSAGE(num(s.str()) == expect, s.str());
    }
    SUBCASE("where a number stops") {
        PathCursor c("1.5.5-.5e2e");
        double a, b, d;
        REQUIRE(c.number(a));
        REQUIRE(c.number(b));
        REQUIRE(c.number(d));
        CHECK(a == 1.5);
        CHECK(b == 0.5);
        CHECK(d == -50);
        CHECK(c.peek() == 'e');  // an exponent needs digits
    }
    SUBCASE("not numbers") {
        for (std::string s : {".", "-", "+", "e5", "-.e1", ""}) {
            PathCursor c(s);
            double v;
            CHECK_MESSAGE(!c.number(v), s);
        }
        PathCursor c("1e999");
        double v;
        bool range = false;
        CHECK(!c.number(v, &range));
        CHECK(range);
    }
}

TEST_CASE("faithful commands: letters, offsets, implicit repetition") {
    PathParser p("M1 2 3 4m5 6 7 8 L1,1 2,2");
    PathCommand c;
    std::vector<std::string> got;
    while (p.next(c)) got.push_back(std::string(1, c.letter) + (c.implicit ? "*" : "") + "@" + std::to_string(c.offset));
    CHECK(!p.error());
    CHECK(got == std::vector<std::string>{"M@0", "L*@5", "m@8", "l*@13", "L@17", "L*@22"});
}

TEST_CASE("every command, absolute and relative") {
    CHECK(simplify("M10 20") == "M 10,20");
    CHECK(simplify("M10 20 L30 40") == "M 10,20 | L 30,40");
    CHECK(simplify("M10 20 l30 40") == "M 10,20 | L 40,60");
    CHECK(simplify("M10 20 H5 h5") == "M 10,20 | L 5,20 | L 10,20");
    CHECK(simplify("M10 20 V5 v5") == "M 10,20 | L 10,5 | L 10,10");
    CHECK(simplify("M0 0 C1 2 3 4 5 6") == "M 0,0 | C 1,2 3,4 5,6");
    CHECK(simplify("M1 1 c1 2 3 4 5 6") == "M 1,1 | C 2,3 4,5 6,7");
    // Q elevated exactly: controls at 2/3 towards the quadratic control.
    CHECK(simplify("M0 0 Q3 3 6 0") == "M 0,0 | C 2,2 4,2 6,0");
    CHECK(simplify("M0 0 q3 3 6 0") == "M 0,0 | C 2,2 4,2 6,0");
    CHECK(simplify("M0 0 L1 1 Z") == "M 0,0 | L 1,1 | Z");
    CHECK(simplify("M0 0 L1 1 z") == "M 0,0 | L 1,1 | Z");
    CHECK(simplify("m1 1 2 2") == "M 1,1 | L 3,3");  // implicit lineto after moveto is relative too
    CHECK(simplify("M1 1 2 2 3 3") == "M 1,1 | L 2,2 | L 3,3");
    CHECK(simplify("M0 0 L1 1 2 2") == "M 0,0 | L 1,1 | L 2,2");
    CHECK(simplify("M0 0 h1 2 v3 4") == "M 0,0 | L 1,0 | L 3,0 | L 3,3 | L 3,7");
    CHECK(simplify("M0 0 C1 1 2 2 3 3 4 4 5 5 6 6") == "M 0,0 | C 1,1 2,2 3,3 | C 4,4 5,5 6,6");
    CHECK(simplify("") == "");
    CHECK(simplify("  \t\n ") == "");
}

TEST_CASE("S and T reflect only after their own kind") {
    CHECK(simplify("M0 0 C1 1 2 1 3 0 S5 -1 6 0") == "M 0,0 | C 1,1 2,1 3,0 | C 4,-1 5,-1 6,0");
    CHECK(simplify("M0 0 C1 1 2 1 3 0 s2 -1 3 0") == "M 0,0 | C 1,1 2,1 3,0 | C 4,-1 5,-1 6,0");
    CHECK(simplify("M0 0 S1 1 2 0") == "M 0,0 | C 0,0 1,1 2,0");               // first control = current point
    CHECK(simplify("M0 0 L3 0 S4 1 5 0") == "M 0,0 | L 3,0 | C 3,0 4,1 5,0");  // after L: no reflection
    CHECK(simplify("M0 0 Q3 3 6 0 S7 1 8 0") == "M 0,0 | C 2,2 4,2 6,0 | C 6,0 7,1 8,0");  // after Q: none
    // T after Q reflects the quadratic control (3,3) about (6,0) → (9,-3).
    CHECK(simplify("M0 0 Q3 3 6 0 T12 0") == "M 0,0 | C 2,2 4,2 6,0 | C 8,-2 10,-2 12,0");
    CHECK(simplify("M0 0 Q3 3 6 0 t6 0") == "M 0,0 | C 2,2 4,2 6,0 | C 8,-2 10,-2 12,0");
    CHECK(simplify("M0 0 T6 0") == "M 0,0 | C 0,0 2,0 6,0");  // control = current point: elevated, a straight cubic
    CHECK(simplify("M0 0 C1 1 2 1 3 0 T6 0") == "M 0,0 | C 1,1 2,1 3,0 | C 3,0 4,0 6,0");  // after C: none
    CHECK(simplify("M0 0 Q3 3 6 0 T12 0 T18 0") ==
          "M 0,0 | C 2,2 4,2 6,0 | C 8,-2 10,-2 12,0 | C 14,2 16,2 18,0");
}

TEST_CASE("Z: the current point returns to the subpath start; relative moves and drawing continue from it") {
    CHECK(simplify("M10 10 l5 0 z m1 1 l1 0") == "M 10,10 | L 15,10 | Z | M 11,11 | L 12,11");
    CHECK(simplify("M10 10 l5 0 z l0 5") == "M 10,10 | L 15,10 | Z | M 10,10 | L 10,15");
    CHECK(simplify("M10 10 L20 10 Z Z") == "M 10,10 | L 20,10 | Z");
    CHECK(simplify("M0 0 L1 0 M5 5 L6 5") == "M 0,0 | L 1,0 | M 5,5 | L 6,5");
    CHECK(simplify("m1 1 m1 1 m1 1") == "M 1,1 | M 2,2 | M 3,3");
}

TEST_CASE("separators: commas, no spaces, packed flags") {
    std::string want = "M 1,2 | L 3,4 | L 5,6";
    CHECK(simplify("M1,2L3,4L5,6") == want);
    CHECK(simplify("M 1 , 2 L 3 , 4 , 5 , 6") == want);
    CHECK(simplify("M1 2L3 4 5 6") == want);
    CHECK(simplify("\nM1\t2\r\nL3\f4 5 6\n") == want);
    CHECK(simplify("M1.5.5-.5-.5") == "M 1.5,0.5 | L -0.5,-0.5");
    CHECK(simplify("M-1-2-3-4") == "M -1,-2 | L -3,-4");
    CHECK(simplify("M1e1-1e1") == "M 10,-10");
    // Arc flags without separators.
    std::string a1 = simplify("M0 0 a1 1 0 00 1 1");
    std::string a2 = simplify("M0 0 a1 1 0 0 0 1 1");
    std::string a3 = simplify("M0 0a1,1,0,0,0,1,1");
    std::string a4 = simplify("M0 0 a1 1 0 001 1");
    CHECK(a1 == a2);
    CHECK(a1 == a3);
    CHECK(a1 == a4);
    CHECK(simplify("M10-20A5.5.3-4 010-.1").find("C") != std::string::npos);
}

TEST_CASE("arcs: centre parameterisation, radii scaled up, zero radii, ≤ 90° pieces") {
    Record r;
    // Half circle of radius 10 from (0,0) to (20,0), sweep 1: two quarter pieces through (10, 10)?
    // With y down, sweep=1 goes through positive angles: from angle π to 2π... check the joint lies on the circle.
    REQUIRE(!parse_path("M0 0 A10 10 0 0 1 20 0", r));
    REQUIRE(r.ops.size() == 3);
    Vec2 joint = r.pts[1][2];
    CHECK(std::fabs(distance(joint, {10, 0}) - 10) < 1e-12);
    CHECK(r.pts[2][2] == Vec2{20, 0});  // ends exactly at the end point
    // sweep 1 from (0,0) to (20,0) with centre (10,0) passes through (10,-10).
    CHECK(std::fabs(joint.x - 10) < 1e-12);
    CHECK(std::fabs(joint.y + 10) < 1e-12);

    // Radii too small are scaled up: rx = ry = 1 between points 20 apart → radius 10, same result.
    Record s;
    REQUIRE(!parse_path("M0 0 A1 1 0 0 1 20 0", s));
    REQUIRE(s.ops.size() == 3);
    CHECK(std::fabs(s.pts[1][2].y + 10) < 1e-9);

    CHECK(simplify("M0 0 A0 5 0 0 1 20 0") == "M 0,0 | L 20,0");  // zero radius: a line
    CHECK(simplify("M0 0 A5 0 0 0 1 20 0") == "M 0,0 | L 20,0");
    CHECK(simplify("M5 5 A5 5 0 0 1 5 5") == "M 5,5");  // same end points: omitted
    CHECK(simplify("M0 0 A-10 -10 0 0 1 20 0") == simplify("M0 0 A10 10 0 0 1 20 0"));  // |r|

    // Large arc: 3 of 4 quarter... a 270° arc uses 3 pieces; a full-ish arc at most 4.
    ArcParams big{{10, 0}, 10, 10, 0, true, true, {0, -10}};
    int n = 0;
    auto res = arc_to_cubics(big, 0, [&](const CubicBezier&) { ++n; });
    CHECK(n == 3);
    CHECK(std::fabs(std::fabs(res.delta) - 1.5 * M_PI) < 1e-12);
}

TEST_CASE("arcs: the documented error figure holds, and the tolerance is met") {
    for (double tol : {0.0, 0.01, 1e-4}) {
        for (int i = 0; i < 50; ++i) {
            double rx = test::uniform(1, 500), ry = test::uniform(1, 500), phi = test::uniform(-180, 180);
            Vec2 c{test::uniform(-100, 100), test::uniform(-100, 100)};
            // An arc of this very ellipse: the flags follow from the signed sweep Δ.
            double t0 = test::uniform(0, 2 * M_PI), dt = test::uniform(-2 * M_PI, 2 * M_PI);
            double cs = std::cos(phi * M_PI / 180), sn = std::sin(phi * M_PI / 180);
            auto at = [&](double t) {
                double x = rx * std::cos(t), y = ry * std::sin(t);
                return Vec2{c.x + cs * x - sn * y, c.y + sn * x + cs * y};
            };
            ArcParams a{at(t0), rx, ry, phi, std::fabs(dt) > M_PI, dt > 0, at(t0 + dt)};
            double worst = 0, bound = kArcQuarterError * std::max(rx, ry);
            auto r = arc_to_cubics(a, tol, [&](const CubicBezier& q) {
                for (int k = 0; k <= 64; ++k) {
                    Vec2 p = q.eval(k / 64.0);
                    // Distance to the ellipse, measured in the unit-circle frame and scaled
                    // back by the larger radius (an upper bound of the true distance).
                    Vec2 d = p - c;
                    double x = (cs * d.x + sn * d.y) / rx, y = (-sn * d.x + cs * d.y) / ry;
                    worst = std::max(worst, std::fabs(std::hypot(x, y) - 1) * std::max(rx, ry));
                }
            });
            if (r.kind != ArcResult::cubics) continue;
            CHECK(std::fabs(r.rx - rx) < 1e-6 * rx);  // the points were on the ellipse: no scaling
            CHECK(std::fabs(r.delta - dt) < 1e-6);
            CHECK(worst <= bound * (1 + 1e-6) + 1e-9);
            if (tol > 0) CHECK(worst <= tol * (1 + 1e-6) + 1e-9);
            CHECK(worst <= r.error * (1 + 1e-6) + 1e-9);  // the bound it reports holds
            // Relative: within 1e-9 of the larger radius (and of tol when that is tighter).
            double fine = 0;
            auto rr = arc_to_cubics(a, 0, 1e-9, [&](const CubicBezier&) {});
            fine = rr.error;
            CHECK(fine <= 1e-9 * std::max(rx, ry) * (1 + 1e-6));
            CHECK(rr.count >= r.count);
            // Exactly n pieces, each sharing the arc's ends.
            int pieces = 0;
            Vec2 last = a.p0;
            auto rn = arc_to_cubics_in(a, r.count * 3, [&](const CubicBezier& q) {
                CHECK(q.p0 == last);
                last = q.p3;
                ++pieces;
            });
            CHECK(pieces == r.count * 3);
            CHECK(rn.count == pieces);
            CHECK(last == a.p1);
        }
    }
}

TEST_CASE("errors: the prefix is kept, the message and offset are given") {
    std::optional<PathError> e;
    CHECK(simplify("M10 10 L20 20 L30", &e) == "M 10,10 | L 20,20");
    REQUIRE(e);
    CHECK(e->offset == 17);
    CHECK(e->message == "expected a number (argument 2 of 2 of 'L'), found the end of the data");

    std::size_t off = 0;
    CHECK(error_message("L10 10", &off) == "path data must begin with a move-to (M or m), found \"L\"");
    CHECK(off == 0);
    CHECK(error_message("10 10") == "path data must begin with a move-to (M or m), found \"1\"");
    CHECK(error_message("M10 10 X20", &off) == "expected a path command or a number, found \"X\"");
    CHECK(off == 7);
    CHECK(error_message("M10 10 L20 x") == "expected a number (argument 2 of 2 of 'L'), found \"x\"");
    CHECK(error_message("M10 10 L20,,30") == "expected a number (argument 2 of 2 of 'L'), found \",\"");
    CHECK(error_message("M10 10 L20 20,") == "expected a number after ',', found the end of the data");
    CHECK(error_message("M10 10 L20 20, L30 30") == "expected a number after ',', found \"L\"");
    CHECK(error_message("M0 0 A1 1 0 2 0 1 1") == "expected the large-arc flag (0 or 1), found \"2\"");
    CHECK(error_message("M0 0 A1 1 0 0 -1 1 1") == "expected the sweep flag (0 or 1), found \"-\"");
    CHECK(error_message("M0 0 L1 1 Z 2 2") == "a number cannot follow Z (close path takes no arguments)");
    CHECK(error_message("M0 0 L1e999 1") == "number out of range");
    CHECK(error_message("M0 0 L1 1 é") == "expected a path command or a number, found \"é\"");
    // The error is at the failing command: the complete L before it is drawn.
    CHECK(simplify("M0 0 L1 1 C1 2 3", &e) == "M 0,0 | L 1,1");
    CHECK(column_of("M0 0 é X", 7) == 7);  // é is one character (two bytes)
}

// ---- property: equivalent spellings give identical segments ----

namespace {

struct Cmd {
    char k;                  // upper-case command
    std::vector<double> a;   // absolute arguments (A: flags as 0/1)
};

std::string fmt(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

// Integer coordinates keep relative and absolute forms exactly equal.
std::vector<Cmd> random_path() {
    std::vector<Cmd> cmds;
    auto r = [] { return std::round(test::uniform(-200, 200)); };
    cmds.push_back({'M', {r(), r()}});
    int n = static_cast<int>(test::uniform(1, 30));
    const char kinds[] = "LHVCSQTAZM";
    for (int i = 0; i < n; ++i) {
        char k = kinds[static_cast<int>(test::uniform(0, 10))];
        Cmd c{k, {}};
        int args = path_arg_count(k);
        for (int j = 0; j < args; ++j) c.a.push_back(r());
        if (k == 'A') {
            c.a[0] = std::fabs(c.a[0]);
            c.a[1] = std::fabs(c.a[1]);
            c.a[3] = test::uniform(0, 1) < 0.5;
            c.a[4] = test::uniform(0, 1) < 0.5;
        }
        cmds.push_back(c);
    }
    return cmds;
}

// Writes the path; `relative` per command, compact separators, implicit repeats.
std::string spell(const std::vector<Cmd>& cmds, int style) {
    std::string out;
    Vec2 cur{}, start{};
    char prev = 0;
    auto sep = [&](bool first_of_cmd) -> std::string {
        if (style % 3 == 0) return " ";
        if (style % 3 == 1) return first_of_cmd ? "" : ",";
        return "  \n\t";
    };
    for (std::size_t i = 0; i < cmds.size(); ++i) {
        const Cmd& c = cmds[i];
        bool rel = ((style >> 2) + static_cast<int>(i)) % 2 == 1 && c.k != 'Z';
        if (style & 16) rel = false;
        if (style & 32) rel = c.k != 'Z';
        std::vector<double> a = c.a;
        Vec2 base = rel ? cur : Vec2{0, 0};
        // Arguments that are coordinates (x/y pairs), per command.
        switch (c.k) {
        case 'H': a[0] -= base.x; break;
        case 'V': a[0] -= base.y; break;
        case 'A': a[5] -= base.x; a[6] -= base.y; break;
        default:
            for (std::size_t j = 0; j + 1 < a.size(); j += 2) {
                a[j] -= base.x;
                a[j + 1] -= base.y;
            }
        }
        char letter = rel ? static_cast<char>(c.k + 32) : c.k;
        // Implicit repetition: the same letter again (not after M, whose repeat is L).
        bool implicit = (style & 64) && prev == letter && c.k != 'M' && c.k != 'Z';
        bool compact = style % 3 == 1;
        bool after_flag = false;
        if (!implicit) out += (out.empty() || compact ? "" : sep(false)) + std::string(1, letter);
        for (std::size_t j = 0; j < a.size(); ++j) {
            bool is_flag = c.k == 'A' && (j == 3 || j == 4);
            std::string v = is_flag ? (a[j] != 0 ? "1" : "0") : fmt(a[j]);
            if (j == 0 && !implicit) out += (compact ? "" : " ") + v;
            // Compact: no separator after a flag or before a minus sign ("0 01-5" → "001-5").
            else if (compact && (after_flag || v[0] == '-')) out += v;
            else out += sep(false) + v;
            after_flag = is_flag;
        }
        prev = letter;
        // Track the absolute current point.
        switch (c.k) {
        case 'M': cur = start = {c.a[0], c.a[1]}; break;
        case 'Z': cur = start; break;
        case 'H': cur.x = c.a[0]; break;
        case 'V': cur.y = c.a[0]; break;
        default: cur = {c.a[c.a.size() - 2], c.a[c.a.size() - 1]};
        }
    }
    return out;
}

}  // namespace

TEST_CASE("property: random path data in many equivalent spellings parses to the same segments") {
    for (int trial = 0; trial < 300; ++trial) {
        auto cmds = random_path();
        std::string ref_text = spell(cmds, 16);  // absolute, spaced
        Record ref;
        auto e0 = parse_path(ref_text, ref);
        REQUIRE_MESSAGE(!e0, ref_text << " : " << (e0 ? e0->message : ""));
        for (int style : {0, 1, 2, 4, 5, 6, 32, 33, 34, 64, 65, 66, 96, 97, 98, 80, 81}) {
            std::string text = spell(cmds, style);
            Record got;
            auto e = parse_path(text, got);
            INFO("seed/trial " << trial << " style " << style << "\n  ref:  " << ref_text << "\n  text: " << text);
            REQUIRE(!e);
            REQUIRE(got.ops.size() == ref.ops.size());
            for (std::size_t i = 0; i < got.ops.size(); ++i) {
                REQUIRE(got.pts[i].size() == ref.pts[i].size());
                // Relative arcs and reflections compute the same values; integer data keeps it exact
                // except for the arc's trigonometry, which sees the same absolute input.
                for (std::size_t j = 0; j < got.pts[i].size(); ++j) {
                    CHECK(got.pts[i][j].x == doctest::Approx(ref.pts[i][j].x).epsilon(1e-12));
                    CHECK(got.pts[i][j].y == doctest::Approx(ref.pts[i][j].y).epsilon(1e-12));
                }
            }
        }
    }
}

TEST_CASE("affine: composition order, rotate about a centre, skews") {
    Affine t = Affine::translate(10, 0), s = Affine::scale(2, 3);
    CHECK((t * s).apply(Vec2{1, 1}) == Vec2{12, 3});  // scale first, then translate
    CHECK((s * t).apply(Vec2{1, 1}) == Vec2{22, 3});
    CHECK(Affine::rotate(90).apply(Vec2{1, 0}) == Vec2{0, 1});
    CHECK(Affine::rotate(90, 10, 10).apply(Vec2{20, 10}) == Vec2{10, 20});
    Vec2 k = Affine::skew_x(45).apply(Vec2{0, 10});
    CHECK(k.x == doctest::Approx(10));
    Vec2 j = Affine::skew_y(45).apply(Vec2{10, 0});
    CHECK(j.y == doctest::Approx(10));
    CHECK(Affine::scale(3, 3).max_scale() == doctest::Approx(3));
    CHECK((Affine::rotate(30) * Affine::scale(2, 5)).max_scale() == doctest::Approx(5));
    CHECK(Affine{}.is_identity());
}

TEST_CASE("robustness: random path text never crashes, and the output stays proportional to the input") {
    const std::string alphabet = "MmLlHhVvCcSsQqTtAaZz0123456789.,+-eE \t\n";
    struct Counter final : PathSink {
        long long n = 0;
        void move_to(Vec2) override { ++n; }
        void line_to(Vec2) override { ++n; }
        void cubic_to(Vec2, Vec2, Vec2) override { ++n; }
        void close() override { ++n; }
    };
    for (int i = 0; i < 20000; ++i) {
        std::string d = "M";
        int len = static_cast<int>(test::uniform(0, 60));
        for (int k = 0; k < len; ++k) d += alphabet[static_cast<std::size_t>(test::uniform(0, alphabet.size() - 0.5))];
        Counter c;
        auto e = parse_path(d, c);
        // An arc yields at most 4 cubics for its ≥ 8 characters; everything else one event per command.
        CHECK_MESSAGE(c.n <= static_cast<long long>(d.size()) + 1, d);
        if (e) CHECK_MESSAGE(e->offset <= d.size(), d);
    }
}
