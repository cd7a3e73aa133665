// XML preparation (see xml_prepare.hpp): encoding checks, the internal
// subset's entities expanded within a bound, the same bytes for every reader.
#include <splice/formats/xml_prepare.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <string_view>
#include <vector>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include <splice/ascii.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/path_data.hpp>

#include "../line_index.hpp"
#include "../utf8.hpp"

namespace splice::formats {
namespace {

// Sizes saturate here (far beyond any limit, far below overflow).
constexpr std::size_t kHuge = static_cast<std::size_t>(-1) / 4;
constexpr std::size_t kUnknown = static_cast<std::size_t>(-1);
// libxml2's own limit on entities within entities (without XML_PARSE_HUGE).
constexpr int kMaxEntityDepth = 40;

std::size_t sat_add(std::size_t a, std::size_t b) { return std::min(kHuge, std::min(a, kHuge) + std::min(b, kHuge)); }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool name_start(char c) {
    auto u = static_cast<unsigned char>(c);
    return (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || u == '_' || u == ':' || u >= 0x80;
}
bool name_char(char c) { return name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

bool xml_char(char32_t c) {
    if (c < 0x20) return c == 0x9 || c == 0xA || c == 0xD;
    return c != 0xFFFE && c != 0xFFFF && !(c >= 0xD800 && c <= 0xDFFF) && c <= 0x10FFFF;
}

std::string hex(char32_t c) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(c));
    return buf;
}

bool starts(std::string_view s, std::size_t i, std::string_view p) { return s.substr(i, p.size()) == p; }

// "&name;" (built without operator+, which trips GCC 12's -Wrestrict).
std::string ref_of(std::string_view name) {
    std::string r;
    r.reserve(name.size() + 2);
    r += '&';
    r.append(name);
    r += ';';
    return r;
}

bool predefined(std::string_view n) { return n == "lt" || n == "gt" || n == "amp" || n == "apos" || n == "quot"; }

struct Entity {
    std::string value;  // replacement text (character references already replaced)
    bool external = false, unparsed = false;
    std::string system;  // an external entity's system literal, for messages
    // Per context (content / attribute value), computed once by measure():
    std::size_t size[2] = {kUnknown, kUnknown};  // expanded bytes
    std::size_t work[2] = {0, 0};                // references visited when expanding it (saturating)
    int height[2] = {0, 0};                      // entities on the longest chain from it down (itself included)
    bool busy = false;
    bool warned = false;  // external: the warning is given once, at the first reference
};

enum Ctx { kContent = 0, kAttr = 1 };

// Bytes produced: appended to `out` when it is set, counted always. When
// measuring (no `out`), also the references visited and the deepest chain.
struct Sink {
    std::string* out = nullptr;
    std::size_t n = 0;
    std::size_t work = 0;
    int height = 0;
    void put(std::string_view v) {
        n = sat_add(n, v.size());
        if (out) out->append(v);
    }
};

class Preparer {
public:
    Preparer(std::string text, std::size_t input_size, const std::string& name, const XmlPrepareOptions& o)
        : text_(std::move(text)), name_(name), o_(o), limit_(entity_expansion_limit(input_size)),
          work_limit_(entity_work_limit(input_size)) {}

    // Checks the characters; returns the prepared document.
    std::string run(bool transcoded) {
        check_characters(o_.newlines);
        std::string_view t = text_;
        if (!has_amp_ && t.find("<!DOCTYPE") == std::string_view::npos) return std::move(text_);
        total_ = t.size();
        Sink s{&out_};
        out_.reserve(t.size());
        walk(t, kContent, s, nullptr, 0);
        if (o_.source_map && !o_.source_map->expansions.empty()) o_.source_map->source = text_;
        if (!changed_ && !transcoded) return std::move(text_);
        if (o_.newlines) *o_.newlines = newline_offsets(out_);  // the prepared text's own (rare: a DOCTYPE, entities)
        return std::move(out_);
    }

private:
    std::string text_;
    const std::string& name_;
    const XmlPrepareOptions& o_;
    std::size_t limit_, work_limit_;
    std::size_t total_ = 0;
    std::size_t total_work_ = 0;  // references visited so far, the document's own included
    std::size_t at_ = 0;  // offset of the top-level reference being expanded (for messages)
    std::string_view at_name_;  // and the name it refers to
    bool seen_element_ = false, changed_ = false;
    bool has_amp_ = false;  // the text holds an '&' (check_characters)
    std::map<std::string, Entity, std::less<>> entities_;
    std::string out_;

