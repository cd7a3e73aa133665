#include <splice/formats/image_diff.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <utility>

#include <splice/formats/number.hpp>

#include "huge_pages.hpp"

namespace splice::formats {

void allocate_pixels(Image& im, std::size_t bytes, std::uint8_t fill) {
    std::vector<std::uint8_t> v;
    v.reserve(bytes);
    advise_huge_pages(v.data(), bytes);  // before the first touch
    v.assign(bytes, fill);
    im.rgba = std::move(v);
}

namespace {

using Px = const std::uint8_t*;

// Blend a straight RGBA pixel over white: channel * a + 255 * (1 - a).
double blend(int c, double a) { return 255 + (c - 255) * a; }

double luma(double r, double g, double b) { return r * 0.29889531 + g * 0.58662247 + b * 0.11448223; }
double chroma_i(double r, double g, double b) { return r * 0.59597799 - g * 0.27417610 - b * 0.32180189; }
double chroma_q(double r, double g, double b) { return r * 0.21147017 - g * 0.52261711 + b * 0.31114694; }

// pixelmatch's colorDelta: squared YIQ distance (brightness difference only
// when y_only, signed). Pixels are blended over white first.
double color_delta(Px p, Px q, bool y_only) {
    if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2] && p[3] == q[3]) return 0;
    double a1 = p[3] / 255.0, a2 = q[3] / 255.0;
    double r1 = blend(p[0], a1), g1 = blend(p[1], a1), b1 = blend(p[2], a1);
    double r2 = blend(q[0], a2), g2 = blend(q[1], a2), b2 = blend(q[2], a2);
    double y = luma(r1, g1, b1) - luma(r2, g2, b2);
    if (y_only) return y;
    double i = chroma_i(r1, g1, b1) - chroma_i(r2, g2, b2);
    double qd = chroma_q(r1, g1, b1) - chroma_q(r2, g2, b2);
    return 0.5053 * y * y + 0.299 * i * i + 0.1957 * qd * qd;
}

Px at(const Image& im, int x, int y) { return im.rgba.data() + (static_cast<std::size_t>(y) * im.width + x) * 4; }

bool same(Px p, Px q) { return p[0] == q[0] && p[1] == q[1] && p[2] == q[2] && p[3] == q[3]; }

// More than two of the 3×3 neighbours (border counts) equal the pixel.
bool has_many_siblings(const Image& im, int x1, int y1) {
    int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
    int x2 = std::min(x1 + 1, im.width - 1), y2 = std::min(y1 + 1, im.height - 1);
    int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
    Px p = at(im, x1, y1);
    for (int x = x0; x <= x2; ++x)
        for (int y = y0; y <= y2; ++y) {
            if (x == x1 && y == y1) continue;
            if (same(p, at(im, x, y)) && ++zeroes > 2) return true;
        }
    return false;
}

// Whether (x1, y1) of `a` is an anti-aliased edge pixel (pixelmatch's test).
bool antialiased(const Image& a, int x1, int y1, const Image& b) {
    int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
    int x2 = std::min(x1 + 1, a.width - 1), y2 = std::min(y1 + 1, a.height - 1);
    int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
    double lo = 0, hi = 0;
    int lo_x = 0, lo_y = 0, hi_x = 0, hi_y = 0;
    Px p = at(a, x1, y1);
    for (int x = x0; x <= x2; ++x)
        for (int y = y0; y <= y2; ++y) {
            if (x == x1 && y == y1) continue;
            double d = color_delta(p, at(a, x, y), true);
            if (d == 0) {
                if (++zeroes > 2) return false;
            } else if (d < lo) {
                lo = d, lo_x = x, lo_y = y;
            } else if (d > hi) {
                hi = d, hi_x = x, hi_y = y;
            }
        }
    if (lo == 0 || hi == 0) return false;
    return (has_many_siblings(a, lo_x, lo_y) && has_many_siblings(b, lo_x, lo_y)) ||
           (has_many_siblings(a, hi_x, hi_y) && has_many_siblings(b, hi_x, hi_y));
}

