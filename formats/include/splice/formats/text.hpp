// Text for other formats: valid UTF-8, XML attribute values, JSON strings.
// Every writer that puts a name, message or copied text into XML, HTML or
// JSON (formats/: writers.cpp, analysis_writers.cpp, the SVG rewrite; cmd/: the golden
// runner's report) goes through these, so each format's escaping lives in one
// place.
#pragma once

#include <string>
#include <string_view>

namespace splice::formats {

// `text` with every invalid UTF-8 sequence (stray bytes, overlong forms,
// surrogates, code points above U+10FFFF) replaced by U+FFFD, so that names
// read from a file can go into XML and JSON, which must be valid UTF-8.
std::string valid_utf8(std::string_view text);

// Valid UTF-8 with & < > " escaped and control characters (but tab) as spaces:
// safe inside an XML attribute value or text.
std::string xml_escape(std::string_view text);

// Where copied XML text goes.
enum class XmlPlace { text, attribute };

// Escaping that copies text out of an XML document without changing what it
// reads as: & < > always, a carriage return as &#13; (a parser would drop it),
// and in attribute values also " and the tab and newline an attribute would
// normalise to spaces (as &#9; &#10;). Other bytes are kept as they are: the
// text was read from well-formed XML.
std::string xml_escape_verbatim(std::string_view text, XmlPlace place);

// A JSON string literal, quotes included: valid UTF-8, with " \ and control
// characters escaped.
std::string json_quote(std::string_view text);

}  // namespace splice::formats