    // ---- messages ----
    LineIndex lines_{text_};  // warnings come in document order: one pass for all
    std::string where(std::size_t off) const {
        auto [line, col] = lines_.line_col(off);
        return located(name_, line, col, "");
    }
    [[noreturn]] void fail(std::size_t off, const std::string& m) const { throw Error(kExitData, where(off) + m); }
    void warn(std::size_t off, const std::string& m) const {
        if (o_.strict) fail(off, m);
        std::string w = where(off) + "warning: " + m;
        if (o_.warn) o_.warn(w);
        else std::fprintf(stderr, "splice: %s\n", w.c_str());
    }
    static std::string in_value(const Entity* owner, std::string_view owner_name) {
        return owner ? " (in the value of " + ref_of(owner_name) + ")" : std::string();
    }

    // ---- characters ----
    // Every character checked (well-formed UTF-8, an XML Char); records
    // whether the text holds an '&' and, when asked, every newline's offset.
    // Sixteen bytes at a time while they are plain ASCII (no control
    // character but tab, LF, CR): their only work is finding LFs and '&'.
    // Anything else, one character at a time.
    void check_characters(std::vector<std::size_t>* newlines) {
        std::string_view t = text_;
        const char* p = t.data();
        std::size_t n = t.size(), i = 0;
        if (newlines) newlines->reserve(n / 16 + 16);  // address space: pages are touched only as used
#ifdef __SSE2__
        const __m128i space = _mm_set1_epi8(0x20), tab = _mm_set1_epi8('\t'), lf = _mm_set1_epi8('\n'),
                      cr = _mm_set1_epi8('\r'), amp = _mm_set1_epi8('&');
        while (i + 16 <= n) {
            __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i));
            __m128i nl = _mm_cmpeq_epi8(v, lf);
            // Signed: bytes from 0x80 are negative, so below 0x20 too.
            unsigned low = static_cast<unsigned>(_mm_movemask_epi8(_mm_cmplt_epi8(v, space)));
            unsigned ok = static_cast<unsigned>(
                _mm_movemask_epi8(_mm_or_si128(nl, _mm_or_si128(_mm_cmpeq_epi8(v, tab), _mm_cmpeq_epi8(v, cr)))));
            if (low & ~ok) {
                std::size_t stop = i + 16;
                while (i < stop) i = check_character(i, newlines);
                continue;
            }
            if (_mm_movemask_epi8(_mm_cmpeq_epi8(v, amp))) has_amp_ = true;
            if (newlines)
                for (unsigned m = static_cast<unsigned>(_mm_movemask_epi8(nl)); m; m &= m - 1)
                    newlines->push_back(i + static_cast<std::size_t>(__builtin_ctz(m)));
            i += 16;
        }
#endif
        while (i < n) i = check_character(i, newlines);
        (void)p;
    }
    // The character at text_[i], checked; returns the offset after it.
    std::size_t check_character(std::size_t i, std::vector<std::size_t>* newlines) {
        std::string_view t = text_;
        char32_t cp = 0;
        const char* why = nullptr;
        std::size_t n = decode_utf8(t, i, cp, why);
        if (n == 0) {
            char b[8];
            std::snprintf(b, sizeof b, "0x%02X", static_cast<unsigned char>(t[i]));
            fail(i, std::string("invalid UTF-8 (byte ") + b + ": " + why + "); XML requires well-formed text");
        }
        if (!xml_char(cp)) fail(i, "character " + hex(cp) + " is not allowed in XML");
        if (cp == '\n' && newlines) newlines->push_back(i);
        if (cp == '&') has_amp_ = true;
        return i + n;
    }

