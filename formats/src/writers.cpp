#include <splice/formats/writers.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include <splice/formats/errors.hpp>
#include <splice/formats/number.hpp>
#include <splice/formats/scene.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/text.hpp>
#include <splice/frame.hpp>

namespace splice::formats {
namespace {

// Path data from segments: "M x y C x y x y x y … Z", the M written at a
// subpath's first segment. Shared by the svg and path writers.
// With a MinPathOut the segments go there, written by flush at the curve's end.
class PathData {
public:
    PathData(PathDataOut& exact, MinPathOut* min) : exact_(exact), min_(min), d_(min ? static_cast<PathSink&>(*min) : exact) {}
    void begin(bool closed, std::string_view name) {
        exact_.restart();
        name_ = name;
        closed_ = closed;
        started_ = false;
    }
    void start(Vec2 p) {
        if (!started_) d_.move_to(p);
        started_ = true;
    }
    void cubic(const CubicBezier& c) {
        start(c.p0);
        d_.cubic_to(c.p1, c.p2, c.p3);
    }
    void line(Vec2 a, Vec2 b) {
        start(a);
        d_.line_to(b);
    }
    void end() {
        if (closed_ && started_) d_.close();
    }
    // The end of the curve's `d`.
    void finish_curve() {
        end();
        if (min_) min_->flush(exact_.out(), name_);
    }
    const MinifyReport* report() const { return min_ ? &min_->report() : nullptr; }
    // The flag of the subpath being written, known only at its end.
    void set_closed(bool closed) { closed_ = closed; }
    // Ends a subpath and starts another: the next segment writes its own M.
    void next(bool closed) {
        end();
        closed_ = closed;
        started_ = false;
    }

private:
    PathDataOut& exact_;
    MinPathOut* min_;
    PathSink& d_;
    std::string name_;
    bool closed_ = false, started_ = false;
};

class PathWriter final : public CurveWriter {
public:
    PathWriter(Output& out, const WriterOptions& o)
        : n_(out, o.precision), min_(o.max_error > 0 ? std::make_unique<MinPathOut>(o.max_error, o.measure_max_error) : nullptr), d_(n_, min_.get()) {}
    void begin_curve(const CurveInfo& info) override { d_.begin(info.params.closed, info.name); }
    void segment(const CubicBezier& c) override { d_.cubic(c); }
    void line(Vec2 a, Vec2 b) override { d_.line(a, b); }
    void next_subpath(bool closed) override { d_.next(closed); }
    bool closes_late() const override { return true; }
    void subpath_closed(bool closed) override { d_.set_closed(closed); }
    void end_curve() override {
        d_.finish_curve();
        n_.out().put('\n');
    }
    void finish() override {}
    const MinifyReport* minify_report() const override { return d_.report(); }

private:
    PathDataOut n_;
    std::unique_ptr<MinPathOut> min_;
    PathData d_;
};

class SvgWriter final : public CurveWriter {
public:
    // Room for the <svg> and <g> start tags, filled in by finish().
    static constexpr std::size_t kHeaderRoom = 400;

