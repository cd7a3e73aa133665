// PNG output drawn in horizontal bands; see tiles.hpp.
#include "tiles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <atomic>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <splice/ascii.hpp>

#include "guarded.hpp"
#include "png_codec.hpp"
#include "surface.hpp"

namespace splice::formats::graphics {
namespace {

// (c·255 + a/2) / a, capped at 255, for every alpha a > 0 and channel c (the
// division of image_of) as a multiplication: with m = ⌈2³²/a⌉, (x·m) >> 32 is
// ⌊x/a⌋ for every x < 2¹⁶ (the error x·(m − 2³²/a)/2³² < 2⁻¹⁶ stays below the
// 1/a a quotient's fraction leaves), and x ≤ 255·255 + 127. 256 divisions to
// set up, far cheaper at start-up than a 64 KiB quotient table; unit_tiles
// checks every a and c against the division.
struct Unpremultiply {
    std::array<std::uint64_t, 256> reciprocal{};
    Unpremultiply() {
        for (std::uint64_t a = 1; a < 256; ++a) reciprocal[a] = ((std::uint64_t{1} << 32) + a - 1) / a;
    }
};

const Unpremultiply& unpremultiply_table() {
    static const Unpremultiply t;
    return t;
}

// Surface rows [y0, y1) (premultiplied ARGB32, `stride` bytes apart, row y0
// at `data`) as PNG scanlines at raw + y·(1 + width·4): the first filtered
// "none" (the row above is another band's), the others "up"; all "none" at
// level 0. `straight`: room for two rows of straight RGBA.
void scanlines(const unsigned char* data, int stride, int width, int y0, int y1, int level, std::uint8_t* straight,
               std::uint8_t* raw) {
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    std::uint8_t* cur = straight;
    std::uint8_t* up = cur + row;
    for (int y = y0; y < y1; ++y) {
        std::uint8_t* o = raw + static_cast<std::size_t>(y) * (row + 1);
        const auto* px = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y - y0) * stride);
        if (level == 0 || y == y0) {
            o[0] = 0;
            unpremultiply(px, o + 1, static_cast<std::size_t>(width));
            if (level != 0) std::memcpy(up, o + 1, row);
            continue;
        }
        o[0] = 2;
        unpremultiply(px, cur, static_cast<std::size_t>(width));
        png::subtract_row(o + 1, cur, up, row);
        std::swap(cur, up);
    }
}

// One worker: its own band surface (reused, cleared per band) and painter.
struct Worker {
    int width, rows;
    HugeBuffer pixels;  // zero from the kernel (huge_pages.hpp)
    Surface surface;
    bool fresh = false;  // the surface is still the kernel's zeros
    std::vector<std::uint8_t> straight;  // two rows of straight RGBA: this one and the one above

    Worker(int w, int r) : width(w), rows(r) { straight.resize(static_cast<std::size_t>(w) * 8); }

    void make_surface(int h) {
        surface.reset();
        const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, width);
        pixels = HugeBuffer(static_cast<std::size_t>(stride) * h);
        surface.reset(cairo_image_surface_create_for_data(pixels.get(), CAIRO_FORMAT_ARGB32, width, h, stride));
        check_cairo(cairo_surface_status(surface.get()), "band surface");
        fresh = true;
    }

    // Draws band rows [y0, y1) and writes their scanlines into `raw`.
    void band(const BandPainter& paint, int y0, int y1, int level, std::uint8_t* raw) {
        // The last, shorter band gets its own height: no surface reaches past the picture.
        if (!surface || y1 - y0 != cairo_image_surface_get_height(surface.get())) make_surface(y1 - y0);
        cairo_surface_t* s = surface.get();
        cairo_surface_flush(s);
        unsigned char* data = cairo_image_surface_get_data(s);
        const int stride = cairo_image_surface_get_stride(s);
        if (!fresh) std::memset(data, 0, static_cast<std::size_t>(stride) * (y1 - y0));  // transparent, as a new surface
        fresh = false;
        cairo_surface_mark_dirty(s);
        {
            Context cr(cairo_create(s));
            check_cairo(cairo_status(cr.get()), "context");
            cairo_translate(cr.get(), 0, -y0);
            paint(cr.get());
            check_cairo(cairo_status(cr.get()), "drawing");
        }
        cairo_surface_flush(s);
        check_cairo(cairo_surface_status(s), "drawing");
        scanlines(data, stride, width, y0, y1, level, straight.data(), raw);
    }
};