    // ---- the document, or an entity's value, with references expanded ----
    // `owner` is the entity whose value `s` is (nullptr: the document itself,
    // where `s` is text_ and offsets are real).
    void walk(std::string_view s, Ctx ctx, Sink& sink, const Entity* owner, int depth,
              std::string_view owner_name = {}) {
        const char* stops = ctx == kContent ? "<&" : "&<\"'\t\n\r";
        std::size_t i = 0;
        while (i < s.size()) {
            std::size_t j = s.find_first_of(stops, i);
            if (j == std::string_view::npos) j = s.size();
            sink.put(s.substr(i, j - i));
            if (j == s.size()) break;
            char c = s[j];
            if (c == '&') {
                i = reference(s, j, ctx, sink, owner, depth, owner_name);
            } else if (ctx == kContent) {
                i = markup(s, j, sink, owner, depth, owner_name);
            } else if (c == '<') {
                fail(at_, "'<' cannot go into an attribute value" + in_value(owner, owner_name));
            } else {
                sink.put(c == '"' ? "&quot;" : c == '\'' ? "&apos;" : " ");
                i = j + 1;
            }
        }
    }

    // Markup at s[j] == '<' in content: copied, with references in attribute values expanded.
    std::size_t markup(std::string_view s, std::size_t j, Sink& sink, const Entity* owner, int depth,
                       std::string_view owner_name) {
        auto until = [&](std::string_view end, std::size_t from) {
            std::size_t e = s.find(end, from);
            if (e == std::string_view::npos) return unterminated(s, j, sink, owner, owner_name);
            sink.put(s.substr(j, e + end.size() - j));
            return e + end.size();
        };
        if (starts(s, j, "<!--")) return until("-->", j + 4);
        if (starts(s, j, "<![CDATA[")) return until("]]>", j + 9);
        if (starts(s, j, "<?")) return until("?>", j + 2);
        if (starts(s, j, "</")) return until(">", j + 2);
        if (starts(s, j, "<!DOCTYPE") && !owner && !seen_element_) return doctype(j, sink);
        if (j + 1 >= s.size() || !name_start(s[j + 1])) {
            if (owner) fail(at_, "markup declarations cannot appear in an entity's value" + in_value(owner, owner_name));
            // Not markup: a fatal error in XML. Passing it on would let an
            // expansion after it ("<&e;") make a tag that was not there, read
            // differently by the next reader (found by fuzz_xml_prepare).
            if (starts(s, j, "<!DOCTYPE")) fail(j, "a DOCTYPE declaration must come before the root element, once");
            if (starts(s, j, "<!")) fail(j, "'<!' here must begin a comment (<!--) or a CDATA section (<![CDATA[)");
            fail(j, "'<' must begin a tag (write &lt; for the character)");
        }
        if (!owner) seen_element_ = true;
        std::size_t k = j;
        for (;;) {
            std::size_t q = s.find_first_of("\"'>", k);
            if (q == std::string_view::npos) return unterminated(s, k, sink, owner, owner_name);
            if (s[q] == '>') {
                sink.put(s.substr(k, q + 1 - k));
                return q + 1;
            }
            std::size_t e = s.find(s[q], q + 1);
            if (e == std::string_view::npos) return unterminated(s, k, sink, owner, owner_name);
            sink.put(s.substr(k, q + 1 - k));
            // The value: references expanded as in an attribute.
            for (std::size_t v = q + 1; v < e;) {
                std::size_t a = std::min(s.find('&', v), e);
                sink.put(s.substr(v, a - v));
                if (a == e) break;
                v = reference(s, a, kAttr, sink, owner, depth, owner_name);
            }
            sink.put(s.substr(e, 1));
            k = e + 1;
        }
    }

    // Markup not closed before the end of `s`; `from` is the first byte not yet sent.
    std::size_t unterminated(std::string_view s, std::size_t from, Sink& sink, const Entity* owner,
                             std::string_view owner_name) {
        if (owner) fail(at_, "the value of " + ref_of(owner_name) + " ends inside markup");
        sink.put(s.substr(from));  // the XML parser reports the document's own error
        return s.size();
    }

