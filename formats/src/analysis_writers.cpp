// GCC 12 reports a false -Wrestrict in libstdc++'s operator+(const char*, std::string&&)
// (GCC bug 105329); the string building here is plain concatenation.
#pragma GCC diagnostic ignored "-Wrestrict"

#include <splice/formats/analysis_writers.hpp>
#include <splice/formats/writers.hpp>

#include <cmath>
#include <cstdio>

#include <splice/formats/errors.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/text.hpp>
#include <splice/frame.hpp>

namespace splice::formats {
namespace {

std::string fmt(double v, int precision, bool json = false) {
    // No output of splice contains "inf" or "nan": say it in words (JSON: null).
    if (std::isinf(v)) return json ? "null" : "unbounded";
    if (std::isnan(v)) return json ? "null" : "undefined";
    return number_string(v, precision);
}


// A measure whose value left the double range (an arc length or a derivative of
// curves near ±1e308): bad data (65), never "unbounded" in the output. The
// analysis kernels are scale-robust, so this happens only when the true value
// is beyond about 1.8e308.
[[noreturn]] void overflow(const std::string& what) {
    throw Error(kExitData, what + " is beyond the double range (about 1.8e308): the coordinates are too large to measure");
}

// Segment and curve numbers are shown 1-based, as in error messages.
std::string one_based(std::size_t i) { return std::to_string(i + 1); }

}  // namespace

std::optional<TableFormat> parse_table_format(std::string_view n) { return parse_choice(kTableFormats, n); }

std::optional<PolylineFormat> parse_polyline_format(std::string_view n) { return parse_choice(kPolylineFormats, n); }

// ---- tables -----------------------------------------------------------------

TableWriter::TableWriter(Output& out, TableFormat f, std::vector<std::string> columns, int precision)
    : out_(out), format_(f), columns_(std::move(columns)), precision_(precision) {
    if (format_ == TableFormat::csv) {
        out_.write("curve");
        for (const auto& c : columns_) {
            out_.put(',');
            out_.write(c);
        }
        out_.put('\n');
    } else if (format_ == TableFormat::json) {
        out_.write("{\"schema\": \"" + std::string(kSampleSchema) + "\", \"columns\": [");
        for (std::size_t i = 0; i < columns_.size(); ++i) {
            if (i) out_.write(", ");
            out_.write(json_quote(columns_[i]));
        }
        out_.write("], \"curves\": [");
    }
}

void TableWriter::num(double v) { out_.write(fmt(v, precision_, format_ == TableFormat::json)); }

void TableWriter::begin_curve(const std::string& name) {
    if (format_ == TableFormat::text && curves_ > 0) out_.put('\n');
    if (format_ == TableFormat::json)
        out_.write((curves_ > 0 ? ",\n  {\"name\": " : "\n  {\"name\": ") + json_quote(name) + ", \"rows\": [");
    ++curves_;
    rows_ = 0;
}

void TableWriter::row(std::span<const double> v) {
    // Only the curvature may be infinite (at a cusp); any other value that is not finite overflowed.
    for (std::size_t i = 0; i < v.size() && i < columns_.size(); ++i)
        if (!std::isfinite(v[i]) && columns_[i] != "k")
            overflow("curve " + std::to_string(curves_) + ": column " + columns_[i] + " of sample " + std::to_string(rows_ + 1));
    switch (format_) {
    case TableFormat::text:
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (i) out_.put(' ');
            num(v[i]);
        }
        out_.put('\n');
        break;
    case TableFormat::csv:
        out_.write(std::to_string(curves_));
        for (double x : v) {
            out_.put(',');
            num(x);
        }
        out_.put('\n');
        break;
    case TableFormat::json:
        out_.write(rows_ > 0 ? ",\n    [" : "\n    [");
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (i) out_.put(',');
            num(v[i]);
        }
        out_.put(']');
        break;
    }
    ++rows_;
}

void TableWriter::end_curve() {
    if (format_ == TableFormat::json) out_.write(rows_ > 0 ? "\n  ]}" : "]}");
}

void TableWriter::finish() {
    if (format_ == TableFormat::json) out_.write(curves_ > 0 ? "\n]}\n" : "]}\n");
}

// ---- info ---------------------------------------------------------------------