// Rows [lo, hi) of a premultiplied surface of `width` pixels a row, turned
// into PNG scanlines where they lie (the scanline y at y·(row + 1), the
// surface row y at y·row): bottom-up, each surface row read before the
// scanlines above it overwrite it. `first`/`above`: copies of rows lo and
// lo − 1 when another thread is overwriting them.
void scanlines_in_place(unsigned char* data, int width, int lo, int hi, int level, const std::uint32_t* first,
                        const std::uint32_t* above) {
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    std::vector<std::uint8_t> scratch(2 * row);
    std::uint8_t* cur = scratch.data();
    std::uint8_t* up = cur + row;
    auto source = [&](int y) {
        if (y == lo && first) return first;
        if (y == lo - 1 && above) return above;
        return reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * row);
    };
    if (hi > lo) unpremultiply(source(hi - 1), cur, static_cast<std::size_t>(width));
    for (int y = hi - 1; y >= lo; --y) {
        std::uint8_t* o = data + static_cast<std::size_t>(y) * (row + 1);
        if (y > 0) unpremultiply(source(y - 1), up, static_cast<std::size_t>(width));  // this row's "up", the next row
        if (y == 0 || level == 0) {
            o[0] = 0;
            std::memcpy(o + 1, cur, row);
        } else {
            o[0] = 2;
            png::subtract_row(o + 1, cur, up, row);
        }
        std::swap(cur, up);
    }
}

// One surface (a small picture, or one a band cannot draw exactly): drawn,
// then its memory becomes the scanlines (no second 64 MiB for a 4096²
// picture), converted by two threads where the rows allow.
void render_png_whole(int width, int height, const BandPainter& paint, double dpi, int level, std::string& out) {
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, width);
    if (stride < 0 || static_cast<std::size_t>(stride) != row) fail(70, "PNG writer: the image is too wide");
    HugeBuffer pixels(row * height + height);  // a scanline is one byte longer than a row
    {
        Surface s(
            cairo_image_surface_create_for_data(pixels.get(), CAIRO_FORMAT_ARGB32, width, height, stride));
        check_cairo(cairo_surface_status(s.get()), "surface");
        {
            Context cr(cairo_create(s.get()));
            check_cairo(cairo_status(cr.get()), "context");
            paint(cr.get());
            check_cairo(cairo_status(cr.get()), "drawing");
        }
        cairo_surface_flush(s.get());
        check_cairo(cairo_surface_status(s.get()), "drawing");
    }
    unsigned char* data = pixels.get();
    // Two halves: the top half's last scanline reaches `mid` bytes into row
    // mid, so the bottom half works from copies of rows mid − 1 and mid (and
    // only where that reach stays within one row).
    const int mid = height / 2;
    std::thread helper;
    if (band_workers(2) > 1 && mid >= 1 && static_cast<std::size_t>(mid) < row) {
        const auto* rows_at = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(mid - 1) * row);
        std::vector<std::uint32_t> copy(rows_at, rows_at + 2 * static_cast<std::size_t>(width));
        try {
            helper = std::thread([&, copy = std::move(copy)] {
                scanlines_in_place(data, width, mid, height, level, copy.data() + width, copy.data());
            });
        } catch (...) {  // no thread: the bottom half in this one, first
        }
        if (!helper.joinable()) scanlines_in_place(data, width, mid, height, level, nullptr, nullptr);
        scanlines_in_place(data, width, 0, mid, level, nullptr, nullptr);
        if (helper.joinable()) helper.join();
    } else {
        scanlines_in_place(data, width, 0, height, level, nullptr, nullptr);
    }
    png::write_filtered(width, height, data, dpi, level, out);
}

}  // namespace

bool svg_needs_one_surface(const std::string& svg) {
    for (const std::string key : {"filter", "gradient", "pattern", "image", "text"})
        if (std::search(svg.begin(), svg.end(), key.begin(), key.end(), [](char a, char b) { return ascii_lower(a) == b; }) !=
            svg.end())
            return true;
    return false;
}

int band_rows(int width, int height) {
    // Every band draws the whole document again (≈ 10 ms for a figure of 200
    // shapes and some text): few bands, one per megapixel, at most 4 (two
    // per core, so that a busy band does not leave a core idle).
    const double pixels = static_cast<double>(width) * height;
    const int bands = static_cast<int>(std::clamp(std::ceil(pixels / (1 << 20)), 1.0, 4.0));
    return (height + bands - 1) / bands;
}

int band_workers(int bands) {
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::max(1, std::min({2, cores, bands}));
}

