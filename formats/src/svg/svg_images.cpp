#include <splice/formats/svg_images.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <utility>

#include <pugixml.hpp>

#include <splice/formats/errors.hpp>
#include <splice/formats/input.hpp>

#include "../line_index.hpp"

namespace splice::formats {

namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

std::string_view local_name(std::string_view n) {
    auto colon = n.rfind(':');
    return colon == std::string_view::npos ? n : n.substr(colon + 1);
}

// A URL scheme ("http:", "file:"): letters, digits, + - . before the first ':'.
bool has_scheme(std::string_view ref) {
    auto colon = ref.find(':');
    if (colon == std::string_view::npos || colon == 0) return false;
    if (!((ref[0] >= 'a' && ref[0] <= 'z') || (ref[0] >= 'A' && ref[0] <= 'Z'))) return false;
    for (std::size_t i = 0; i < colon; ++i) {
        char c = ref[i];
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '+' || c == '-' ||
              c == '.'))
            return false;
    }
    return true;
}

// %XX decoded (a reference is a URL); false for a bad escape or a NUL.
bool percent_decode(std::string_view in, std::string& out) {
    out.clear();
    for (std::size_t i = 0; i < in.size(); ++i) {
        if (in[i] != '%') {
            out += in[i];
            continue;
        }
        if (i + 2 >= in.size()) return false;
        auto hex = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1; };
        int h = hex(in[i + 1]), l = hex(in[i + 2]);
        if (h < 0 || l < 0 || (h == 0 && l == 0)) return false;
        out += static_cast<char>(h * 16 + l);
        i += 2;
    }
    return true;
}

const char* mime_of(std::string_view d) {
    if (starts_with(d, "\x89PNG\r\n\x1A\n")) return "image/png";
    if (starts_with(d, "\xFF\xD8\xFF")) return "image/jpeg";
    if (starts_with(d, "GIF87a") || starts_with(d, "GIF89a")) return "image/gif";
    if (d.size() >= 12 && starts_with(d, "RIFF") && d.substr(8, 4) == "WEBP") return "image/webp";
    std::string_view t = d;
    if (starts_with(t, "\xEF\xBB\xBF")) t.remove_prefix(3);
    while (!t.empty() && (t[0] == ' ' || t[0] == '\t' || t[0] == '\r' || t[0] == '\n')) t.remove_prefix(1);
    if (starts_with(t, "<")) return "image/svg+xml";
    return nullptr;
}

std::string base64(std::string_view d) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((d.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < d.size(); i += 3) {
        unsigned v = (static_cast<unsigned char>(d[i]) << 16) | (static_cast<unsigned char>(d[i + 1]) << 8) |
                     static_cast<unsigned char>(d[i + 2]);
        out += k[v >> 18];
        out += k[(v >> 12) & 63];
        out += k[(v >> 6) & 63];
        out += k[v & 63];
    }
    if (i < d.size()) {
        unsigned v = static_cast<unsigned char>(d[i]) << 16;
        if (i + 1 < d.size()) v |= static_cast<unsigned char>(d[i + 1]) << 8;
        out += k[v >> 18];
        out += k[(v >> 12) & 63];
        out += i + 1 < d.size() ? k[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

}  // namespace

std::string inline_svg_images(std::string svg, const std::string& name, const SvgImageOptions& o) {
    // Most documents link nothing: no second parse for them.
    if (svg.find("image") == std::string::npos) return svg;
    std::string copy = svg;
    pugi::xml_document doc;
    // In place, so an attribute value's pointer is its offset in `svg` too
    // (unescaping only shortens a value; it starts at the same byte).
    if (!doc.load_buffer_inplace(copy.data(), copy.size(), pugi::parse_default, pugi::encoding_utf8)) return svg;
    const std::string shown_name = display_name(name);
    const std::string folder = [&] {
        if (name == "-" || name.empty()) return std::string();
        auto slash = name.rfind('/');
        return slash == std::string::npos ? std::string() : name.substr(0, slash + 1);
    }();
    const IncludeFiles& fs = o.files ? *o.files : system_files();
    IncludeResolver resolver(fs, name, o.include_path, svg.size());
    LineIndex lines(svg);
    struct Edit {
        std::size_t begin, end;
        std::string value;
    };
    std::vector<Edit> edits;
    auto say = [&](std::size_t offset, const std::string& message) {
        auto [line, col] = lines.line_col(offset);
        if (o.strict) throw Error(kExitData, located(shown_name, line, col, message));
        std::string w = located(shown_name, line, col, "warning: " + message);
        if (o.warn) o.warn(w);
        else std::fprintf(stderr, "splice: %s\n", w.c_str());
    };
    for (pugi::xml_node n = doc.document_element(); n;) {
        if (n.type() == pugi::node_element && local_name(n.name()) == "image") {
            pugi::xml_attribute a = n.attribute("href");
            if (!a) a = n.attribute("xlink:href");
            if (!a) {
                for (pugi::xml_attribute x = n.first_attribute(); x; x = x.next_attribute())
                    if (local_name(x.name()) == "href") a = x;
            }
            std::string_view ref = a ? a.value() : "";
            while (!ref.empty() && (ref.front() == ' ' || ref.front() == '\t' || ref.front() == '\n' || ref.front() == '\r')) ref.remove_prefix(1);
            while (!ref.empty() && (ref.back() == ' ' || ref.back() == '\t' || ref.back() == '\n' || ref.back() == '\r')) ref.remove_suffix(1);
            std::ptrdiff_t element_at = n.offset_debug();
            std::size_t at = element_at > 0 ? static_cast<std::size_t>(element_at - 1) : 0;
            const char* v = a.value();
            bool in_buffer = a && v >= copy.data() && v < copy.data() + copy.size();
            if (in_buffer) at = static_cast<std::size_t>(v - copy.data());
            const std::string what = "<image> " + quote(ref) + ": ";
            if (ref.empty() || ref[0] == '#' || starts_with(ref, "data:")) {
                // nothing to load
            } else if (has_scheme(ref)) {
                say(at, what + "not loaded: splice never reads URLs (save the file beside the SVG and link it by its name)");
            } else if (!in_buffer) {
                say(at, what + "not loaded");
            } else {
                std::string path;
                if (!percent_decode(ref, path)) {
                    say(at, what + "not loaded: a bad %-escape in the reference");
                } else {
                    if (auto hash = path.find('#'); hash != std::string::npos) path.resize(hash);
                    if (path[0] != '/') path = folder + path;
                    IncludeResolver::Result r = resolver.open(path, false);
                    const char* mime = r.file ? mime_of(r.file->data) : nullptr;
                    if (!r.file) say(at, what + "not loaded: " + r.problem);
                    else if (!mime) say(at, what + "not loaded: not a PNG, JPEG, GIF, WebP or SVG image");
                    else {
                        // The value's end: its closing quote in the original text.
                        char q = at > 0 ? svg[at - 1] : '"';
                        std::size_t end = svg.find(q, at);
                        if (end != std::string::npos) {
                            edits.push_back({at, end, std::string("data:") + mime + ";base64," + base64(r.file->data)});
                            if (o.dependencies) o.dependencies->push_back(path);
                        }
                    }
                }
            }
        }
        if (n.first_child()) n = n.first_child();
        else {
            while (n && !n.next_sibling()) n = n.parent();
            if (n) n = n.next_sibling();
        }
    }
    for (auto e = edits.rbegin(); e != edits.rend(); ++e) svg.replace(e->begin, e->end - e->begin, e->value);
    return svg;
}

}  // namespace splice::formats
