// The shared text tools: text.hpp (XML and JSON escaping), ASCII case,
// UTF-8 decoding, lines and columns, and SettingError's two wordings.
#include <doctest/doctest.h>

#include <string>
#include <utility>
#include <vector>

#include <splice/ascii.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/text.hpp>

#include "../formats/src/line_index.hpp"
#include "../formats/src/utf8.hpp"

using namespace splice::formats;

TEST_CASE("xml_escape: markup, quotes, control characters, invalid UTF-8") {
    CHECK(xml_escape("a<b>&\"c\"") == "a&lt;b&gt;&amp;&quot;c&quot;");
    CHECK(xml_escape("tab\tnew\nline\r") == "tab\tnew line ");
    CHECK(xml_escape("bad \xff byte") == "bad \xEF\xBF\xBD byte");
}

TEST_CASE("xml_escape_verbatim: text copied out of XML reads the same") {
    // Text: markup and carriage returns only; quotes, tabs and newlines stay.
    CHECK(xml_escape_verbatim("a<b>&\"c\"\t\n\r", XmlPlace::text) == "a&lt;b&gt;&amp;\"c\"\t\n&#13;");
    // Attributes: also the quote and the white space a parser would normalise.
    CHECK(xml_escape_verbatim("a<b>&\"c\"\t\n\r", XmlPlace::attribute) ==
          "a&lt;b&gt;&amp;&quot;c&quot;&#9;&#10;&#13;");
    // Bytes are kept: the text came from well-formed XML.
    CHECK(xml_escape_verbatim("caf\xC3\xA9 \x01", XmlPlace::attribute) == "caf\xC3\xA9 \x01");
}

TEST_CASE("ascii_lower and ascii_iequals change A-Z only, whatever the locale") {
    CHECK(splice::ascii_lower('Q') == 'q');
    CHECK(splice::ascii_lower('@') == '@');
    CHECK(splice::ascii_lower('\xC9') == '\xC9');  // a byte of UTF-8 stays as it is
    CHECK(splice::ascii_lower("Catmull-ROM.PNG") == "catmull-rom.png");
    CHECK(splice::ascii_lower("\xC3\x89T\xC3\x89") == "\xC3\x89t\xC3\x89");
    CHECK(splice::ascii_iequals("NURBS", "nurbs"));
    CHECK_FALSE(splice::ascii_iequals("nurbs", "nurb"));
    CHECK_FALSE(splice::ascii_iequals("[", "{"));  // '[' + 32 is '{': not a letter
}

TEST_CASE("decode_utf8: the code point and length, or why not") {
    using splice::formats::decode_utf8;
    char32_t cp = 0;
    const char* why = nullptr;
    CHECK(decode_utf8("a", 0, cp, why) == 1);
    CHECK(cp == U'a');
    CHECK(decode_utf8("\xE2\x82\xAC", 0, cp, why) == 3);
    CHECK(cp == U'€');
    CHECK(decode_utf8("\xF0\x9F\x98\x80", 0, cp, why) == 4);
    CHECK(cp == 0x1F600);
    CHECK(decode_utf8("\x80", 0, cp, why) == 0);
    CHECK(std::string(why) == "a continuation byte with no lead byte");
    CHECK(decode_utf8("\xC0\xAF", 0, cp, why) == 0);
    CHECK(std::string(why) == "an overlong encoding");
    CHECK(decode_utf8("\xE0\x80\xAF", 0, cp, why) == 0);
    CHECK(std::string(why) == "an overlong encoding");
    CHECK(decode_utf8("\xED\xA0\x80", 0, cp, why) == 0);
    CHECK(std::string(why) == "an encoded surrogate");
    CHECK(decode_utf8("\xF4\x90\x80\x80", 0, cp, why) == 0);
    CHECK(std::string(why) == "a code point beyond U+10FFFF");
    CHECK(decode_utf8("\xE2\x82", 0, cp, why) == 0);
    CHECK(std::string(why) == "a truncated sequence");
    CHECK(decode_utf8("\xFF", 0, cp, why) == 0);
    std::string s;
    for (char32_t c : {U'a', U'é', U'€', char32_t{0x1F600}}) splice::formats::append_utf8(s, c);
    CHECK(s == "a\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80");
}

TEST_CASE("LineIndex: lines and columns in characters, in any order, past the end") {
    const std::string text = "ab\n\xC3\xA9x\n\nlast";
    splice::formats::LineIndex lines(text);
    using LC = std::pair<long long, long long>;
    CHECK(lines.line_col(0) == LC{1, 1});
    CHECK(lines.line_col(2) == LC{1, 3});   // the newline itself ends line 1
    CHECK(lines.line_col(3) == LC{2, 1});
    CHECK(lines.line_col(5) == LC{2, 2});   // after the two bytes of é
    CHECK(lines.line_col(6) == LC{2, 3});
    CHECK(lines.line_col(4) == LC{2, 2});   // backwards: counted again from the line's start (inside é)
    CHECK(lines.line_col(7) == LC{3, 1});
    CHECK(lines.line_col(9) == LC{4, 2});
    CHECK(lines.line_col(100) == LC{4, 5});  // past the end: the end
    splice::formats::LineIndex given(text, splice::formats::newline_offsets(text));
    CHECK(given.line_col(9) == LC{4, 2});
    CHECK(splice::formats::newline_offsets(text) == std::vector<std::size_t>{2, 6, 7});
}

TEST_CASE("SettingError: which setting, its value, and the message in either words") {
    using splice::formats::Setting;
    splice::formats::SettingError e(65, Setting::size, "4.4e+300",
                                    {"f.pts: at ", Setting::dpi, " 96, choose another ", Setting::size, "."});
    CHECK(e.exit_code() == 65);
    CHECK(e.setting() == Setting::size);
    CHECK(e.value() == "4.4e+300");
    CHECK(std::string(e.what()) == "f.pts: at dpi 96, choose another width, height or zoom.");
    auto option = [](Setting s) -> std::string_view { return s == Setting::dpi ? "--dpi" : "--width, --height or --zoom"; };
    CHECK(e.worded(option) == "f.pts: at --dpi 96, choose another --width, --height or --zoom.");
    splice::formats::SettingError copy(e.exit_code(), e.what(), e.note());  // as it crosses a module
    CHECK(copy.worded(option) == e.worded(option));
}

TEST_CASE("quote escapes what decode_utf8 refuses, so a message stays valid UTF-8") {
    CHECK(splice::formats::quote("caf\xC3\xA9") == "\"caf\xC3\xA9\"");
    CHECK(splice::formats::quote("a\xC0\xAF") == "\"a\\xC0\\xAF\"");          // overlong '/'
    CHECK(splice::formats::quote("\xED\xA0\x80") == "\"\\xED\\xA0\\x80\"");  // a surrogate
    CHECK(splice::formats::quote("t\tq\"") == "\"t\\tq\\\"\"");
}