    // A reference at s[j] == '&'; returns the offset after it.
    std::size_t reference(std::string_view s, std::size_t j, Ctx ctx, Sink& sink, const Entity* owner, int depth,
                          std::string_view owner_name) {
        std::size_t here = owner ? at_ : j;
        std::size_t k = j + 1;
        if (k < s.size() && s[k] == '#') {
            std::size_t end = char_reference(s, j, here, nullptr);
            sink.put(s.substr(j, end - j));
            return end;
        }
        while (k < s.size() && name_char(s[k])) ++k;
        if (k == j + 1 || !name_start(s[j + 1]) || k >= s.size() || s[k] != ';')
            fail(here, "'&' must begin a reference (&name; or &#number;); write &amp; for the character" +
                           in_value(owner, owner_name));
        std::string_view name = s.substr(j + 1, k - j - 1);
        std::size_t after = k + 1;
        if (predefined(name)) {
            sink.put(s.substr(j, after - j));
            return after;
        }
        auto it = entities_.find(name);
        if (it == entities_.end()) fail(here, "undefined entity " + ref_of(name) + in_value(owner, owner_name));
        Entity& e = it->second;
        if (e.unparsed)
            fail(here, ref_of(name) + " names an unparsed (NDATA) entity, which XML allows only in ENTITY attributes");
        if (e.external) {
            if (ctx == kAttr)
                fail(here, ref_of(name) + " is an external entity, which XML does not allow in an attribute value"
                                          " (splice loads no external entities)");
            if (!owner) count_work(j, name, 1);
            if (sink.out) {
                changed_ = true;
                if (!e.warned) {
                    e.warned = true;
                    warn(here, "entity " + ref_of(name) + " is external (" + quote(e.system) +
                                   "); splice loads no external entities, so it is left out");
                }
            } else {
                sink.work = sat_add(sink.work, 1);
                sink.height = std::max(sink.height, 1);
            }
            return after;
        }
        if (!owner) {
            at_ = j;
            at_name_ = name;
            std::size_t expansion_begin = sink.out ? sink.out->size() : 0;
            measure(e, name, ctx, 1);  // refuses a loop or a chain deeper than kMaxEntityDepth
            std::size_t grown = sat_add(total_ - (after - j), e.size[ctx]);
            if (grown > limit_)
                fail(j, "entity " + ref_of(name) + " would grow the document past " + std::to_string(limit_) +
                            " bytes, the limit for expanded entities (10 times the input's size, at least 1 MiB)");
            count_work(j, name, sat_add(1, e.work[ctx]));
            total_ = grown;
            changed_ = true;
            walk(e.value, ctx, sink, &e, 1, name);
            if (sink.out == &out_ && o_.source_map)
                o_.source_map->expansions.push_back({expansion_begin, out_.size(), j, after});
        } else if (sink.out) {
            // Measured already (with its owner): at most kMaxEntityDepth levels below the document.
            walk(e.value, ctx, sink, &e, depth + 1, name);
        } else {
            measure(e, name, ctx, depth + 1);
            sink.n = sat_add(sink.n, e.size[ctx]);
            sink.work = sat_add(sink.work, sat_add(1, e.work[ctx]));
            sink.height = std::max(sink.height, e.height[ctx]);
        }
        return after;
    }

    // Checks a character reference at s[j] ("&#…;"); returns the offset after
    // it, and appends the character to `decoded` when given.
    std::size_t char_reference(std::string_view s, std::size_t j, std::size_t here, std::string* decoded) const {
        std::size_t k = j + 2;
        bool hexa = k < s.size() && s[k] == 'x';
        if (hexa) ++k;
        char32_t cp = 0;
        std::size_t digits = 0;
        for (; k < s.size(); ++k, ++digits) {
            char c = s[k];
            int d = c >= '0' && c <= '9' ? c - '0'
                    : hexa && c >= 'a' && c <= 'f' ? c - 'a' + 10
                    : hexa && c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                   : -1;
            if (d < 0) break;
            cp = std::min<char32_t>(cp * (hexa ? 16 : 10) + static_cast<char32_t>(d), 0x110000);
        }
        if (digits == 0 || k >= s.size() || s[k] != ';')
            fail(here, "malformed character reference (expected &#digits; or &#xhex;)");
        if (!xml_char(cp)) fail(here, "character reference to " + hex(cp) + ", which XML does not allow");
        if (decoded) append_utf8(*decoded, cp);
        return k + 1;
    }