bool ignored(const std::vector<IgnoreRect>& rects, int x, int y) {
    for (const auto& r : rects)
        if (x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height) return true;
    return false;
}

void put(Image& im, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    std::uint8_t* p = im.rgba.data() + (static_cast<std::size_t>(y) * im.width + x) * 4;
    p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
}

// Faded grey copy of a pixel (pixelmatch's drawGrayPixel with alpha 0.1).
std::uint8_t faded(Px p) {
    double a = p[3] / 255.0;
    double yv = luma(blend(p[0], a), blend(p[1], a), blend(p[2], a));
    return static_cast<std::uint8_t>(std::lround(255 + (yv - 255) * 0.1));
}

// faded() of the last pixel asked for: a figure is mostly one paper color,
// so this spares the arithmetic on nearly every pixel.
class FadedCache {
public:
    std::uint8_t operator()(Px p) {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        if (v != last_) last_ = v, grey_ = faded(p);
        return grey_;
    }

private:
    static constexpr std::uint8_t kTransparent[4] = {};
    std::uint32_t last_ = 0;  // kTransparent's bytes
    std::uint8_t grey_ = faded(kTransparent);
};

void blit(Image& dst, const Image& src, int ox) {
    for (int y = 0; y < src.height; ++y)
        for (int x = 0; x < src.width; ++x) {
            Px p = at(src, x, y);
            double a = p[3] / 255.0;  // over white, so transparent areas read as paper
            put(dst, ox + x, y, static_cast<std::uint8_t>(std::lround(blend(p[0], a))),
                static_cast<std::uint8_t>(std::lround(blend(p[1], a))),
                static_cast<std::uint8_t>(std::lround(blend(p[2], a))));
        }
}

// The canvas: the inputs' size (overlay), or three panels with 4 px gutters.
Image make_canvas(const Image& actual, const Image& expected, DiffLayout layout, int& w, int& h) {
    w = std::max(actual.width, expected.width);
    h = std::max(actual.height, expected.height);
    Image d;
    d.width = layout == DiffLayout::panels ? expected.width + w + actual.width + 2 * 4 : w;
    d.height = h;
    allocate_pixels(d, static_cast<std::size_t>(d.width) * d.height * 4, 255);
    return d;
}

// The figures of two images of one size, and the overlay drawn into
// `canvas` (null: none), whose rows are `stride` pixels and start at column
// `ox`. The canvas may be actual's own pixels when no neighbour is read (not
// ignore_antialiasing): each pixel is read before it is painted.
void compare_same_size(const Image& actual, const Image& expected, const DiffOptions& o, std::uint8_t* canvas,
                       std::size_t stride, int ox, DiffResult& r) {
    const double max_delta = 35215 * o.threshold * o.threshold;
    double sum_sq = 0;
    FadedCache grey;
    for (int y = 0; y < actual.height; ++y) {
        Px p = at(actual, 0, y), q = at(expected, 0, y);
        std::uint8_t* out = canvas ? canvas + (static_cast<std::size_t>(y) * stride + ox) * 4 : nullptr;
        for (int x = 0; x < actual.width; ++x, p += 4, q += 4) {
            std::uint8_t* px = out ? out + static_cast<std::size_t>(x) * 4 : nullptr;
            auto paint = [px](std::uint8_t cr, std::uint8_t cg, std::uint8_t cb) {
                if (px) px[0] = cr, px[1] = cg, px[2] = cb, px[3] = 255;
            };
            if (!o.ignore.empty() && ignored(o.ignore, x, y)) {
                paint(0, 0, 255);
                continue;
            }
            ++r.compared;
            // The same four bytes (nearly every pixel): no channel differs, equal
            // under any tolerance; nothing to add to the squares.
            if (std::memcmp(p, q, 4) == 0) {
                if (px) {
                    std::uint8_t v = grey(q);
                    paint(v, v, v);
                }
                continue;
            }
            int cd = 0;
            if (p[3] != 0 || q[3] != 0)
                for (int c = 0; c < 4; ++c) {
                    int d = std::abs(p[c] - q[c]);
                    cd = std::max(cd, d);
                    sum_sq += static_cast<double>(d) * d;
                }
            r.max_channel_diff = std::max(r.max_channel_diff, cd);
            bool equal = cd <= o.channel_tolerance || (o.threshold > 0 && color_delta(p, q, false) <= max_delta);
            if (equal) {
                if (px) {
                    std::uint8_t v = grey(q);
                    paint(v, v, v);
                }
                continue;
            }
            if (o.ignore_antialiasing && (antialiased(actual, x, y, expected) || antialiased(expected, x, y, actual))) {
                ++r.antialiased;
                paint(255, 255, 0);
                continue;
            }
            ++r.different;
            paint(255, 0, 0);
        }
    }
    long long all = static_cast<long long>(actual.width) * actual.height;
    r.ratio = all > 0 ? static_cast<double>(r.different) / static_cast<double>(all) : 0;
    r.rmse = r.compared > 0 ? std::sqrt(sum_sq / (4.0 * static_cast<double>(r.compared))) : 0;
    r.psnr = r.rmse > 0 ? 20 * std::log10(255 / r.rmse) : std::numeric_limits<double>::infinity();
}

}  // namespace

