// XML preparation: one reading of an SVG's bytes for pugixml and
// librsvg: entities expanded within a bound, UTF-8 and encodings checked.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <splice/formats/errors.hpp>
#include <splice/formats/xml_prepare.hpp>

using splice::formats::Error;
using splice::formats::prepare_xml;
using splice::formats::XmlPrepareOptions;

namespace {

std::string error_of(const std::string& bytes, XmlPrepareOptions o = {}) {
    o.warn = [](const std::string&) {};
    try {
        prepare_xml(bytes, "t.svg", o);
    } catch (const Error& e) {
        CHECK(e.exit_code() == 65);
        return e.what();
    }
    return "(no error)";
}

const std::string kRoot = "<svg xmlns='http://www.w3.org/2000/svg'>";

}  // namespace

TEST_CASE("a document without entities or a DOCTYPE subset is passed on unchanged") {
    std::string doc = "\xEF\xBB\xBF<?xml version='1.0' encoding='utf-8'?>\n" + kRoot + "<text>caf\xC3\xA9 &amp; &#233;</text></svg>";
    CHECK(prepare_xml(doc, "t.svg") == doc);
    std::string dtd = "<!DOCTYPE svg PUBLIC '-//W3C//DTD SVG 1.1//EN' 'http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd'>\n" + kRoot + "</svg>";
    CHECK(prepare_xml(dtd, "t.svg") == dtd);
}

TEST_CASE("internal entities: expanded in content and attributes, the subset blanked, lines kept") {
    std::string doc = "<!DOCTYPE svg [\n<!ENTITY d \"M0 0 L5 5\">\n<!ENTITY q 'say \"hi\" &#38;amp; go'>\n"
                      "<!ENTITY g '<path d=\"&d;\"/>'>\n]>\n" + kRoot + "<path d='&d;' id=\"&q;\"/>&g;<text>&q;</text></svg>";
    std::string p = prepare_xml(doc, "t.svg");
    CHECK(p.find("<!ENTITY") == std::string::npos);
    CHECK(std::count(p.begin(), p.end(), '\n') == std::count(doc.begin(), doc.end(), '\n'));
    CHECK(p.rfind("<!DOCTYPE svg ", 0) == 0);
    CHECK(p.find("<path d='M0 0 L5 5' id=\"say &quot;hi&quot; &amp; go\"/>") != std::string::npos);
    CHECK(p.find("<path d=\"M0 0 L5 5\"/><text>say \"hi\" &amp; go</text>") != std::string::npos);
}

TEST_CASE("the bound: max(1 MiB, 10 x input), checked before expanding, located at the reference") {
    CHECK(splice::formats::entity_expansion_limit(10) == 1u << 20);
    CHECK(splice::formats::entity_expansion_limit(1u << 20) == 10u << 20);
    // Quadratic: one 1000-byte entity referenced n times.
    auto quadratic = [](int n) {
        std::string d = "<!DOCTYPE svg [<!ENTITY a '" + std::string(1000, 'a') + "'>]>\n<svg><text>";
        for (int i = 0; i < n; ++i) d += "&a;";
        return d + "</text></svg>";
    };
    CHECK_NOTHROW(prepare_xml(quadratic(1000), "t.svg"));  // about 1 MB
    std::string e = error_of(quadratic(1100));
    CHECK(e.rfind("t.svg:2:", 0) == 0);
    CHECK(e.find("entity &a; would grow the document past 1048576 bytes") != std::string::npos);
    // Nested (billion laughs): refused at the first reference, whatever its size.
    std::string laughs = "<!DOCTYPE svg [<!ENTITY a 'aaaaaaaaaa'>";
    for (char c = 'b'; c <= 'k'; ++c)
        laughs += std::string("<!ENTITY ") + c + " '" + [&] { std::string r; for (int i = 0; i < 10; ++i) r += std::string("&") + char(c - 1) + ";"; return r; }() + "'>";
    laughs += "]>\n<svg id='x'>\n  <text>&k;</text></svg>";
    CHECK(error_of(laughs).rfind("t.svg:3:9: entity &k; would grow the document past 1048576 bytes", 0) == 0);
    // Wide: many references in one value.
    std::string wide = "<!DOCTYPE svg [<!ENTITY a '" + std::string(100, 'a') + "'><!ENTITY w '";
    for (int i = 0; i < 20000; ++i) wide += "&a;";
    wide += "'>]><svg><text>&w;</text></svg>";
    CHECK(error_of(wide).find("entity &w; would grow the document past") != std::string::npos);
}