    // The expanded size, work and height of `e` in `ctx`, computed once and
    // checked: loops, and chains of more than kMaxEntityDepth entities (the
    // height is stored, so a chain measured in parts is refused as well). The
    // recursion is `depth` deep, and `depth` never exceeds kMaxEntityDepth + 1.
    void measure(Entity& e, std::string_view name, Ctx ctx, int depth) {
        if (e.size[ctx] != kUnknown) return;
        if (e.busy) fail(at_, "entity " + ref_of(name) + " refers to itself (XML forbids recursive entities)");
        if (depth > kMaxEntityDepth) too_deep();
        e.busy = true;
        Sink count;
        walk(e.value, ctx, count, &e, depth, name);
        e.busy = false;
        if (count.height + 1 > kMaxEntityDepth) too_deep();
        e.size[ctx] = count.n;
        e.work[ctx] = count.work;
        e.height[ctx] = count.height + 1;
    }
    [[noreturn]] void too_deep() const {
        fail(at_, "entities nested deeper than " + std::to_string(kMaxEntityDepth) + " levels (in " +
                      ref_of(at_name_) + ")");
    }
    // `units` more references visited for the document's reference at `j`.
    void count_work(std::size_t j, std::string_view name, std::size_t units) {
        std::size_t done = sat_add(total_work_, units);
        if (done > work_limit_)
            fail(j, "entity " + ref_of(name) + " would take the expansion past " + std::to_string(work_limit_) +
                        " entity references, the limit for expanded entities (10 times the input's size, at least"
                        " 1 Mi)");
        total_work_ = done;
    }

    // ---- the DOCTYPE ----
    // Copies "<!DOCTYPE …>" with its internal subset blanked; records the entities.
    std::size_t doctype(std::size_t j, Sink& sink) {
        std::string_view s = text_;
        std::size_t k = j + 9;
        std::size_t open = std::string_view::npos, close = 0;
        while (k < s.size() && s[k] != '>') {
            if (s[k] == '"' || s[k] == '\'') {
                k = s.find(s[k], k + 1);
                if (k == std::string_view::npos) break;
            } else if (s[k] == '[') {
                open = k;
                close = k = subset(k + 1, j);
                // XML: ']' S? '>' ends the declaration.
                while (k + 1 < s.size() && is_space(s[k + 1])) ++k;
                if (k + 1 < s.size() && s[k + 1] != '>') fail(k + 1, "'>' expected after the DOCTYPE's internal subset");
            }
            ++k;
        }
        if (k == std::string_view::npos || k >= s.size()) fail(j, "the DOCTYPE declaration is not closed");
        if (open == std::string_view::npos) {
            sink.put(s.substr(j, k + 1 - j));
            return k + 1;
        }
        changed_ = true;
        sink.put(s.substr(j, open - j));
        std::string blank(s.substr(open, close + 1 - open));
        for (char& c : blank)
            if (c != '\n' && c != '\r') c = ' ';
        sink.put(blank);
        sink.put(s.substr(close + 1, k + 1 - close - 1));
        return k + 1;
    }

    // The internal subset from s[k]; returns the offset of its ']'.
    std::size_t subset(std::size_t k, std::size_t doctype_at) {
        std::string_view s = text_;
        for (;;) {
            while (k < s.size() && is_space(s[k])) ++k;
            if (k >= s.size()) fail(doctype_at, "the DOCTYPE's internal subset is not closed");
            if (s[k] == ']') return k;
            if (s[k] == '%')
                fail(k, "a parameter-entity reference in the internal subset: splice reads no parameter entities");
            auto skip_to = [&](std::string_view end) {
                std::size_t e = s.find(end, k);
                if (e == std::string_view::npos) fail(k, "unterminated markup in the DOCTYPE's internal subset");
                return e + end.size();
            };
            if (starts(s, k, "<!--")) k = skip_to("-->");
            else if (starts(s, k, "<?")) k = skip_to("?>");
            else if (starts(s, k, "<!ENTITY") && k + 8 < s.size() && is_space(s[k + 8])) k = entity(k);
            else if (starts(s, k, "<!ELEMENT") || starts(s, k, "<!ATTLIST") || starts(s, k, "<!NOTATION")) k = declaration_end(k);
            else fail(k, "malformed internal subset: expected a markup declaration, found " + quote(s.substr(k, 12)));
        }
    }