void unpremultiply(const std::uint32_t* in, std::uint8_t* o, std::size_t n) {
    const auto& r = unpremultiply_table().reciprocal;
    for (std::size_t x = 0; x < n; ++x, o += 4) {
        const std::uint32_t p = in[x];
        const unsigned a = p >> 24;
        if (a == 255) {
            o[0] = static_cast<std::uint8_t>(p >> 16);
            o[1] = static_cast<std::uint8_t>(p >> 8);
            o[2] = static_cast<std::uint8_t>(p);
            o[3] = 255;
            continue;
        }
        if (a == 0) {  // transparent: 0, 0, 0, 0 whatever the colour bits
            o[0] = o[1] = o[2] = o[3] = 0;
            continue;
        }
        const std::uint64_t m = r[a], half = a / 2;
        auto channel = [&](unsigned c) {
            return static_cast<std::uint8_t>(std::min<std::uint64_t>(255, ((c * 255 + half) * m) >> 32));
        };
        o[0] = channel((p >> 16) & 0xff);
        o[1] = channel((p >> 8) & 0xff);
        o[2] = channel(p & 0xff);
        o[3] = static_cast<std::uint8_t>(a);
    }
}

void render_png_banded(int width, int height, int rows, int workers, const PainterFactory& painter, double dpi,
                       int level, std::string& out) {
    if (width <= 0 || height <= 0) fail(70, "PNG writer: the image is empty");
    if (level < 0 || level > 9) fail(70, "PNG writer: compression level " + std::to_string(level) + " is not 0 to 9");
    rows = std::clamp(rows, 1, height);
    const int bands = (height + rows - 1) / rows;
    if (bands == 1) return render_png_whole(width, height, painter(0), dpi, level, out);
    workers = std::clamp(workers, 1, bands);
    HugeBuffer raw((static_cast<std::size_t>(width) * 4 + 1) * static_cast<std::size_t>(height), HugeBuffer::Scratch{});

    std::atomic<int> next{0};
    std::atomic<bool> stop{false};
    std::mutex m;
    int failed_band = bands;  // the first band (in order) that failed, and why
    std::exception_ptr error;
    auto run = [&](int w) {
        int b = -1;
        try {
            BandPainter paint = painter(w);
            Worker worker(width, rows);
            while (!stop.load(std::memory_order_relaxed) && (b = next.fetch_add(1)) < bands) {
                const int y0 = b * rows;
                worker.band(paint, y0, std::min(height, y0 + rows), level, raw.get());
            }
        } catch (...) {
            std::lock_guard<std::mutex> lock(m);
            const int at = b < 0 ? -1 : b;  // a painter that cannot start fails before any band
            if (at < failed_band) {
                failed_band = at;
                error = std::current_exception();
            }
            stop = true;
        }
    };
    std::vector<std::thread> threads;
    for (int w = 1; w < workers; ++w) {
        try {
            threads.emplace_back(run, w);
        } catch (...) {  // no thread to be had: fewer workers, the same bytes
            break;
        }
    }
    run(0);
    for (auto& t : threads) t.join();
    if (error) std::rethrow_exception(error);
    png::write_filtered(width, height, raw.get(), dpi, level, out);
}

void render_png(const RenderTarget& t, const BandPainter& paint, std::string& out) {
    const int w = t.canvas.px_width, h = t.canvas.px_height;
    const int level = t.png_compression;
    if (level < 0 || level > 9) fail(70, "PNG writer: compression level " + std::to_string(level) + " is not 0 to 9");
    // Cairo's own surface, which it knows to be clear: on it a translucent
    // stroke is a span fill (on memory handed to Cairo, its OVER: ±1 apart),
    // and stroke_in_tiles (stroke.hpp) matches that arithmetic.
    Surface s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
    check_cairo(cairo_surface_status(s.get()), "surface");
    {
        Context cr(cairo_create(s.get()));
        check_cairo(cairo_status(cr.get()), "context");
        paint_background(cr.get(), t, w, h);
        paint(cr.get());
        check_cairo(cairo_status(cr.get()), "drawing");
    }
    cairo_surface_flush(s.get());
    check_cairo(cairo_surface_status(s.get()), "drawing");
    HugeBuffer raw((static_cast<std::size_t>(w) * 4 + 1) * static_cast<std::size_t>(h), HugeBuffer::Scratch{});  // scanlines() writes every byte
    std::vector<std::uint8_t> straight(static_cast<std::size_t>(w) * 8);
    scanlines(cairo_image_surface_get_data(s.get()), cairo_image_surface_get_stride(s.get()), w, 0, h, level,
              straight.data(), raw.get());
    png::write_filtered(w, h, raw.get(), t.dpi, level, out);
}

}  // namespace splice::formats::graphics