TEST_CASE("entity errors, as XML has them") {
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY a 'x&b;'><!ENTITY b '&a;'>]>\n<svg>&a;</svg>") ==
          "t.svg:2:6: entity &a; refers to itself (XML forbids recursive entities)");
    CHECK(error_of("<svg><text>a&nbsp;b</text></svg>") == "t.svg:1:13: undefined entity &nbsp;");
    CHECK(error_of("<svg><text>a & b</text></svg>").rfind("t.svg:1:14: '&' must begin a reference", 0) == 0);
    CHECK(error_of("<svg><text>&#0;</text></svg>") == "t.svg:1:12: character reference to U+0000, which XML does not allow");
    CHECK(error_of("<svg><text>&#xD800;</text></svg>").find("U+D800") != std::string::npos);
    CHECK(error_of("<svg><text>&#12</text></svg>").find("malformed character reference") != std::string::npos);
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY % p 'x'>\n%p;]><svg/>").rfind("t.svg:2:1: a parameter-entity reference", 0) == 0);
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY a '%p;'>]><svg/>").find("parameter-entity reference in an entity value") != std::string::npos);
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY a '<g>'>]><svg id='&a;'/>").find("'<' cannot go into an attribute value") != std::string::npos);
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY a '<g'>]><svg>&a;</svg>").find("ends inside markup") != std::string::npos);
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY n SYSTEM 'x.png' NDATA png>]><svg>&n;</svg>").find("unparsed (NDATA)") != std::string::npos);
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY a>]><svg/>").find("malformed entity declaration") != std::string::npos);
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY a 'x'>").find("not closed") != std::string::npos);
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY a 'x'>] [<!ENTITY b 'y'>]><svg/>") ==
          "t.svg:1:33: '>' expected after the DOCTYPE's internal subset");
    // '<' that begins no markup is a fatal error: an expansion right after it would make a tag
    // that the next reader sees and this one did not (fuzz_xml_prepare found "<&q;" doing so).
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY q 'a'>]>\n<svg><&q;\"/></svg>") ==
          "t.svg:2:6: '<' must begin a tag (write &lt; for the character)");
    CHECK(error_of("<svg>&amp; 1 < 2</svg>") == "t.svg:1:14: '<' must begin a tag (write &lt; for the character)");
    CHECK(error_of("<svg>&amp;<!DOCTYPE svg [<!ENTITY q 'a'>]></svg>") ==
          "t.svg:1:11: a DOCTYPE declaration must come before the root element, once");
    CHECK(error_of("<svg>&amp;<!ELEMENT svg ANY></svg>").find("'<!' here must begin a comment") != std::string::npos);
    // Deep chains stop at 40 levels (libxml2's own depth).
    std::string chain = "<!DOCTYPE svg [<!ENTITY e0 'x'>";
    for (int i = 1; i <= 50; ++i) chain += "<!ENTITY e" + std::to_string(i) + " '&e" + std::to_string(i - 1) + ";'>";
    CHECK(error_of(chain + "]><svg>&e50;</svg>").find("nested deeper than 40") != std::string::npos);
    // Parameter entities declared but unused, comments, PIs and other declarations are fine.
    CHECK_NOTHROW(prepare_xml("<!DOCTYPE svg [<!-- c ] > --><?pi x?><!ENTITY % p 'x'><!ELEMENT svg ANY>"
                              "<!ATTLIST svg a CDATA '>'>]><svg/>", "t.svg"));
    // The first declaration binds; predefined ones are left to the parser.
    CHECK(prepare_xml("<!DOCTYPE svg [<!ENTITY a '1'><!ENTITY a '2'><!ENTITY lt '&#38;#60;'>]><svg>&a;&lt;</svg>", "t.svg")
              .find("<svg>1&lt;</svg>") != std::string::npos);
}

