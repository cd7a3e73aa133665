// convert --to css|smil|waapi: θ(t) as CSS animations, SVG SMIL and Web
// Animations keyframes (animation_writers.hpp says what each holds).
#include <splice/formats/animation_writers.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>

#include <splice/animation.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/text.hpp>

namespace splice::formats {
namespace {

std::string num(double v) { return number_string(v); }
// Normalised controls, progress and offsets: 12 significant digits, which
// drops the last bits' noise of the normalisation (0.375, not
// 0.37499999999999994) and stays exact far below any browser's resolution.
std::string unit_num(double v) { return number_string(v, 12); }

// What the printed number reads back as (the value a browser parses).
double read_back(const std::string& s) {
    double v = 0;
    std::from_chars(s.data(), s.data() + s.size(), v);
    return v;
}

// A CSS identifier from a curve's name: letters, digits, - and _ kept, other
// bytes as -, a leading digit prefixed.
std::string identifier(std::string_view name, std::size_t index, std::size_t count) {
    std::string id;
    for (char c : name) {
        bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
        id += keep ? c : '-';
    }
    if (id.empty()) id = count > 1 ? "theta-" + std::to_string(index + 1) : "theta";
    if ((id[0] >= '0' && id[0] <= '9') || (id[0] == '-' && (id.size() == 1 || (id[1] >= '0' && id[1] <= '9'))))
        id = "c" + id;
    return id;
}

// background-color → backgroundColor (keyframe objects name properties so).
std::string camel_case(std::string_view property) {
    std::string out;
    bool up = false;
    for (char c : property) {
        if (c == '-' && !out.empty()) {
            up = true;
            continue;
        }
        out += up && c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
        up = false;
    }
    return out;
}

struct Timing {
    double t0 = 0, t1 = 0, scale = 1;  // scale: output seconds per curve second
    double duration() const { return (t1 - t0) * scale; }
    double delay() const { return t0 * scale; }
    double progress(double t) const { return t == t1 ? 1.0 : (t - t0) / (t1 - t0); }
};

Timing timing_of(const std::vector<CubicBezier>& chain, const AnimationOptions& o, const std::string& id) {
    Timing tm{chain.front().p0.x, chain.back().p3.x, 1};
    if (!(tm.t1 > tm.t0))
        throw Error(kExitData, o.source + ": curve \"" + id + "\" lasts no time (its t runs from " + num(tm.t0) +
                                   " to " + num(tm.t1) + ")");
    if (o.duration) tm.scale = *o.duration / (tm.t1 - tm.t0);
    if (!std::isfinite(tm.duration()) || !std::isfinite(tm.delay()))
        throw Error(kExitData, o.source + ": curve \"" + id + "\": its duration is beyond the double range");
    return tm;
}

std::string bezier_easing(const KeySpline& s, const char* sep) {
    return "cubic-bezier(" + unit_num(s.x1) + sep + unit_num(s.y1) + sep + unit_num(s.x2) + sep + unit_num(s.y2) + ")";
}

std::string value(double v, const AnimationOptions& o) { return num(v) + o.unit; }

double value_range(const std::vector<CubicBezier>& chain) {
    double lo = chain.front().p0.y, hi = lo;
    for (const CubicBezier& c : chain)
        for (Vec2 p : {c.p0, c.p1, c.p2, c.p3}) lo = std::min(lo, p.y), hi = std::max(hi, p.y);
    return hi - lo;
}

// CSS linear(): stops as progress → output, where output 0 is `from` and 1
// is `to`; the error measured on the numbers as printed.
struct LinearEasing {
    std::string text;
    double from = 0, to = 0;
    AnimationReport report;
};

LinearEasing linear_easing(const std::vector<CubicBezier>& chain, const Timing& tm, const AnimationOptions& o) {
    LinearEasing e;
    double range = value_range(chain);
    double tol = o.tolerance > 0 ? o.tolerance : 1e-3 * (range > 0 ? range : 1);
    // The stops within 0.95·TOL; the rest is for rounding them for output.
    LinearStops stops = linear_stops(chain, 0.95 * tol);
    e.from = chain.front().p0.y;
    e.to = chain.back().p3.y;
    // Level ends: the output scale is the range instead (outputs may leave [0, 1]).
    if (!(std::fabs(e.to - e.from) > 1e-9 * range)) e.to = e.from + (range > 0 ? range : 1);
    const double span = e.to - e.from;
    // Digits: from what the tolerance needs, more until the stops as printed
    // (read back as a browser reads them) are within it.
    int digits = std::clamp(static_cast<int>(std::ceil(-std::log10(tol / std::fabs(span) / 20))) + 1, 3, 17);
    for (;; ++digits) {
        std::vector<LinearStop> printed;
        e.text = "linear(";
        for (std::size_t i = 0; i < stops.stops.size(); ++i) {
            const LinearStop& s = stops.stops[i];
            std::string out = number_string((s.value - e.from) / span, digits);
            std::string at = number_string(tm.progress(s.t) * 100, std::min(17, digits + 2));
            bool ends = i == 0 || i + 1 == stops.stops.size();
            if (i) e.text += ", ";
            e.text += out;
            if (!ends) e.text += " " + at + "%";
            double pt = ends ? (i == 0 ? 0.0 : 100.0) : read_back(at);
            printed.push_back({tm.t0 + pt / 100 * (tm.t1 - tm.t0), e.from + read_back(out) * span});
        }
        e.text += ")";
        e.report = {};
        e.report.easing = "linear";
        e.report.exact = false;
        e.report.pieces = stops.stops.size() - 1;
        e.report.tolerance = tol;
        for (std::size_t i = 0; i + 1 < printed.size(); ++i) {
            ChordError c = chord_error(chain, printed[i], printed[i + 1]);
            if (c.error > e.report.max_error) e.report.max_error = c.error, e.report.at_t = c.t;
        }
        if (e.report.max_error <= tol || digits >= 17) break;
    }
    return e;
}

SplineKeys keys_or_throw(const std::vector<CubicBezier>& chain, SplineBox box, const AnimationOptions& o,
                         const std::string& id) {
    SplineKeysResult r = spline_keys(chain, box);
    if (!r.keys) throw Error(kExitData, o.source + ": curve \"" + id + "\": " + r.problem);
    return std::move(*r.keys);
}

AnimationReport write_css(Output& out, const std::vector<CubicBezier>& chain, const std::string& id,
                          const AnimationOptions& o) {
    Timing tm = timing_of(chain, o, id);
    AnimationReport rep;
    std::string easing;
    double from = chain.front().p0.y, to = chain.back().p3.y;
    std::optional<SplineKeys> one;
    if (chain.size() == 1) {
        SplineKeysResult r = spline_keys(chain, SplineBox::time);
        if (r.keys && r.keys->splines.size() == 1) one = std::move(*r.keys);
    }
    if (one) {
        easing = bezier_easing(one->splines[0], ", ");
        rep.easing = "cubic-bezier";
        rep.pieces = 1;
    } else {
        LinearEasing e = linear_easing(chain, tm, o);
        easing = e.text, from = e.from, to = e.to;
        rep = e.report;
    }
    out.write("@keyframes " + id + " {\n  from { " + o.property + ": " + value(from, o) + "; }\n  to { " +
              o.property + ": " + value(to, o) + "; }\n}\n");
    out.write("." + id + " {\n  animation-name: " + id + ";\n  animation-duration: " + num(tm.duration()) +
              "s;\n  animation-delay: " + num(tm.delay()) + "s;\n  animation-timing-function: " + easing +
              ";\n  animation-fill-mode: both;\n}\n");
    return rep;
}

AnimationReport write_smil(Output& out, const std::vector<CubicBezier>& chain, const std::string& id,
                           const AnimationOptions& o) {
    Timing tm = timing_of(chain, o, id);
    SplineKeys k = keys_or_throw(chain, SplineBox::unit_square, o, id);
    std::string values, times, splines;
    // type="rotate" values are angles in degrees, without a unit.
    bool rotate = o.property == "rotate";
    for (std::size_t i = 0; i < k.keys.size(); ++i) {
        if (i) values += ';', times += ';';
        values += rotate ? num(k.keys[i].y) : value(k.keys[i].y, o);
        times += unit_num(i + 1 == k.keys.size() ? 1.0 : tm.progress(k.keys[i].x));
    }
    for (std::size_t i = 0; i < k.splines.size(); ++i) {
        const KeySpline& s = k.splines[i];
        if (i) splines += ';';
        splines += unit_num(s.x1) + ' ' + unit_num(s.y1) + ' ' + unit_num(s.x2) + ' ' + unit_num(s.y2);
    }
    out.write(rotate ? "<animateTransform id=\"" + xml_escape(id) + "\" attributeName=\"transform\" type=\"rotate\""
                     : "<animate id=\"" + xml_escape(id) + "\" attributeName=\"" + xml_escape(o.property) + "\"");
    out.write(" calcMode=\"spline\" begin=\"" + num(tm.delay()) + "s\" dur=\"" + num(tm.duration()) +
              "s\" fill=\"freeze\"\n  values=\"" + xml_escape(values) + "\"\n  keyTimes=\"" + times +
              "\"\n  keySplines=\"" + splines + "\"/>\n");
    AnimationReport rep;
    rep.easing = "keySplines";
    rep.pieces = k.splines.size();
    return rep;
}

AnimationReport write_waapi(Output& out, const std::vector<CubicBezier>& chain, const std::string& id,
                            const AnimationOptions& o, bool first) {
    Timing tm = timing_of(chain, o, id);
    SplineKeys k = keys_or_throw(chain, SplineBox::time, o, id);
    std::string prop = json_quote(camel_case(o.property));
    out.write(std::string(first ? "" : ",\n") + "{\"name\":" + json_quote(id) + ",\"keyframes\":[");
    for (std::size_t i = 0; i < k.keys.size(); ++i) {
        out.write(std::string(i ? ",\n " : "\n ") + "{\"offset\":" +
                  unit_num(i + 1 == k.keys.size() ? 1.0 : tm.progress(k.keys[i].x)) + "," + prop + ":" +
                  json_quote(value(k.keys[i].y, o)));
        if (i < k.splines.size()) out.write(",\"easing\":" + json_quote(bezier_easing(k.splines[i], ",")));
        out.write("}");
    }
    out.write("],\n\"options\":{\"duration\":" + num(tm.duration() * 1000) + ",\"delay\":" + num(tm.delay() * 1000) +
              ",\"fill\":\"both\"}}");
    AnimationReport rep;
    rep.easing = "keyframes";
    rep.pieces = k.splines.size();
    return rep;
}

}  // namespace

std::vector<AnimationReport> write_animation(Output& out, AnimationFormat format, std::span<const AnimatedCurve> curves,
                                             const AnimationOptions& o) {
    std::vector<AnimationReport> reports;
    if (format == AnimationFormat::waapi) out.write("{\"schema\":\"splice.waapi/1\",\"animations\":[\n");
    for (std::size_t i = 0; i < curves.size(); ++i) {
        std::vector<CubicBezier> chain = forwards_in_time(curves[i].chain);
        if (chain.empty()) continue;
        std::string id = identifier(curves[i].name, i, curves.size());
        AnimationReport r = format == AnimationFormat::css    ? write_css(out, chain, id, o)
                            : format == AnimationFormat::smil ? write_smil(out, chain, id, o)
                                                              : write_waapi(out, chain, id, o, reports.empty());
        r.name = id;
        reports.push_back(r);
    }
    if (format == AnimationFormat::waapi) out.write("\n]}\n");
    return reports;
}

}  // namespace splice::formats