    SvgWriter(Output& out, const WriterOptions& o)
        : n_(out, o.precision), min_(o.max_error > 0 ? std::make_unique<MinPathOut>(o.max_error, o.measure_max_error) : nullptr), d_(n_, min_.get()),
          margin_(o.margin) {
        y_up_option_ = o.y_up;
        frame_ = o.frame;
        out.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        header_at_ = out.offset();
        out.write(std::string(kHeaderRoom, ' '));
        out.put('\n');
    }
    void begin_curve(const CurveInfo& info) override {
        Output& o = n_.out();
        if (info.style.y_up) y_up_ = *info.style.y_up;
        if (!frame_) frame_ = info.style.frame;
        if (info.style.width) width_ = info.style.width, height_ = info.style.height;
        o.write("<path");
        if (!info.name.empty()) {
            o.write(" id=\"");
            o.write(xml_escape(info.name));
            o.put('"');
        }
        write_style(info.style);
        o.write(" d=\"");
        d_.begin(info.params.closed, info.name);
    }
    void segment(const CubicBezier& c) override {
        bounds_.add(tight_bounds(c));
        d_.cubic(c);
    }
    void line(Vec2 a, Vec2 b) override {
        bounds_.add(a);
        bounds_.add(b);
        d_.line(a, b);
    }
    void next_subpath(bool closed) override { d_.next(closed); }
    bool closes_late() const override { return true; }
    void subpath_closed(bool closed) override { d_.set_closed(closed); }
    void end_curve() override {
        d_.finish_curve();
        n_.out().write("\"/>\n");
    }
    const MinifyReport* minify_report() const override { return d_.report(); }
    void finish() override {
        Output& o = n_.out();
        o.write("</g>\n</svg>\n");
        Frame f = frame_for(bounds_, margin_);
        if (frame_) f = Frame{frame_->x0, frame_->y0, frame_->x1 - frame_->x0, frame_->y1 - frame_->y0};
        if (!f.is_finite())
            throw Error(kExitData, o.name() + ": arithmetic overflow: the curves span more than the double range, "
                                             "so no SVG frame (viewBox) can hold them");
        SvgOpening open = svg_document_open(f, y_up_option_.value_or(y_up_), width_, height_);
        std::string& h = open.text;
        if (h.size() > kHeaderRoom) throw Error(kExitSoftware, o.name() + ": SVG header too long");
        h.resize(kHeaderRoom, ' ');
        o.patch(header_at_, h);
        // Pens with a unit, in input units now that the scale is known.
        for (const Pending& p : pending_) {
            std::string a;
            if (p.width) a = " stroke-width=\"" + number_string(p.width->user(open.pen_scale)) + "\"";
            if (!p.dash.empty()) {
                std::string d;
                for (const Length& v : p.dash) d += (d.empty() ? "" : " ") + number_string(v.user(open.pen_scale));
                a += " stroke-dasharray=\"" + d + "\"";
            }
            if (a.size() > p.room) throw Error(kExitSoftware, o.name() + ": SVG pen attribute too long");
            a.resize(p.room, ' ');
            o.patch(p.at, a);
        }
    }

private:
    // The .pts style directives as presentation attributes (what `render`
    // draws), colors as #rrggbb plus an opacity for SVG 1.1 renderers.
    void write_style(const CurveStyle& st) {
        Output& o = n_.out();
        auto paint = [&](const char* name, const std::optional<Paint>& p) {
            if (!p) return;
            std::string hex = p->none ? "none" : to_hex(Color{p->color.r, p->color.g, p->color.b, 1});
            o.write(std::string(" ") + name + "=\"" + hex + "\"");
            if (!p->none && p->color.a < 1) o.write(std::string(" ") + name + "-opacity=\"" + number_string(p->color.a) + "\"");
        };
        paint("stroke", st.stroke);
        paint("fill", st.fill);
        // Lengths with a unit are written by finish(), in room kept here.
        Pending later;
        if (st.stroke_width && st.stroke_width->on_output()) later.width = st.stroke_width;
        else if (st.stroke_width) o.write(" stroke-width=\"" + number_string(st.stroke_width->value) + "\"");
        if (st.dash && !st.dash->empty() && st.dash->front().on_output()) later.dash = *st.dash;
        else if (st.dash) {
            std::string d;
            for (const Length& v : *st.dash) {
                if (!d.empty()) d += ' ';
                d += number_string(v.value);
            }
            o.write(" stroke-dasharray=\"" + (d.empty() ? std::string("none") : d) + "\"");
        }
        if (later.width || !later.dash.empty()) {
            later.at = o.offset();
            later.room = (later.width ? 16 + kMaxNumberChars : 0) + (later.dash.empty() ? 0 : 20) +
                         later.dash.size() * (1 + kMaxNumberChars);
            o.write(std::string(later.room, ' '));
            pending_.push_back(std::move(later));
        }
    }

    struct Pending {
        std::size_t at = 0, room = 0;
        std::optional<Length> width;
        std::vector<Length> dash;
    };
    std::vector<Pending> pending_;
    bool y_up_ = false;
    std::optional<bool> y_up_option_;
    std::optional<CurveStyle::Region> frame_;
    std::optional<Length> width_, height_;