DiffResult diff_images(const Image& actual, const Image& expected, const DiffOptions& o, Image* diff, DiffLayout layout) {
    DiffResult r;
    int w = 0, h = 0;
    if (diff) *diff = make_canvas(actual, expected, layout, w, h);
    const bool panels = layout == DiffLayout::panels;
    const int mid = panels ? expected.width + 4 : 0;
    if (diff && panels) {
        blit(*diff, expected, 0);
        blit(*diff, actual, mid + std::max(actual.width, expected.width) + 4);
    }
    if (actual.width != expected.width || actual.height != expected.height) {
        r.same_size = false;
        long long all = static_cast<long long>(std::max(actual.width, expected.width)) *
                        std::max(actual.height, expected.height);
        r.different = r.compared = all;
        r.ratio = 1;
        r.max_channel_diff = 255;
        r.rmse = 255;
        if (diff)
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) put(*diff, mid + x, y, 255, 0, 0);
        return r;
    }
    compare_same_size(actual, expected, o, diff ? diff->rgba.data() : nullptr, diff ? diff->width : 0, mid, r);
    return r;
}

DiffResult diff_images_over(Image& actual, const Image& expected, const DiffOptions& o, DiffLayout layout) {
    if (layout != DiffLayout::overlay || o.ignore_antialiasing || actual.width != expected.width ||
        actual.height != expected.height) {
        Image diff;
        DiffResult r = diff_images(actual, expected, o, &diff, layout);
        actual = std::move(diff);
        return r;
    }
    DiffResult r;
    compare_same_size(actual, expected, o, actual.rgba.data(), static_cast<std::size_t>(actual.width), 0, r);
    return r;
}

bool within_limits(const DiffResult& r, const DiffLimits& l) {
    if (!r.same_size) return false;
    bool any = l.max_diff_pixels >= 0 || l.max_diff_ratio >= 0;
    if (!any) return r.different == 0;
    if (l.max_diff_pixels >= 0 && r.different > l.max_diff_pixels) return false;
    if (l.max_diff_ratio >= 0 && r.ratio > l.max_diff_ratio) return false;
    return true;
}

bool identical(const DiffResult& r) { return r.same_size && r.max_channel_diff == 0; }

std::optional<DiffLayout> parse_diff_layout(std::string_view name) { return parse_choice(kDiffLayouts, name); }