namespace {

std::string rect_text(const Rect& r, int p) {
    if (r.empty) return "(empty)";
    return "x " + fmt(r.min.x, p) + " to " + fmt(r.max.x, p) + ", y " + fmt(r.min.y, p) + " to " + fmt(r.max.y, p);
}

std::string rect_json(const Rect& r, int p) {
    if (r.empty) return "null";
    return "[" + fmt(r.min.x, p, true) + ", " + fmt(r.min.y, p, true) + ", " + fmt(r.max.x, p, true) + ", " +
           fmt(r.max.y, p, true) + "]";
}

void info_text(Output& o, const CurveSummary& c, std::size_t index, const ContinuityTolerance& tol, int p) {
    if (index > 0) o.put('\n');
    o.write("curve " + one_based(index) + (c.name.empty() ? "" : " " + json_quote(c.name)) + "\n");
    auto line = [&](const char* key, const std::string& value) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "  %-16s ", key);
        o.write(buf);
        o.write(value);
        o.put('\n');
    };
    line("basis", c.basis);
    line("points", std::to_string(c.points));
    line("segments", std::to_string(c.segments) + (c.subpaths > 1 ? " in " + std::to_string(c.subpaths) + " subpaths" : ""));
    line("closed", c.closed ? "yes" : "no");
    line("bounds", rect_text(c.tight, p));
    line("control bounds", rect_text(c.control, p));
    line("arc length", fmt(c.length, p));
    double k = std::fabs(c.max_kappa.kappa);
    std::string radius = k == 0 ? "straight" : std::isinf(k) ? "a cusp" : "radius " + fmt(1 / k, p);
    line("max curvature", fmt(k, p) + " (" + radius + ") at segment " +
                              one_based(c.max_kappa.pos.segment) + " u " + fmt(c.max_kappa.pos.u, p) + ", t " +
                              fmt(c.max_kappa_t, p) + ", point " + fmt(c.max_kappa.point.x, p) + " " +
                              fmt(c.max_kappa.point.y, p));
    if (c.function.is_function)
        line("function of x", std::string("yes (x ") + (c.function.direction > 0 ? "increasing" : "decreasing") + ")");
    else
        line("function of x", "no: " + c.function.reason + (c.function.reason.find("turns back") != std::string::npos
                                                                 ? ", at u " + fmt(c.function.u, p)
                                                                 : ""));
    if (c.joints.empty()) {
        line("joints", "none");
        return;
    }
    line("joints", std::to_string(c.joints.size()) + " (tolerances, relative: position " + fmt(tol.position, 3) +
                       ", derivative " + fmt(tol.derivative, 3) + ", angle " + fmt(tol.angle, 3) + " rad, curvature " +
                       fmt(tol.curvature, 3) + ")");
    char buf[160];
    std::snprintf(buf, sizeof buf, "    %-9s %-6s %-14s %-14s %-14s %s\n", "segments", "class", "angle (rad)", "kappa before",
                  "kappa after", "gap");
    o.write(buf);
    for (const auto& j : c.joints) {
        std::string seg = one_based(j.index) + "|" + one_based(j.next);
        std::snprintf(buf, sizeof buf, "    %-9s %-6s %-14s %-14s %-14s %s\n", seg.c_str(), j.joint.label().c_str(),
                      fmt(j.joint.angle, 6).c_str(), fmt(j.joint.kappa_a, 6).c_str(), fmt(j.joint.kappa_b, 6).c_str(),
                      fmt(j.joint.gap, 6).c_str());
        o.write(buf);
    }
}