    PathDataOut n_;
    std::unique_ptr<MinPathOut> min_;
    PathData d_;
    std::optional<double> margin_;
    std::size_t header_at_ = 0;
    Rect bounds_;
};

// #rrggbb, or #rgb when each pair repeats its digit.
std::string short_hex(const Color& c) {
    std::string h = to_hex(Color{c.r, c.g, c.b, 1});
    if (h.size() == 7 && h[1] == h[2] && h[3] == h[4] && h[5] == h[6]) return std::string{'#', h[1], h[3], h[5]};
    return h;
}

// convert --max-error's SVG: only what a reader needs to draw the same
// picture. No XML declaration, comments, version or padding; the pen and
// paint shared by all paths on <svg> itself (no <g>), colors as #rgb where
// they can be, stroke-linejoin only when some subpath has a joint; a y-up
// figure's flip applied to the coordinates (no transform); viewBox edges
// the shortest numbers within the tolerance (outwards, so nothing drawn
// leaves the view), the pen width within it and within 1/200 of the pen.
// The curves are held until finish(), which knows the frame, then each `d`
// is written by MinPathOut.
class MinSvgWriter final : public CurveWriter {
public:
    MinSvgWriter(Output& out, const WriterOptions& o)
        : out_(out), min_(o.max_error, o.measure_max_error), tol_(o.max_error), tol_length_(o.max_error_length),
          margin_(o.margin), y_up_option_(o.y_up), frame_(o.frame) {}
    void begin_curve(const CurveInfo& info) override {
        if (info.style.y_up) y_up_ = *info.style.y_up;
        if (!frame_) frame_ = info.style.frame;
        if (info.style.width) width_ = info.style.width, height_ = info.style.height;
        curves_.push_back({info.name, info.style, {}});
        closed_ = info.params.closed;
        started_ = false;
        segments_ = 0;
    }
    void segment(const CubicBezier& c) override {
        bounds_.add(tight_bounds(c));
        start(c.p0);
        curves_.back().ops.push_back({'C', c.p1, c.p2, c.p3});
    }
    void line(Vec2 a, Vec2 b) override {
        bounds_.add(a);
        bounds_.add(b);
        start(a);
        curves_.back().ops.push_back({'L', {}, {}, b});
    }
    void next_subpath(bool closed) override {
        end();
        closed_ = closed;
        started_ = false;
        segments_ = 0;
    }
    bool closes_late() const override { return true; }
    void subpath_closed(bool closed) override { closed_ = closed; }
    void end_curve() override { end(); }
    const MinifyReport* minify_report() const override { return &min_.report(); }
    void finish() override {
        Frame f = frame_for(bounds_, margin_);
        if (frame_) f = Frame{frame_->x0, frame_->y0, frame_->x1 - frame_->x0, frame_->y1 - frame_->y0};
        if (!f.is_finite())
            throw Error(kExitData, out_.name() + ": arithmetic overflow: the curves span more than the double range, "
                                                "so no SVG frame (viewBox) can hold them");
        SvgFrame s = svg_frame(f, width_, height_);
        const Frame& v = s.view;
        if (tol_length_) min_.set_tolerance(tol_ = tol_length_->user(s.pen_scale));
        // Outwards by at most tol: x0, y0 down, x1, y1 up.
        std::string x0 = shortest_decimal_in(v.x - tol_, v.x, v.x), y0 = shortest_decimal_in(v.y - tol_, v.y, v.y);
        double ax = std::strtod(x0.c_str(), nullptr), ay = std::strtod(y0.c_str(), nullptr);
        double w = v.x + v.width - ax, h = v.y + v.height - ay;
        double pen = kDefaultPenPx / s.pen_scale;
        // The pen's edge moves by at most half of this: within TOL, and within 1/200 of the pen.
        double pen_slack = std::min(tol_, pen / 200);
        // The stroke most paths draw with goes on <svg> (a path without one draws black).
        std::map<std::string, int> strokes;
        for (const Curve& c : curves_) ++strokes[stroke_of(c.style)];
        if (!strokes.empty())
            shared_stroke_ = std::max_element(strokes.begin(), strokes.end(),
                                              [](const auto& a, const auto& b) { return a.second < b.second; })->first;
        out_.write("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + s.width + "\" height=\"" + s.height + "\" viewBox=\"" +
                   x0 + ' ' + y0 + ' ' + shortest_decimal_in(w, w + tol_, w) + ' ' + shortest_decimal_in(h, h + tol_, h) +
                   "\"" + (s.stretched ? " preserveAspectRatio=\"none\"" : "") +
                   " fill=\"none\" stroke=\"" + shared_stroke_ + "\" stroke-width=\"" + shortest_decimal_in(pen - pen_slack, pen + pen_slack, pen) +
                   "\" stroke-linecap=\"round\"" + (joints_ ? " stroke-linejoin=\"round\"" : "") + ">");
        const bool flip = y_up_option_.value_or(y_up_);
        for (const Curve& c : curves_) {
            out_.write("<path");
            if (!c.name.empty()) out_.write(" id=\"" + xml_escape(c.name) + "\"");
            write_style(c.style, s.pen_scale);
            out_.write(" d=\"");
            for (const Op& op : c.ops) {
                switch (op.kind) {
                case 'M': min_.move_to(op.p); break;
                case 'L': min_.line_to(op.p); break;
                case 'C': min_.cubic_to(op.c1, op.c2, op.p); break;
                default: min_.close(); break;
                }
            }
            if (flip) min_.flip_y(2 * v.y + v.height);
            min_.flush(out_, c.name);
            out_.write("\"/>");
        }
        out_.write("</svg>\n");
    }

private:
    struct Op {
        char kind;  // M L C Z
        Vec2 c1, c2, p;
    };
    struct Curve {
        std::string name;
        CurveStyle style;
        std::vector<Op> ops;
    };
    void start(Vec2 p) {
        if (!started_) curves_.back().ops.push_back({'M', {}, {}, p});
        started_ = true;
        if (++segments_ > 1) joints_ = true;
    }
    void end() {
        if (closed_ && started_) curves_.back().ops.push_back({'Z', {}, {}, {}}), joints_ = true;
    }
    static std::string paint_value(const Paint& p) { return p.none ? std::string("none") : short_hex(p.color); }
    static std::string stroke_of(const CurveStyle& st) { return st.stroke ? paint_value(*st.stroke) : "#000"; }
    void write_style(const CurveStyle& st, double pen_scale) {
        auto paint = [&](const char* name, const std::optional<Paint>& p) {
            if (!p) return;
            out_.write(std::string(" ") + name + "=\"" + paint_value(*p) + "\"");
            if (!p->none && p->color.a < 1) out_.write(std::string(" ") + name + "-opacity=\"" + number_string(p->color.a) + "\"");
        };
        if (std::string stroke = stroke_of(st); stroke != shared_stroke_) out_.write(" stroke=\"" + stroke + "\"");
        if (st.stroke && !st.stroke->none && st.stroke->color.a < 1)
            out_.write(" stroke-opacity=\"" + number_string(st.stroke->color.a) + "\"");
        paint("fill", st.fill);
        auto user = [&](const Length& l) { return number_string(l.on_output() ? l.user(pen_scale) : l.value); };
        if (st.stroke_width) out_.write(" stroke-width=\"" + user(*st.stroke_width) + "\"");
        if (st.dash) {
            std::string d;
            for (const Length& v : *st.dash) d += (d.empty() ? "" : " ") + user(v);
            out_.write(" stroke-dasharray=\"" + (d.empty() ? std::string("none") : d) + "\"");
        }
    }

