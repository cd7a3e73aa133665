// libFuzzer target: `include` resolution (formats/include_files.hpp) through
// the .pts reader, over a fake file system the input describes. The input is
// records separated by a NUL byte: the first is the top file's text (read as
// /w/in/top.pts, the working directory /w); each other one is
// "f PATH\nDATA" (a file), "l PATH\nTARGET" (a link) or "d PATH" (a folder),
// PATH made absolute under /w when it is not.
// Invariants on every input: success or a formats::Error of one line with a
// data or usage status; and no message ever holds a byte of the files no
// include may read (/secret/key.txt, /proc/self/environ, /w/in/nul.txt),
// whatever links lead to them.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <splice/formats/errors.hpp>
#include <splice/formats/include_files.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/pts_reader.hpp>

namespace {

class Ignore final : public splice::formats::CurveHandler {
public:
    void begin_curve(const splice::formats::CurveInfo&) override {}
    void segment(const splice::CubicBezier&) override {}
    void line(splice::Vec2, splice::Vec2) override {}
    void end_curve() override {}
};

std::string absolute(std::string_view p) { return p.empty() || p[0] != '/' ? "/w/" + std::string(p) : std::string(p); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view all(reinterpret_cast<const char*>(data), size);
    splice::formats::FakeFiles fs("/w");
    fs.add_file("/secret/key.txt", "0 0\nSECRETKEY 1\n");
    fs.add_file("/proc/self/environ", std::string("0 0\nSECRETENV\0X", 14));
    fs.add_file("/w/in/nul.txt", std::string("0 0\nSECRETNUL\0", 14));
    fs.add_dir("/w/shared");
    std::string_view top;
    std::size_t at = 0, records = 0;
    while (at <= all.size()) {
        std::size_t end = all.find('\0', at);
        if (end == std::string_view::npos) end = all.size();
        std::string_view rec = all.substr(at, end - at);
        if (records++ == 0) {
            top = rec;
        } else if (rec.size() >= 2 && rec[1] == ' ' && records < 64) {
            std::string_view rest = rec.substr(2);
            auto nl = rest.find('\n');
            std::string_view path = rest.substr(0, nl);
            std::string_view body = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
            std::string p = absolute(path);
            // The planted files stay what they are.
            if (p.find("secret") == std::string::npos && p.find("/proc") != 0 && p != "/w/in/nul.txt" && p.size() < 200) {
                if (rec[0] == 'f') fs.add_file(p, std::string(body));
                else if (rec[0] == 'l') fs.add_link(p, std::string(body));
                else if (rec[0] == 'd') fs.add_dir(p);
            }
        }
        at = end + 1;
    }
    splice::formats::PtsOptions po;
    po.files = &fs;
    po.include_path = {"/w/shared"};
    try {
        splice::formats::LineReader in("in/top.pts", top);
        Ignore h;
        splice::formats::read_pts(in, {}, h, po);
    } catch (const splice::formats::Error& e) {
        std::string m = e.what();
        if (m.empty() || m.find('\n') != std::string::npos) std::abort();
        if (e.exit_code() != splice::formats::kExitData && e.exit_code() != splice::formats::kExitUsage &&
            e.exit_code() != splice::formats::kExitCantCreate)
            std::abort();
        // Nothing of a file no include may read (unless the input itself holds the word).
        for (const char* secret : {"SECRETKEY", "SECRETENV", "SECRETNUL"})
            if (m.find(secret) != std::string::npos && all.find(secret) == std::string_view::npos) std::abort();
    }
    return 0;
}