void info_json(Output& o, const CurveSummary& c, std::size_t index, int p) {
    auto n = [p](double v) { return fmt(v, p, true); };
    o.write(index > 0 ? ",\n  {" : "\n  {");
    o.write("\"name\": " + json_quote(c.name) + ", \"basis\": " + json_quote(c.basis) +
            ", \"points\": " + std::to_string(c.points) + ", \"segments\": " + std::to_string(c.segments) +
            ", \"subpaths\": " + std::to_string(c.subpaths) + ", \"closed\": " + (c.closed ? "true" : "false") +
            ",\n   \"bounds\": " + rect_json(c.tight, p) + ", \"control_bounds\": " + rect_json(c.control, p) +
            ", \"arc_length\": " + n(c.length) +
            ",\n   \"max_curvature\": {\"kappa\": " + n(c.max_kappa.kappa) + ", \"segment\": " +
            std::to_string(c.max_kappa.pos.segment) + ", \"u\": " + n(c.max_kappa.pos.u) + ", \"t\": " + n(c.max_kappa_t) +
            ", \"point\": [" + n(c.max_kappa.point.x) + ", " + n(c.max_kappa.point.y) + "]}" +
            ",\n   \"function_of_x\": {\"is_function\": " + (c.function.is_function ? "true" : "false") +
            ", \"direction\": " + std::to_string(c.function.direction));
    if (!c.function.is_function)
        o.write(", \"segment\": " + std::to_string(c.function.segment) + ", \"u\": " + n(c.function.u) +
                ", \"reason\": " + json_quote(c.function.reason));
    o.write("},\n   \"joints\": [");
    for (std::size_t i = 0; i < c.joints.size(); ++i) {
        const Joint& j = c.joints[i].joint;
        o.write(i ? ",\n     {" : "\n     {");
        o.write("\"segments\": [" + std::to_string(c.joints[i].index) + ", " + std::to_string(c.joints[i].next) + "], \"class\": " + json_quote(j.label()) +
                ", \"c0\": " + (j.c0 ? "true" : "false") + ", \"c1\": " + (j.c1 ? "true" : "false") +
                ", \"c2\": " + (j.c2 ? "true" : "false") + ", \"g1\": " + (j.g1 ? "true" : "false") +
                ", \"g2\": " + (j.g2 ? "true" : "false") + ", \"gap\": " + n(j.gap) + ", \"angle\": " + n(j.angle) +
                ", \"kappa_before\": " + n(j.kappa_a) + ", \"kappa_after\": " + n(j.kappa_b) + "}");
    }
    o.write(c.joints.empty() ? "]}" : "\n   ]}");
}

}  // namespace

void write_info(Output& o, const std::vector<CurveSummary>& curves, const ContinuityTolerance& tol, bool json, int p) {
    for (std::size_t i = 0; i < curves.size(); ++i)
        if (!std::isfinite(curves[i].length)) overflow("curve " + one_based(i) + ": the arc length");
    if (!json) {
        for (std::size_t i = 0; i < curves.size(); ++i) info_text(o, curves[i], i, tol, p > 0 ? p : 8);
        return;
    }
    o.write("{\"schema\": \"" + std::string(kInfoSchema) + "\", \"tolerances\": {\"position\": " + fmt(tol.position, 0, true) + ", \"derivative\": " +
            fmt(tol.derivative, 0, true) + ", \"angle\": " + fmt(tol.angle, 0, true) + ", \"curvature\": " +
            fmt(tol.curvature, 0, true) + "},\n \"curves\": [");
    for (std::size_t i = 0; i < curves.size(); ++i) info_json(o, curves[i], i, p);
    o.write(curves.empty() ? "]}\n" : "\n]}\n");
}

// ---- polylines -----------------------------------------------------------------