    Output& out_;
    MinPathOut min_;
    double tol_;
    std::optional<Length> tol_length_;
    std::optional<double> margin_;
    std::optional<bool> y_up_option_;
    std::optional<CurveStyle::Region> frame_;
    std::optional<Length> width_, height_;
    bool y_up_ = false, closed_ = false, started_ = false, joints_ = false;
    long long segments_ = 0;
    std::vector<Curve> curves_;
    std::string shared_stroke_ = "#000";
    Rect bounds_;
};

class BezierWriter final : public CurveWriter {
public:
    BezierWriter(Output& out, const WriterOptions& o) : n_(out, o.precision) {}
    void begin_curve(const CurveInfo&) override {
        if (curves_++ > 0) n_.out().put('\n');
    }
    void segment(const CubicBezier& c) override {
        n_.pair(c.p0);
        n_.out().put(' ');
        n_.pair(c.p1);
        n_.out().put(' ');
        n_.pair(c.p2);
        n_.out().put(' ');
        n_.pair(c.p3);
        n_.out().put('\n');
    }
    void end_curve() override {}
    void finish() override {}

private:
    PathDataOut n_;
    long long curves_ = 0;
};

class JsonWriter final : public CurveWriter {
public:
    JsonWriter(Output& out, const WriterOptions& o) : n_(out, o.precision) {
        out.write("{\"schema\": \"" + std::string(kCurvesSchema) + "\", \"curves\": [");
    }
    void begin_curve(const CurveInfo& info) override {
        Output& o = n_.out();
        o.write(curves_++ > 0 ? ",\n  {" : "\n  {");
        o.write("\"name\": " + json_quote(info.name) + ", \"basis\": " + json_quote(info.basis->name) +
                ", \"closed\": " + (info.params.closed ? "true" : "false") + ", \"segments\": [");
        segments_ = 0;
    }
    void segment(const CubicBezier& c) override {
        Output& o = n_.out();
        o.write(segments_++ > 0 ? ",\n    [" : "\n    [");
        n_.pair(c.p0, ',');
        o.put(',');
        n_.pair(c.p1, ',');
        o.put(',');
        n_.pair(c.p2, ',');
        o.put(',');
        n_.pair(c.p3, ',');
        o.put(']');
    }
    void accuracy(const Accuracy& a) override { accuracy_ = a; }
    void end_curve() override {
        Output& o = n_.out();
        o.write(segments_ > 0 ? "\n  ]" : "]");
        // Approximated curves: the tolerance used and the measured worst
        // error of the cubics against the exact curve. Curves of bases that
        // are exact by construction carry neither.
        if (accuracy_) {
            o.write(", \"tolerance\": ");
            n_.number(accuracy_->tolerance);
            o.write(", \"max_error\": ");
            n_.number(accuracy_->max_error);
        }
        o.put('}');
        accuracy_.reset();
    }
    void finish() override { n_.out().write(curves_ > 0 ? "\n]}\n" : "]}\n"); }

private:
    PathDataOut n_;
    long long curves_ = 0, segments_ = 0;
    std::optional<Accuracy> accuracy_;
};

}  // namespace

void PathDataOut::separate() {
    if (any_) out_.put(' ');
    any_ = true;
}

void PathDataOut::number(double v) {
    char* p = out_.reserve(kMaxNumberChars);
    out_.advance(format_number(p, v, precision_));
}

void PathDataOut::pair(Vec2 p, char separator) {
    number(p.x);
    out_.put(separator);
    number(p.y);
}

void PathDataOut::command(char letter, Vec2 p) {
    separate();
    out_.put(letter);
    pair(p);
}

// The hot path of convert: one reserve for the whole command, not one per
// number and separator.
void PathDataOut::cubic_to(Vec2 c1, Vec2 c2, Vec2 p) {
    char* at = out_.reserve(2 + 6 * (kMaxNumberChars + 1));
    if (any_) *at++ = ' ';
    any_ = true;
    *at++ = 'C';
    const double v[6] = {c1.x, c1.y, c2.x, c2.y, p.x, p.y};
    for (int i = 0; i < 6; ++i) {
        if (i > 0) *at++ = ' ';
        at = format_number(at, v[i], precision_);
    }
    out_.advance(at);
}

void PathDataOut::close() {
    separate();
    out_.put('Z');
}

namespace {
// A `size` length as SVG writes it: its number and unit ("8cm", "400").
std::string svg_length(const Length& l) {
    static const char* const names[] = {"", "", "pt", "mm", "cm", "in"};
    return number_string(l.value) + names[static_cast<int>(l.unit)];
}
}  // namespace

std::string svg_document_open(const Frame& f, bool y_up) { return svg_document_open(f, y_up, {}, {}).text; }

SvgFrame svg_frame(const Frame& frame, const std::optional<Length>& width, const std::optional<Length>& height) {
    NaturalView v = natural_view(frame);
    SvgFrame r{v.frame, number_string(v.width), number_string(v.height), false, v.scale};
    if (width && height) {  // stretched into W x H, as render -w W -h H; pens at the larger side's scale
        r.width = svg_length(*width);
        r.height = svg_length(*height);
        r.stretched = true;
        r.view = frame;
        r.pen_scale = frame.width >= frame.height ? width->px() / frame.width : height->px() / frame.height;
    }
    return r;
}

SvgOpening svg_document_open(const Frame& frame, bool y_up, const std::optional<Length>& width,
                             const std::optional<Length>& height) {
    SvgFrame s = svg_frame(frame, width, height);
    const Frame& f = s.view;
    std::string flip = y_up ? " transform=\"matrix(1 0 0 -1 0 " + number_string(2 * f.y + f.height) + ")\"" : "";
    return {"<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + s.width + "\" height=\"" + s.height +
                "\" viewBox=\"" + number_string(f.x) + ' ' + number_string(f.y) + ' ' + number_string(f.width) + ' ' +
                number_string(f.height) + "\"" + (s.stretched ? " preserveAspectRatio=\"none\"" : "") +
                ">\n<g fill=\"none\" stroke=\"#000000\" stroke-width=\"" + number_string(kDefaultPenPx / s.pen_scale) +
                "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"" + flip + ">",
            s.pen_scale};
}

std::unique_ptr<CurveWriter> make_writer(OutputFormat format, Output& out, const WriterOptions& options) {
    switch (format) {
    case OutputFormat::svg:
        if (options.max_error > 0 || options.max_error_length) return std::make_unique<MinSvgWriter>(out, options);
        return std::make_unique<SvgWriter>(out, options);
    case OutputFormat::path: return std::make_unique<PathWriter>(out, options);
    case OutputFormat::bezier: return std::make_unique<BezierWriter>(out, options);
    case OutputFormat::json: return std::make_unique<JsonWriter>(out, options);
    }
    return nullptr;
}

bool is_streamable(OutputFormat format) { return format != OutputFormat::svg; }

std::optional<OutputFormat> parse_format(std::string_view name) { return parse_choice(kOutputFormats, name); }

std::optional<OutputFormat> format_for_path(std::string_view path) {
    static constexpr std::pair<std::string_view, OutputFormat> kExtensions[] = {
        {".svg", OutputFormat::svg},       {".json", OutputFormat::json}, {".bezier", OutputFormat::bezier},
        {".txt", OutputFormat::bezier},    {".path", OutputFormat::path}, {".d", OutputFormat::path},
    };
    for (const auto& [ext, format] : kExtensions)
        if (has_extension(path, ext)) return format;
    return std::nullopt;
}

void write_fitted_pts(Output& out, const std::vector<FittedCurve>& curves, std::string_view comment, int precision,
                      bool as_bspline) {
    out.write("# ");
    out.write(comment);
    out.write("\n");
    auto point = [&](Vec2 v) {
        out.write(number_string(v.x, precision));
        out.put(' ');
        out.write(number_string(v.y, precision));
        out.put('\n');
    };
    std::size_t index = 0;
    for (const auto& c : curves) {
        for (const auto& f : c.parts) {
            ++index;
            out.write("\ncurve");
            if (!c.name.empty()) {
                out.put(' ');
                out.write(c.name);
                if (c.parts.size() > 1) {
                    out.put('-');
                    out.write(std::to_string(index));
                }
            }
            out.put('\n');
            if (as_bspline && !f.control.empty()) {
                out.write("basis bspline\n");
                if (f.closed && f.knots.empty()) out.write("closed\n");
                if (!f.knots.empty()) {
                    out.write("knots");
                    for (double t : f.knots) {
                        out.put(' ');
                        out.write(number_string(t, precision));
                    }
                    out.write("\n");
                }
                for (Vec2 v : f.control) point(v);
                continue;
            }
            out.write("basis bezier-spline\n");
            if (f.closed && f.segments.size() > 1) out.write("closed\n");
            for (std::size_t i = 0; i < f.segments.size(); ++i) {
                const auto& s = f.segments[i];
                if (i == 0) point(s.p0);
                point(s.p1);
                point(s.p2);
                if (!(f.closed && f.segments.size() > 1 && i + 1 == f.segments.size())) point(s.p3);
            }
        }
    }
}

}  // namespace splice::formats