TEST_CASE("invalid UTF-8 and characters XML forbids are located at the first bad byte") {
    struct Case {
        const char* bytes;
        const char* message;
    };
    std::vector<Case> cases = {
        {"<svg id='caf\xC3'/>", "t.svg:1:13: invalid UTF-8 (byte 0xC3: a truncated sequence)"},
        {"<svg>\n<text>\xC0\xAF</text></svg>", "t.svg:2:7: invalid UTF-8 (byte 0xC0: an overlong encoding)"},
        {"<svg>\xE0\x80\xAF</svg>", "t.svg:1:6: invalid UTF-8 (byte 0xE0: an overlong encoding)"},
        {"<svg>\xED\xA0\x80</svg>", "t.svg:1:6: invalid UTF-8 (byte 0xED: an encoded surrogate)"},
        {"<svg>\xF4\x90\x80\x80</svg>", "t.svg:1:6: invalid UTF-8 (byte 0xF4: a code point beyond U+10FFFF)"},
        {"<svg>\x80</svg>", "t.svg:1:6: invalid UTF-8 (byte 0x80: a continuation byte with no lead byte)"},
        {"<svg>\xFF</svg>", "t.svg:1:6: invalid UTF-8 (byte 0xFF: a byte that never occurs in UTF-8)"},
        {"<svg>\xE2\x82", "t.svg:1:6: invalid UTF-8 (byte 0xE2: a truncated sequence)"},
        {"<svg>\x01</svg>", "t.svg:1:6: character U+0001 is not allowed in XML"},
        {"<svg>\xEF\xBF\xBE</svg>", "t.svg:1:6: character U+FFFE is not allowed in XML"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.message);
        CHECK(error_of(c.bytes).rfind(c.message, 0) == 0);
    }
    CHECK_NOTHROW(prepare_xml("<svg>\xF0\x9F\x98\x80 \xC2\x85 \xEF\xBF\xBD\t\r\n</svg>", "t.svg"));
}

TEST_CASE("encodings: UTF-8, ISO-8859-1 (transcoded), ASCII under any ASCII-compatible name; others refused") {
    std::string latin = "<?xml version='1.0' encoding='ISO-8859-1'?>\n<svg id='caf\xE9'/>";
    std::string p = prepare_xml(latin, "t.svg");
    CHECK(p == "<?xml version='1.0' encoding='UTF-8'     ?>\n<svg id='caf\xC3\xA9'/>");
    CHECK(prepare_xml("<?xml version='1.0' encoding=\"latin1\"?><svg/>", "t.svg") ==
          "<?xml version='1.0' encoding=\"UTF-8\" ?><svg/>");
    std::string ascii = "<?xml version='1.0' encoding='windows-1252'?><!DOCTYPE svg [<!ENTITY e '&#233;'>]><svg id='&e;'/>";
    CHECK(prepare_xml(ascii, "t.svg") == "<?xml version='1.0' encoding='UTF-8'       ?><!DOCTYPE svg                       >"
                                         "<svg id='\xC3\xA9'/>");
    CHECK(error_of("<?xml version='1.0' encoding='windows-1252'?><svg id='caf\xE9'/>") ==
          "t.svg:1:31: encoding \"windows-1252\" is not read: splice reads SVG in UTF-8 or ISO-8859-1 (convert it "
          "with iconv -f windows-1252 -t UTF-8)");
    CHECK(error_of("<?xml version='1.0' encoding='Shift_JIS'?><svg/>").find("is not read") != std::string::npos);
    CHECK(error_of("<?xml version='1.0' encoding='a\nb'?><svg/>") ==
          "t.svg:1:31: malformed encoding name \"a\\x0Ab\" in the XML declaration");
    CHECK(error_of(std::string("\xFF\xFE<\0s\0", 6)).rfind("t.svg:1:1: UTF-16 or UTF-32 text", 0) == 0);
    CHECK(error_of(std::string("<\0s\0v\0g\0", 8)).rfind("t.svg:1:1: UTF-16 or UTF-32 text", 0) == 0);
    CHECK(error_of("\xEF\xBB\xBF<?xml version='1.0' encoding='ISO-8859-1'?><svg/>").find("byte-order mark") != std::string::npos);
}

TEST_CASE("external entities: left out of content with a warning, refused in attributes") {
    std::vector<std::string> warnings;
    XmlPrepareOptions o;
    o.warn = [&](const std::string& w) { warnings.push_back(w); };
    std::string doc = "<!DOCTYPE svg [<!ENTITY x SYSTEM 'file:///etc/passwd'>]>\n<svg><text>a&x;b</text></svg>";
    std::string p = prepare_xml(doc, "t.svg", o);
    CHECK(p.find("<text>ab</text>") != std::string::npos);
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0] == "t.svg:2:13: warning: entity &x; is external (\"file:///etc/passwd\"); splice loads no "
                         "external entities, so it is left out");
    o.strict = true;
    CHECK(error_of(doc, o).rfind("t.svg:2:13: entity &x; is external", 0) == 0);
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY x PUBLIC 'p' 'http://x/'>]><svg id='&x;'/>").find("not allow in an attribute value") != std::string::npos);
}

namespace {

// <!ENTITY a0 'leaf'>, then a1..a<levels> each holding `wide` references to the one before.
std::string nested(const std::string& leaf, int levels, int wide) {
    std::string d = "<!DOCTYPE svg [" + leaf;
    for (int i = 1; i <= levels; ++i) {
        d += "<!ENTITY a" + std::to_string(i) + " '";
        for (int k = 0; k < wide; ++k) d += "&a" + std::to_string(i - 1) + ";";
        d += "'>";
    }
    return d + "]>\n";
}

}  // namespace

