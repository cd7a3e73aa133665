// XML preparation: one reading of an SVG's bytes for every reader in splice.
//
// splice reads SVG with pugixml (convert, info, sample, …), and `render`
// hands it to librsvg, whose libxml2 would expand a DTD's entities itself.
// prepare_xml() runs before both and gives them the same bytes, so a
// document means the same thing to each, and librsvg never expands anything:
//
// * Encoding. The text must be UTF-8 (a BOM is allowed): every byte sequence
//   is checked (overlong forms, surrogates, code points past U+10FFFF,
//   truncated sequences) and so is every character against XML 1.0's Char
//   (no control characters but tab, LF and CR; no U+FFFE, U+FFFF). An XML
//   declaration may name UTF-8, or ISO-8859-1 / latin1 (the one other
//   encoding both pugixml and libxml2 decode; splice transcodes it to UTF-8
//   and the declaration then says UTF-8), or US-ASCII, another ISO-8859
//   part or windows-125x when the document is pure ASCII (they all read
//   that alike; the declaration then says UTF-8 too). Anything else (UTF-16 or UTF-32 text, windows-1252 with
//   non-ASCII bytes, …) is refused: the readers would disagree.
// * Entities. The DOCTYPE's internal subset is read for general internal
//   entities (<!ENTITY name "value"> or 'value'); character references in a
//   value are replaced when it is declared, as XML says. Every reference
//   &name; in content or in an attribute value is replaced by its value,
//   itself expanded (markup in it is read as markup, quotes in an attribute
//   value are written &quot; / &apos;). The predefined entities (&lt; &gt;
//   &amp; &apos; &quot;) and character references are left for the XML
//   parser (they are checked: a reference to a non-Char is refused).
//   External entities (SYSTEM / PUBLIC) are never loaded: a reference to one
//   in content is left out with a warning, given once per entity at its
//   first reference (XML allows a non-validating
//   parser that), in an attribute value it is an error (XML forbids it
//   there); an unparsed (NDATA) entity is an error anywhere. A parameter
//   entity declaration is ignored; a parameter-entity reference (%name;) in
//   the internal subset is refused, since the declarations after it could
//   not be read. A reference to an undeclared entity, a bare '&', an entity
//   that refers to itself (directly or not) and '<' reaching an attribute
//   value through an entity are errors, as in XML.
// * The bound. The expanded document may be at most
//   max(1 MiB, 10 × the input's size) bytes. Sizes are computed (memoised
//   per entity) before anything is expanded, so a nested ("billion
//   laughs"), wide or quadratic (one large entity referenced many times)
//   expansion is refused after reading the input once, at the reference
//   that would cross the bound. 10× keeps what prepare_xml may allocate
//   proportional to what --max-input-size allows; 1 MiB leaves small
//   documents free to use entities as editors write them (namespace URIs,
//   repeated styles), which expand to a few kilobytes.
//   Work is bounded too, not only bytes: entities that expand to nothing
//   (or external ones, left out) nest without growing anything, so the
//   entity references an expansion would visit are counted as well (memoised
//   per entity like the sizes, saturating) against the same number,
//   max(1 Mi, 10 x the input's size) references, and refused at the
//   reference that would cross it. A chain of entities within entities may
//   be at most 40 deep (libxml2's limit): each entity's height (the longest
//   chain below it, itself included) is stored with its size, so a chain
//   measured a part at a time is refused as well, and no expansion recurses
//   deeper than that.
// * What the readers get. The internal subset is blanked (replaced by
//   spaces, newlines kept), the rest of the DOCTYPE kept, so no parser sees
//   an entity declaration and lines after it are unchanged. A document with
//   no internal subset, no entity reference and no transcoding is passed on
//   unchanged. Locations in later messages (the XML parser's, the SVG
//   reader's) are mapped back through an XmlSourceMap: a byte that came
//   from an entity is reported at the reference that brought it in, every
//   other byte at its own place in the input, however many lines the
//   expansions before it added or removed.
//
// Errors are Error(65), "NAME:LINE:COL: message", at the first bad byte,
// the declaration or the reference concerned.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace splice::formats {

// Where the prepared text's bytes came from. Each top-level entity reference
// that was expanded is an expansion: prepared bytes [begin, end) replaced
// source bytes [source_begin, source_end) (the reference, '&' to ';'). Bytes
// outside every expansion are the source's own, shifted by the expansions
// before.
struct XmlSourceMap {
    struct Expansion {
        std::size_t begin, end, source_begin, source_end;
    };
    std::string source;                // the text before expansion (UTF-8); set only when an expansion exists
    std::vector<Expansion> expansions;  // in order
    // The source offset of prepared offset `off` (inside an expansion: its reference).
    std::size_t source_offset(std::size_t off) const;
};

struct XmlPrepareOptions {
    bool strict = false;  // warnings are errors
    // Receives each warning, located ("FILE:LINE:COL: warning: …");
    // default: "splice: " + warning on stderr.
    std::function<void(const std::string&)> warn;
    // When set, receives the map from prepared offsets to the input's.
    XmlSourceMap* source_map = nullptr;
    // When set, receives the offset of every '\n' in the prepared text, in
    // order (found while the characters are checked, so a reader that needs
    // lines for its messages does not scan the text again).
    std::vector<std::size_t>* newlines = nullptr;
};

inline constexpr std::size_t kEntityFloorBytes = 1u << 20;
inline constexpr std::size_t kEntityRatio = 10;

// The largest expanded document allowed for an input of `input_size` bytes.
std::size_t entity_expansion_limit(std::size_t input_size);

// The most entity references (the document's own and those within entities'
// values, each time it is expanded) an expansion may visit for an input of
// `input_size` bytes: the same number, max(1 Mi, 10 x input).
std::size_t entity_work_limit(std::size_t input_size);

// The document `bytes` (named `name` in messages) as every reader must see
// it; see above. Throws Error(65).
std::string prepare_xml(std::string bytes, const std::string& name, const XmlPrepareOptions& options = {});

}  // namespace splice::formats