    std::size_t declaration_end(std::size_t k) const {
        std::string_view s = text_;
        std::size_t start = k;
        while (k < s.size() && s[k] != '>') {
            if (s[k] == '"' || s[k] == '\'') {
                k = s.find(s[k], k + 1);
                if (k == std::string_view::npos) break;
            }
            ++k;
        }
        if (k == std::string_view::npos || k >= s.size()) fail(start, "unterminated declaration in the DOCTYPE");
        return k + 1;
    }

    // "<!ENTITY" at s[k]; returns the offset after its '>'.
    std::size_t entity(std::size_t k) {
        std::string_view s = text_;
        std::size_t decl = k, p = k + 8;
        auto bad = [&](const char* what) { fail(decl, std::string("malformed entity declaration: ") + what); };
        auto space = [&](bool required) {
            std::size_t b = p;
            while (p < s.size() && is_space(s[p])) ++p;
            if (required && p == b) bad("white space expected");
        };
        auto literal = [&](std::size_t& at) {
            if (p >= s.size() || (s[p] != '"' && s[p] != '\'')) bad("a quoted value expected");
            std::size_t e = s.find(s[p], p + 1);
            if (e == std::string_view::npos) bad("the quoted value is not closed");
            at = p + 1;
            std::string_view v = s.substr(p + 1, e - p - 1);
            p = e + 1;
            return v;
        };
        space(true);
        bool parameter = false;
        if (p < s.size() && s[p] == '%') {
            parameter = true;
            ++p;
            space(true);
        }
        std::size_t n0 = p;
        while (p < s.size() && name_char(s[p])) ++p;
        if (p == n0 || !name_start(s[n0])) bad("a name expected");
        std::string name(s.substr(n0, p - n0));
        space(true);
        Entity e;
        std::size_t at = 0;
        if (p < s.size() && (s[p] == '"' || s[p] == '\'')) {
            e.value = entity_value(literal(at), at);
        } else if (starts(s, p, "SYSTEM") || starts(s, p, "PUBLIC")) {
            bool pub = s[p] == 'P';
            p += 6;
            space(true);
            e.external = true;
            e.system = literal(at);
            if (pub) {
                space(true);
                e.system = literal(at);
            }
            std::size_t b = p;
            space(false);
            if (starts(s, p, "NDATA")) {
                if (p == b) bad("white space expected");
                p += 5;
                space(true);
                std::size_t m0 = p;
                while (p < s.size() && name_char(s[p])) ++p;
                if (p == m0) bad("a notation name expected");
                e.unparsed = true;
            }
        } else {
            bad("a quoted value, SYSTEM or PUBLIC expected");
        }
        space(false);
        if (p >= s.size() || s[p] != '>') bad("'>' expected");
        // The first declaration binds (XML); parameter entities are never referenced.
        if (!parameter && !predefined(name)) entities_.emplace(std::move(name), std::move(e));
        return p + 1;
    }

    // An entity's literal value (starting at offset `at`) with character
    // references replaced; general references are kept for expansion.
    std::string entity_value(std::string_view v, std::size_t at) const {
        std::string r;
        r.reserve(v.size());
        for (std::size_t i = 0; i < v.size();) {
            std::size_t j = v.find_first_of("&%", i);
            if (j == std::string_view::npos) j = v.size();
            r.append(v.substr(i, j - i));
            if (j == v.size()) break;
            if (v[j] == '%')
                fail(at + j, "a parameter-entity reference in an entity value: splice reads no parameter entities");
            if (j + 1 < v.size() && v[j + 1] == '#') {
                i = char_reference(v, j, at + j, &r);
                continue;
            }
            std::size_t k = j + 1;
            while (k < v.size() && name_char(v[k])) ++k;
            if (k == j + 1 || !name_start(v[j + 1]) || k >= v.size() || v[k] != ';')
                fail(at + j, "'&' must begin a reference (&name; or &#number;); write &amp; for the character");
            r.append(v.substr(j, k + 1 - j));
            i = k + 1;
        }
        return r;
    }
};