void write_polylines(Output& o, const std::vector<PolylineCurve>& curves, PolylineFormat f, int p) {
    auto pair = [&](Vec2 v, char sep) {
        char* b = o.reserve(2 * kMaxNumberChars + 1);
        b = format_number(b, v.x, p);
        *b++ = sep;
        b = format_number(b, v.y, p);
        o.advance(b);
    };
    switch (f) {
    case PolylineFormat::text: {
        bool first = true;
        for (const auto& c : curves)
            for (const auto& pl : c.polylines) {
                if (!first) o.put('\n');
                first = false;
                for (Vec2 v : pl) {
                    pair(v, ' ');
                    o.put('\n');
                }
            }
        return;
    }
    case PolylineFormat::svg: {
        Rect r;
        for (const auto& c : curves)
            for (const auto& pl : c.polylines)
                for (Vec2 v : pl) r.add(v);
        Frame fr = frame_for(r);
        bool y_up = false;
        for (const auto& c : curves) y_up = y_up || c.y_up;
        o.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + svg_document_open(fr, y_up) + "\n");
        for (const auto& c : curves)
            for (std::size_t i = 0; i < c.polylines.size(); ++i) {
                const auto& pl = c.polylines[i];
                bool closed = c.closed[i] && pl.size() > 2;
                o.write(closed ? "<polygon" : "<polyline");
                if (!c.name.empty()) {
                    o.write(" id=\"");
                    o.write(xml_escape(c.name));
                    if (i) o.write("-" + std::to_string(i + 1));
                    o.put('"');
                }
                o.write(" points=\"");
                // A closed polygon repeats no vertex: its last equals its first.
                std::size_t n = closed ? pl.size() - 1 : pl.size();
                for (std::size_t k = 0; k < n; ++k) {
                    if (k) o.put(' ');
                    pair(pl[k], ',');
                }
                o.write("\"/>\n");
            }
        o.write("</g>\n</svg>\n");
        return;
    }
    case PolylineFormat::json: {
        o.write("{\"schema\": \"" + std::string(kFlattenSchema) + "\", \"curves\": [");
        for (std::size_t ci = 0; ci < curves.size(); ++ci) {
            const auto& c = curves[ci];
            o.write(ci ? ",\n  {" : "\n  {");
            o.write("\"name\": " + json_quote(c.name) + ", \"polylines\": [");
            for (std::size_t i = 0; i < c.polylines.size(); ++i) {
                o.write(i ? ",\n    {" : "\n    {");
                o.write(std::string("\"closed\": ") + (c.closed[i] ? "true" : "false") + ", \"points\": [");
                for (std::size_t k = 0; k < c.polylines[i].size(); ++k) {
                    o.write(k ? ",[" : "[");
                    pair(c.polylines[i][k], ',');
                    o.put(']');
                }
                o.write("]}");
            }
            o.write(c.polylines.empty() ? "]}" : "\n  ]}");
        }
        o.write(curves.empty() ? "]}\n" : "\n]}\n");
        return;
    }
    }
}

// ---- distance --------------------------------------------------------------------

void write_distance(Output& o, const DistanceReport& r, bool json, int p) {
    if (!std::isfinite(r.overall.distance)) overflow("the distance");
    bool within = !r.tolerance || r.overall.distance <= *r.tolerance;
    if (json) {
        auto n = [p](double v) { return fmt(v, p, true); };
        o.write("{\"schema\": \"" + std::string(kDistanceSchema) + "\", \"distance\": " + n(r.overall.distance) + ", \"from\": [" + n(r.overall.from.x) + ", " +
                n(r.overall.from.y) + "], \"to\": [" + n(r.overall.to.x) + ", " + n(r.overall.to.y) + "], \"from_input\": " +
                (r.overall.from_a ? "\"A\"" : "\"B\""));
        if (r.tolerance) o.write(", \"tolerance\": " + n(*r.tolerance) + ", \"within\": " + (within ? "true" : "false"));
        o.write(", \"curves\": [");
        for (std::size_t i = 0; i < r.pairs.size(); ++i) {
            o.write(i ? ",\n  {" : "\n  {");
            o.write("\"a\": " + json_quote(r.pairs[i].name_a) + ", \"b\": " + json_quote(r.pairs[i].name_b) +
                    ", \"distance\": " + n(r.pairs[i].distance.distance) + "}");
        }
        o.write(r.pairs.empty() ? "]}\n" : "\n]}\n");
        return;
    }
    int q = p > 0 ? p : 8;
    o.write("distance " + fmt(r.overall.distance, q) + " (from " + fmt(r.overall.from.x, q) + " " + fmt(r.overall.from.y, q) +
            " on " + (r.overall.from_a ? "A" : "B") + " to " + fmt(r.overall.to.x, q) + " " + fmt(r.overall.to.y, q) + ")");
    if (r.tolerance) o.write(std::string(within ? ", within" : ", exceeds") + " tolerance " + fmt(*r.tolerance, q));
    o.put('\n');
    for (std::size_t i = 0; i < r.pairs.size(); ++i) {
        std::string label = r.pairs[i].name_a.empty() && r.pairs[i].name_b.empty()
                                ? ""
                                : " (" + r.pairs[i].name_a + " / " + r.pairs[i].name_b + ")";
        o.write("curve " + one_based(i) + label + " " + fmt(r.pairs[i].distance.distance, q) + "\n");
    }
}

}  // namespace splice::formats
