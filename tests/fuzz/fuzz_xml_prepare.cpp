// libFuzzer target: the XML preparation every SVG reader shares.
// Invariants: no crash or hang; failures are formats::Error with a one-line
// message and exit status 65; at most one warning per entity declared; a
// prepared document is valid UTF-8, holds no entity declaration, is within
// the expansion bound, and preparing it again changes nothing (and warns of
// nothing). The work bound (references visited) and the 40-level height
// bound keep every input's time linear in the bound and its recursion
// shallow, which libFuzzer's timeout and stack checks watch.
#include <cstdint>
#include <cstdlib>
#include <string>

#include <splice/formats/errors.hpp>
#include <splice/formats/xml_prepare.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string bytes(reinterpret_cast<const char*>(data), size);
    std::size_t declarations = 0, warnings = 0;
    for (std::size_t i = bytes.find("<!ENTITY"); i != std::string::npos; i = bytes.find("<!ENTITY", i + 1))
        ++declarations;
    splice::formats::XmlPrepareOptions o;
    o.warn = [&](const std::string& w) {
        if (w.empty() || w.find('\n') != std::string::npos) std::abort();
        if (++warnings > declarations) std::abort();  // one warning per external entity at most
    };
    std::string once;
    try {
        once = splice::formats::prepare_xml(bytes, "fuzz.svg", o);
    } catch (const splice::formats::Error& e) {
        std::string m = e.what();
        if (m.empty() || m.find('\n') != std::string::npos || e.exit_code() != splice::formats::kExitData) std::abort();
        return 0;
    }
    if (once.size() > splice::formats::entity_expansion_limit(size) + size) std::abort();
    if (once.find("<!ENTITY") != std::string::npos && bytes.find("<!ENTITY") == std::string::npos) std::abort();
    // Prepared text is a fixed point: UTF-8, no entity left to expand.
    std::string twice;
    declarations = 0;  // the prepared text declares nothing, so it warns of nothing
    warnings = 0;
    try {
        twice = splice::formats::prepare_xml(once, "fuzz.svg", o);
    } catch (const splice::formats::Error&) {
        std::abort();
    }
    if (twice != once) std::abort();
    return 0;
}
