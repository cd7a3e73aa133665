// Scenes (curves, markers, labels: scene.hpp) drawn with Cairo, for
// render_scene (graphics.hpp): .pts, Bézier and path input. PNG goes through
// render_png (tiles.hpp), the vector formats through surface.hpp's pages;
// labels use DejaVu Sans through FreeType directly, fontconfig only for a
// font the figure names (`font`, --font). Throws graphics::Failure;
// nothing here writes files (the caller writes the returned bytes atomically).
#include <cairo-ft.h>
#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <splice/ascii.hpp>

#include "draw_scene.hpp"
#include "guarded.hpp"
#include "stroke.hpp"
#include "surface.hpp"
#include "tiles.hpp"

namespace sf = splice::formats;

namespace {

using namespace sf::graphics;  // the shared pieces (surface.hpp, tiles.hpp, guarded.hpp)

// ---------------------------------------------------------------- text ----

// Labels use DejaVu Sans from its file, through FreeType, never through
// fontconfig: the same glyphs on every machine with fonts-dejavu-core.
struct Font {
    FT_Library lib = nullptr;
    FT_Face face = nullptr;
    cairo_font_face_t* cairo = nullptr;
};

const char* const kFontFiles[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                  "/usr/share/fonts/dejavu/DejaVuSans.ttf"};

cairo_font_face_t* label_font() {
    static std::once_flag once;
    static Font font;
    static std::string error;
    std::call_once(once, [] {
        if (FT_Init_FreeType(&font.lib) != 0) {
            error = "cannot initialise FreeType";
            return;
        }
        for (const char* f : kFontFiles)
            if (FT_New_Face(font.lib, f, 0, &font.face) == 0) break;
        if (!font.face) {
            error = std::string("labels need DejaVu Sans (Debian package fonts-dejavu-core): cannot open ") + kFontFiles[0];
            return;
        }
        font.cairo = cairo_ft_font_face_create_for_ft_face(font.face, 0);
    });
    if (!font.cairo) fail(66, error);
    return font.cairo;
}

// A font the figure names, through fontconfig (initialised on the first
// such name, never for DejaVu's default): the best match of the name as
// fc-match takes it ("Latin Modern Roman", "DejaVu Sans:bold"), refused when
// its family is not the one asked for (fontconfig would silently substitute
// another). `where` is the `font` directive's FILE:LINE:COL, or "--font".
cairo_font_face_t* named_font(const std::string& name, const std::string& where) {
    static std::mutex m;
    static std::map<std::string, cairo_font_face_t*> faces;  // kept for the process, as the default font is
    std::lock_guard lock(m);
    if (auto f = faces.find(name); f != faces.end()) return f->second;
    const std::string at = where.empty() ? "--font" : where;
    FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>(name.c_str()));
    if (!pattern) fail(where.empty() ? 64 : 65, at + ": cannot read the font name " + name);
    FcChar8* asked = nullptr;
    std::string family;
    if (FcPatternGetString(pattern, FC_FAMILY, 0, &asked) == FcResultMatch) family = reinterpret_cast<const char*>(asked);
    FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result = FcResultNoMatch;
    FcPattern* match = FcFontMatch(nullptr, pattern, &result);
    FcPatternDestroy(pattern);
    FcChar8* got = nullptr;
    bool same = false;
    std::string found;
    if (match)
        for (int i = 0; FcPatternGetString(match, FC_FAMILY, i, &got) == FcResultMatch; ++i) {
            std::string g = reinterpret_cast<const char*>(got);
            if (i == 0) found = g;
            same = same || family.empty() || splice::ascii_iequals(g, family);
        }
    if (!match || !same) {
        if (match) FcPatternDestroy(match);
        fail(where.empty() ? 64 : 65, at + ": font \"" + family + "\" is not installed" + (found.empty() ? "" : " (fontconfig would draw " + found + ")") +
                     "; fc-list : family lists the installed families");
    }
    cairo_font_face_t* face = cairo_ft_font_face_create_for_pattern(match);
    FcPatternDestroy(match);
    check_cairo(cairo_font_face_status(face), "loading a font");
    faces[name] = face;
    return face;
}

// `pen` maps the item's sizes (font, offsets) to device units: the picture's
// pen scale (sf::pen_scale) times the page unit.
void draw_text(cairo_t* cr, const sf::SceneItem& it, double pen, const std::string& font_where) {
    double x = it.at.x, y = it.at.y;
    cairo_user_to_device(cr, &x, &y);
    const double k = pen;
    cairo_save(cr);
    cairo_identity_matrix(cr);  // upright text, also under --y-up
    cairo_set_font_face(cr, it.font.empty() ? label_font() : named_font(it.font, font_where));
    cairo_font_options_t* fo = cairo_font_options_create();
    cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
    cairo_set_font_options(cr, fo);
    cairo_font_options_destroy(fo);
    cairo_set_font_size(cr, it.font_size * k);
    cairo_set_source_rgba(cr, it.color.r, it.color.g, it.color.b, it.color.a);
    double align = 0;
    if (it.align != 0) {
        cairo_text_extents_t e;
        cairo_text_extents(cr, it.text.c_str(), &e);
        align = it.align * e.x_advance;
    }
    using V = sf::SceneItem::VAlign;
    const double em = it.font_size * k;
    const double down = it.valign == V::top ? 0.76 * em : it.valign == V::middle ? 0.38 * em : it.valign == V::bottom ? -0.24 * em : 0;
    cairo_translate(cr, x + it.dx * k, y + it.dy * k);
    if (it.angle != 0) cairo_rotate(cr, -it.angle * M_PI / 180);
    cairo_move_to(cr, -align, down);
    cairo_show_text(cr, it.text.c_str());
    cairo_restore(cr);
}