std::string describe(const DiffResult& r, bool pass, const Image& a, const Image& e, const DiffLimits& l) {
    // "equal within the limits" when pixels differ but no more than allowed:
    // plain "equal" beside 1,618 differing pixels would say what is not so.
    std::string s = !pass ? "different" : r.different > 0 ? "equal within the limits" : "equal";
    if (!r.same_size)
        return s + ": sizes differ (actual " + std::to_string(a.width) + "x" + std::to_string(a.height) +
               ", expected " + std::to_string(e.width) + "x" + std::to_string(e.height) + ")";
    s += ": " + std::to_string(r.different) + " pixel" + (r.different == 1 ? "" : "s") + " differ (" +
         number_string(100 * r.ratio, 4) + "%)";
    // The limit that failed, so that a log says how far off the image is.
    if (!pass && l.max_diff_pixels >= 0 && r.different > l.max_diff_pixels)
        s += ", more than the " + std::to_string(l.max_diff_pixels) + " allowed (max-diff-pixels)";
    else if (!pass && l.max_diff_ratio >= 0 && r.ratio > l.max_diff_ratio)
        s += ", more than the " + number_string(100 * l.max_diff_ratio, 4) + "% allowed (max-diff-ratio)";
    if (r.antialiased > 0) s += ", " + std::to_string(r.antialiased) + " anti-aliased ignored";
    // Identical pixels have no finite PSNR; say so in words (no output of
    // splice ever contains "inf" or "nan").
    s += ", max channel diff " + std::to_string(r.max_channel_diff) + ", RMSE " + number_string(r.rmse, 4) + ", PSNR " +
         (std::isinf(r.psnr) ? std::string("unbounded (identical pixels)") : number_string(r.psnr, 4) + " dB");
    return s;
}

std::string describe_json(const DiffResult& r, bool pass, const Image& a, const Image& e, const DiffOptions& o,
                          const DiffLimits& l) {
    auto b = [](bool v) { return std::string(v ? "true" : "false"); };
    auto size = [](const Image& im) {
        std::string t = "[";  // appends: one operator+ chain trips a false -Wrestrict in g++ 12
        t += std::to_string(im.width);
        t += ", ";
        t += std::to_string(im.height);
        t += ']';
        return t;
    };
    std::string ignore = "[";
    for (std::size_t i = 0; i < o.ignore.size(); ++i) {
        const IgnoreRect& g = o.ignore[i];
        ignore += (i ? ", [" : "[") + std::to_string(g.x) + ", " + std::to_string(g.y) + ", " + std::to_string(g.width) +
                  ", " + std::to_string(g.height) + "]";
    }
    ignore += "]";
    std::string s = "{\"schema\": \"" + std::string(kCompareSchema) + "\", \"pass\": " + b(pass) +
                    ", \"identical\": " + b(identical(r)) + ", \"same_size\": " + b(r.same_size) +
                    ", \"actual_size\": " + size(a) + ", \"expected_size\": " + size(e) +
                    ", \"different_pixels\": " + std::to_string(r.different) + ", \"ratio\": " + number_string(r.ratio, 6) +
                    ", \"antialiased_ignored\": " + std::to_string(r.antialiased) +
                    ", \"compared_pixels\": " + std::to_string(r.compared) +
                    ", \"max_channel_diff\": " + std::to_string(r.max_channel_diff) + ", \"rmse\": " + number_string(r.rmse, 6) +
                    ", \"psnr\": " + (std::isinf(r.psnr) ? std::string("null") : number_string(r.psnr, 6)) +
                    ", \"limits\": {\"threshold\": " + number_string(o.threshold, 6) +
                    ", \"channel_tolerance\": " + std::to_string(o.channel_tolerance) +
                    ", \"max_diff_pixels\": " + (l.max_diff_pixels >= 0 ? std::to_string(l.max_diff_pixels) : "null") +
                    ", \"max_diff_ratio\": " + (l.max_diff_ratio >= 0 ? number_string(l.max_diff_ratio, 6) : std::string("null")) +
                    ", \"ignore_antialiasing\": " + b(o.ignore_antialiasing) + ", \"ignore\": " + ignore + "}}";
    return s;
}

}  // namespace splice::formats