// Refuses UTF-16 and UTF-32 text and encodings the readers would decode
// differently; transcodes ISO-8859-1. Returns whether it transcoded.
bool settle_encoding(std::string& t, const std::string& name) {
    if (is_wide_text(t)) throw Error(kExitData, located(name, 1, 1, kWideTextMessage));
    std::size_t bom = starts(t, 0, "\xEF\xBB\xBF") ? 3 : 0;
    if (!starts(t, bom, "<?xml") || t.size() <= bom + 5 || !is_space(t[bom + 5])) return false;
    std::size_t end = t.find("?>", bom);
    if (end == std::string::npos) return false;  // the XML parser reports it
    std::size_t e = t.find("encoding", bom);
    if (e == std::string::npos || e > end) return false;
    std::size_t p = e + 8;
    while (p < end && (is_space(t[p]) || t[p] == '=')) ++p;
    if (p >= end || (t[p] != '"' && t[p] != '\'')) return false;
    std::size_t q = t.find(t[p], p + 1);
    if (q == std::string::npos || q > end) return false;
    std::string enc = t.substr(p + 1, q - p - 1), low = ascii_lower(enc);
    if (low == "utf-8") return false;
    auto location = [&] {
        return located(name, 1, column_of(std::string_view(t).substr(0, end), p + 1), "");
    };
    bool enc_name = !enc.empty() && std::isalpha(static_cast<unsigned char>(enc[0])) &&
                    std::all_of(enc.begin(), enc.end(), [](char c) {
                        return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
                    });
    if (!enc_name) throw Error(kExitData, location() + "malformed encoding name " + quote(enc) + " in the XML declaration");
    bool latin1 = low == "iso-8859-1" || low == "latin1";
    bool ascii = std::all_of(t.begin(), t.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
    bool compatible = low == "us-ascii" || low == "ascii" || low.rfind("iso-8859-", 0) == 0 ||
                      low.rfind("windows-125", 0) == 0 || low.rfind("cp125", 0) == 0;
    if (!latin1 && !(ascii && compatible))
        throw Error(kExitData, location() + "encoding " + quote(enc) +
                                   " is not read: splice reads SVG in UTF-8 or ISO-8859-1 (convert it with iconv -f " +
                                   enc + " -t UTF-8)");
    if (bom) throw Error(kExitData, location() + "a UTF-8 byte-order mark, but encoding " + quote(enc) + " declared");
    // The text becomes UTF-8 and says so (character references an entity
    // brings in are written as UTF-8, which both readers must then expect).
    std::string r;
    r.reserve(t.size() + (ascii ? 0 : t.size() / 8));
    r.append(t, 0, p + 1);
    r += "UTF-8";
    r += t[p];
    r.append(enc.size() - 5, ' ');  // keeps every column after the declaration
    for (std::size_t i = q + 1; i < t.size(); ++i) append_utf8(r, static_cast<unsigned char>(t[i]));
    t = std::move(r);
    return true;
}

}  // namespace

std::size_t entity_expansion_limit(std::size_t input_size) {
    return std::max(kEntityFloorBytes, input_size > kHuge / kEntityRatio ? kHuge : input_size * kEntityRatio);
}

std::size_t entity_work_limit(std::size_t input_size) { return entity_expansion_limit(input_size); }

std::size_t XmlSourceMap::source_offset(std::size_t off) const {
    auto after = std::upper_bound(expansions.begin(), expansions.end(), off,
                                  [](std::size_t o, const Expansion& e) { return o < e.begin; });
    if (after == expansions.begin()) return off;
    const Expansion& e = *(after - 1);
    if (off < e.end) return e.source_begin;
    return e.source_end + (off - e.end);
}

std::string prepare_xml(std::string bytes, const std::string& name, const XmlPrepareOptions& options) {
    std::size_t input_size = bytes.size();
    bool transcoded = settle_encoding(bytes, name);
    Preparer p(std::move(bytes), input_size, name, options);
    return p.run(transcoded);
}

}  // namespace splice::formats