TEST_CASE("work is bounded, not only bytes: references to entities that expand to nothing") {
    CHECK(splice::formats::entity_work_limit(10) == 1u << 20);
    CHECK(splice::formats::entity_work_limit(1u << 20) == 10u << 20);
    // 10^8 references, 0 bytes: refused at the reference, before expanding.
    std::string empty = nested("<!ENTITY a0 ''>", 8, 10);
    CHECK(error_of(empty + "<svg>\n  <desc>&a8;</desc></svg>") ==
          "t.svg:3:9: entity &a8; would take the expansion past 1048576 entity references, the limit for expanded "
          "entities (10 times the input's size, at least 1 Mi)");
    // The same through an attribute value, and deeper (each level x10, up to 40).
    std::string deeper = nested("<!ENTITY a0 ''>", 39, 10);
    CHECK(error_of(deeper + "<svg id='&a39;'/>").find("entity &a39; would take the expansion past 1048576") !=
          std::string::npos);
    CHECK(error_of(deeper + "<svg><desc>&a39;</desc></svg>").find("would take the expansion past") != std::string::npos);
    // The same with an external entity (left out, so 0 bytes) at the bottom.
    std::string external = nested("<!ENTITY a0 SYSTEM 'x'>", 8, 10);
    CHECK(error_of(external + "<svg><desc>&a8;</desc></svg>").find("entity &a8; would take the expansion past") !=
          std::string::npos);
    // Within the bound: 111,110 references visited, one warning for the external one.
    std::vector<std::string> warnings;
    XmlPrepareOptions o;
    o.warn = [&](const std::string& w) { warnings.push_back(w); };
    CHECK(prepare_xml(nested("<!ENTITY a0 SYSTEM 'x'>", 5, 10) + "<svg><desc>&a5;</desc></svg>", "t.svg", o)
              .find("<desc></desc>") != std::string::npos);
    CHECK(warnings.size() == 1);
    CHECK(prepare_xml(nested("<!ENTITY a0 ''>", 5, 10) + "<svg><desc>&a5;&a5;</desc></svg>", "t.svg")
              .find("<desc></desc>") != std::string::npos);
    // Work adds up across the document's references: 10 x 111,111 > 1 Mi.
    std::string many = nested("<!ENTITY a0 ''>", 5, 10) + "<svg><desc>";
    for (int i = 0; i < 10; ++i) many += "&a5;";
    CHECK(error_of(many + "</desc></svg>").rfind("t.svg:2:48: entity &a5; would take the expansion past", 0) == 0);
}

TEST_CASE("an external entity is warned about once, at its first reference, and located") {
    std::vector<std::string> warnings;
    XmlPrepareOptions o;
    o.warn = [&](const std::string& w) { warnings.push_back(w); };
    // 60,000 references in 240 KB.
    std::string doc = "<!DOCTYPE svg [<!ENTITY x SYSTEM 'file:///etc/passwd'>]>\n<svg><desc>\n";
    for (int i = 0; i < 60000; ++i) doc += "&x;\n";
    doc += "</desc></svg>";
    std::string p = prepare_xml(doc, "t.svg", o);
    CHECK(std::count(p.begin(), p.end(), '&') == 0);
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].rfind("t.svg:3:1: warning: entity &x; is external", 0) == 0);
    // One warning per entity, each located (columns count characters, lines after the first kept right).
    warnings.clear();
    std::string two = "<!DOCTYPE svg [<!ENTITY x SYSTEM 'a'><!ENTITY y SYSTEM 'b'><!ENTITY z '&y;'>]>\n"
                      "<svg><text>\xC3\xA9&x;\xC3\xA9&x;&y;</text>\n<text>&z;&x;</text>\n\xC3\xA9&y;</svg>";
    prepare_xml(two, "t.svg", o);
    REQUIRE(warnings.size() == 2);
    CHECK(warnings[0].rfind("t.svg:2:13: warning: entity &x;", 0) == 0);
    CHECK(warnings[1].rfind("t.svg:2:20: warning: entity &y;", 0) == 0);
    // Errors after warnings are located from the start of the text again.
    CHECK(error_of(two + "&nbsp;") == "t.svg:4:11: undefined entity &nbsp;");
}