// --------------------------------------------------------------- scene ----

void add_path(cairo_t* cr, const std::vector<sf::Subpath>& sps) {
    for (const auto& sp : sps) {
        if (sp.segments.empty()) continue;
        const auto& first = sp.segments.front().c.p0;
        cairo_move_to(cr, first.x, first.y);
        for (const auto& s : sp.segments) {
            if (s.line) cairo_line_to(cr, s.c.p3.x, s.c.p3.y);
            else cairo_curve_to(cr, s.c.p1.x, s.c.p1.y, s.c.p2.x, s.c.p2.y, s.c.p3.x, s.c.p3.y);
        }
        if (sp.closed) cairo_close_path(cr);
    }
}

// The path is built under `geometry` (user units → device, maybe
// stretched) and stroked under `pen` (uniform): lines and markers stay round
// in a stretched picture. A marker's subpaths are in pen units around `at`.
void draw_path(cairo_t* cr, const sf::SceneItem& it, const cairo_matrix_t& geometry, const cairo_matrix_t& pen,
               const cairo_matrix_t& upright) {
    if (sf::graphics::stroke_in_tiles(cr, it, geometry, pen)) return;  // a long stroke (stroke.hpp)
    cairo_new_path(cr);
    if (it.marker) {  // at the device position of `at`, x right and y down, whatever the geometry's flip
        double x = it.at.x, y = it.at.y;
        cairo_matrix_transform_point(&geometry, &x, &y);
        cairo_matrix_t m = upright;
        m.x0 = x;
        m.y0 = y;
        cairo_set_matrix(cr, &m);
    } else {
        cairo_set_matrix(cr, &geometry);
    }
    add_path(cr, it.subpaths);
    cairo_set_matrix(cr, &pen);
    if (!it.fill.none) {
        cairo_set_source_rgba(cr, it.fill.color.r, it.fill.color.g, it.fill.color.b, it.fill.color.a);
        cairo_fill_preserve(cr);
    }
    if (!it.stroke.none && it.stroke_width > 0) {
        cairo_set_source_rgba(cr, it.stroke.color.r, it.stroke.color.g, it.stroke.color.b, it.stroke.color.a);
        cairo_set_line_width(cr, it.stroke_width);
        cairo_set_dash(cr, it.dash.data(), static_cast<int>(it.dash.size()), 0);
        cairo_stroke_preserve(cr);
    }
    cairo_new_path(cr);
}

// The scene on cr, whose matrix maps px to device units (identity on a PNG).
void draw(cairo_t* cr, const sf::Scene& scene, const sf::RenderTarget& t) {
    const splice::Frame& f = scene.frame;
    const double sx = t.canvas.scale, sy = t.canvas.scale_y;
    // User units → px: scale, then move the frame's corner to the origin
    // (y-up: the frame's top edge, y flipped).
    cairo_matrix_t base, geometry, pen;
    cairo_get_matrix(cr, &base);
    if (scene.y_up) {
        cairo_scale(cr, sx, -sy);
        cairo_translate(cr, -f.x, -(f.y + f.height));
    } else {
        cairo_scale(cr, sx, sy);
        cairo_translate(cr, -f.x, -f.y);
    }
    cairo_get_matrix(cr, &geometry);
    // Pens: the geometry's own matrix when x and y scale alike (as an SVG
    // renderer strokes convert's output), else a uniform scale.
    const double k = sf::pen_scale(t.canvas, f.width, f.height);
    cairo_matrix_t upright = base;
    cairo_matrix_scale(&upright, k, k);
    pen = t.canvas.stretched() ? upright : geometry;
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
    for (const auto& it : scene.items) {
        if (it.kind == sf::SceneItem::Kind::text) {
            cairo_set_matrix(cr, &geometry);
            draw_text(cr, it, k * std::hypot(base.xx, base.yx), scene.texts.font_where);
        } else {
            draw_path(cr, it, geometry, pen, upright);
        }
        check_cairo(cairo_status(cr), "drawing");
    }
}

}  // namespace

namespace splice::formats::graphics {

void draw_scene(const Scene& scene, const RenderTarget& t, std::string& out) {
    if (t.format == RenderFormat::png) return render_png(t, [&](cairo_t* cr) { draw(cr, scene, t); }, out);
    Page page(t, out);
    Context ctx = context_for(page, t);
    draw(ctx.get(), scene, t);
    ctx.reset();
    page.finish(t);
}

// The libraries run with (the loaded ones, not the headers'): Cairo and FreeType (labels).
std::string cairo_versions() {
    std::string s = std::string("cairo ") + cairo_version_string();
    FT_Library lib = nullptr;
    if (FT_Init_FreeType(&lib) == 0) {
        FT_Int major = 0, minor = 0, patch = 0;
        FT_Library_Version(lib, &major, &minor, &patch);
        FT_Done_FreeType(lib);
        s += ", FreeType " + std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
    }
    return s;
}

}  // namespace splice::formats::graphics
