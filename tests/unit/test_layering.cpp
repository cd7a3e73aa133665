// The layering rule: lib/ is pure mathematics. No file under lib/ includes
// I/O headers, graphics libraries or formats/ headers.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

TEST_CASE("lib/ includes no I/O, graphics or formats headers") {
    namespace fs = std::filesystem;
    const char* banned[] = {"<iostream>", "<fstream>", "<cstdio>", "<stdio.h>", "<sstream>", "<unistd.h>",
                            "<fcntl.h>",  "<cairo",    "<librsvg", "<glib",     "<pugixml", "splice/formats/"};
    int files = 0;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(SPLICE_SOURCE_DIR) / "lib")) {
        if (!e.is_regular_file()) continue;
        auto ext = e.path().extension();
        if (ext != ".hpp" && ext != ".cpp") continue;
        ++files;
        std::ifstream f(e.path());
        std::string line;
        int n = 0;
        while (std::getline(f, line)) {
            ++n;
            if (line.find("#include") == std::string::npos) continue;
            for (const char* b : banned) {
                CAPTURE(e.path().string());
                CAPTURE(n);
                CHECK(line.find(b) == std::string::npos);
            }
        }
    }
    CHECK(files >= 8);
}