TEST_CASE("entity chains: the height is stored with the size, so no reference recurses past 40 levels") {
    auto chain = [](int n) {
        std::string d = "<!DOCTYPE svg [<!ENTITY e0 'x'>";
        for (int i = 1; i <= n; ++i) d += "<!ENTITY e" + std::to_string(i) + " '&e" + std::to_string(i - 1) + ";'>";
        return d + "]>\n";
    };
    // 40 entities deep is allowed, 41 is not, whether measured at once or a part at a time.
    CHECK(prepare_xml(chain(39) + "<svg>&e39;</svg>", "t.svg").find("<svg>x</svg>") != std::string::npos);
    CHECK(prepare_xml(chain(39) + "<svg>&e20;&e39;</svg>", "t.svg").find("<svg>xx</svg>") != std::string::npos);
    CHECK(error_of(chain(40) + "<svg>&e40;</svg>") == "t.svg:2:6: entities nested deeper than 40 levels (in &e40;)");
    CHECK(error_of(chain(100) + "<svg>&e30;&e60;&e90;</svg>") ==
          "t.svg:2:11: entities nested deeper than 40 levels (in &e60;)");
    CHECK(error_of(chain(100) + "<svg id='&e30;' class='&e60;'/>") ==
          "t.svg:2:24: entities nested deeper than 40 levels (in &e60;)");
    CHECK(error_of(chain(100) + "<svg>&e30;<g id='&e60;'/></svg>").find("nested deeper than 40") != std::string::npos);
    // The repro: 200,000 entities, referenced every 30 (a SIGSEGV before).
    std::string big = chain(200000) + "<svg><desc>";
    for (int i = 30; i <= 200000; i += 30) big += "&e" + std::to_string(i) + ";";
    big += "</desc></svg>";
    CHECK(error_of(big) == "t.svg:2:17: entities nested deeper than 40 levels (in &e60;)");
    // The loop check still comes first where there is a loop.
    CHECK(error_of("<!DOCTYPE svg [<!ENTITY a '&b;'><!ENTITY b '&a;'>]><svg>&a;</svg>").find("refers to itself") !=
          std::string::npos);
}

// The character check runs sixteen bytes at a time over plain ASCII: a bad
// character, an '&' or a newline anywhere in or across those blocks is found
// where the one-character-at-a-time reading finds it.
TEST_CASE("the fast character scan: every position of a bad byte, an '&' and the newlines it reports") {
    const std::string head = "<svg>\n<desc>";  // line 2 starts at offset 6
    for (std::size_t at = 0; at < 40; ++at) {
        CAPTURE(at);
        std::string pad(at, 'a');
        for (std::size_t k = 0; k < pad.size(); k += 7) pad[k] = '\t';
        std::string tail = std::string(37, 'b') + "</desc></svg>";
        long long col = 7 + static_cast<long long>(at);  // "<desc>" is 6 characters, then the padding
        std::string where = "t.svg:2:" + std::to_string(col) + ": ";
        CHECK(error_of(head + pad + "\x01" + tail).rfind(where + "character U+0001", 0) == 0);
        CHECK(error_of(head + pad + "\xC3" + tail).rfind(where + "invalid UTF-8 (byte 0xC3", 0) == 0);
        CHECK(error_of(head + pad + "\xEF\xBF\xBF" + tail).rfind(where + "character U+FFFF", 0) == 0);
        CHECK(error_of(head + pad + "&x;" + tail).rfind(where + "undefined entity &x;", 0) == 0);
        CHECK_NOTHROW(prepare_xml(head + pad + "\xC3\xA9\r\n" + tail, "t.svg"));
    }
    // The newlines' offsets, as a plain search finds them, whether the text
    // is passed on unchanged or rewritten (entities expanded).
    auto plain = [](const std::string& t) {
        std::vector<std::size_t> r;
        for (std::size_t i = t.find('\n'); i != std::string::npos; i = t.find('\n', i + 1)) r.push_back(i);
        return r;
    };
    std::string body;
    for (int i = 0; i < 200; ++i) body += std::string(static_cast<std::size_t>(i % 23), 'x') + (i % 5 ? "\n" : "\xC3\xA9\n");
    std::string doc = kRoot + "<desc>" + body + "</desc></svg>";
    std::vector<std::size_t> nl;
    XmlPrepareOptions o;
    o.newlines = &nl;
    CHECK(prepare_xml(doc, "t.svg", o) == doc);
    CHECK(nl == plain(doc));
    std::string ent = "<!DOCTYPE svg [<!ENTITY e 'a\nb'>]>\n" + kRoot + "<desc>&e;" + body + "&e;</desc></svg>";
    std::string p = prepare_xml(ent, "t.svg", o);
    CHECK(p != ent);
    CHECK(nl == plain(p));
}
