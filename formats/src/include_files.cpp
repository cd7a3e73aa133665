#include <splice/formats/include_files.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include <splice/formats/errors.hpp>

#include "include_system.hpp"
#include "utf8.hpp"

namespace splice::formats {

namespace {

// What one inclusion costs beyond its bytes: the opening of a file, so that
// a bomb of tiny files is bounded in inclusions too (64 MiB: at most 65,536).
constexpr std::size_t kInclusionCost = 1024;

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

// "dir/" of "dir/file", "" for a bare name.
std::string folder_of(const std::string& path) {
    auto slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// Whether real path `p` is `folder` or below it.
bool within(std::string_view p, std::string_view folder) {
    if (folder == "/") return starts_with(p, "/");
    return p == folder || (starts_with(p, folder) && p.size() > folder.size() && p[folder.size()] == '/');
}

class SystemFiles final : public IncludeFiles {
public:
    std::string working_directory() const override {
        std::string cwd;
        if (splice_system::working_directory(cwd) != 0) return std::string();  // nothing is inside ""
        return cwd;
    }
    int real_path(const std::string& path, std::string& real) const override {
        return splice_system::real_path(path, real);
    }
    int identify(const std::string& path, Kind& kind, FileId& id) const override {
        int k = 0;
        unsigned long long dev = 0, ino = 0;
        if (int e = splice_system::identify(path, k, dev, ino)) return e;
        kind = k == 0 ? Kind::regular : k == 1 ? Kind::directory : Kind::other;
        id = {dev, ino};
        return 0;
    }
    int read_file(const std::string& real, std::size_t limit, Opened& out) const override {
        splice_system::ReadResult r;
        if (int e = splice_system::read_file(real, limit, r)) return e;
        out.kind = r.kind == 0 ? Kind::regular : r.kind == 1 ? Kind::directory : Kind::other;
        out.id = {r.dev, r.ino};
        out.opened = std::move(r.opened);
        out.data = std::move(r.data);
        out.too_large = r.too_large;
        return 0;
    }
};

}  // namespace

const IncludeFiles& system_files() {
    static const SystemFiles files;
    return files;
}

bool is_system_path(std::string_view real) { return within(real, "/proc") || within(real, "/sys"); }

// ---- FakeFiles ----

void FakeFiles::add(const std::string& path, Node n) {
    n.inode = next_inode_++;
    nodes_[path] = std::move(n);
    // Its folders exist.
    for (std::size_t i = path.find('/', 1); i != std::string::npos; i = path.find('/', i + 1))
        if (!nodes_.count(path.substr(0, i))) nodes_[path.substr(0, i)] = Node{Node::Type::dir, {}, next_inode_++};
}
void FakeFiles::add_file(const std::string& path, std::string data) { add(path, {Node::Type::file, std::move(data)}); }
void FakeFiles::add_dir(const std::string& path) { add(path, {Node::Type::dir, {}}); }
void FakeFiles::add_link(const std::string& path, std::string target) { add(path, {Node::Type::link, std::move(target)}); }
void FakeFiles::add_device(const std::string& path) { add(path, {Node::Type::device, {}}); }
void FakeFiles::swap_after_check(const std::string& path, std::string target) { swaps_[path] = std::move(target); }

const FakeFiles::Node* FakeFiles::find(const std::string& p) const {
    if (p == "/") {
        static const Node root{Node::Type::dir, {}, 0};
        return &root;
    }
    auto it = nodes_.find(p);
    return it == nodes_.end() ? nullptr : &it->second;
}

int FakeFiles::resolve(const std::string& path, bool follow_last, std::string& out, int depth) const {
    if (depth > 40) return ELOOP;
    if (path.empty()) return ENOENT;
    std::string full = path[0] == '/' ? path : cwd_ + "/" + path;
    std::vector<std::string> parts;
    for (std::size_t i = 0; i <= full.size();) {
        std::size_t j = full.find('/', i);
        if (j == std::string::npos) j = full.size();
        if (j > i) parts.push_back(full.substr(i, j - i));
        i = j + 1;
    }
    std::string cur;  // "" is the root
    for (std::size_t k = 0; k < parts.size(); ++k) {
        const std::string& c = parts[k];
        if (c == ".") continue;
        if (c == "..") {
            cur = cur.substr(0, cur.rfind('/') == std::string::npos ? 0 : cur.rfind('/'));
            continue;
        }
        std::string next = cur + "/" + c;
        const Node* n = find(next);
        if (!n) return ENOENT;
        bool last = k + 1 == parts.size();
        if (n->type == Node::Type::link && (!last || follow_last)) {
            std::string target = n->data[0] == '/' ? n->data : (cur.empty() ? "/" : cur + "/") + n->data;
            for (std::size_t m = k + 1; m < parts.size(); ++m) target += "/" + parts[m];
            return resolve(target, follow_last, out, depth + 1);
        }
        if (!last && n->type != Node::Type::dir) return ENOTDIR;
        cur = next;
    }
    out = cur.empty() ? "/" : cur;
    return 0;
}

int FakeFiles::real_path(const std::string& path, std::string& real) const { return resolve(path, true, real, 0); }

int FakeFiles::identify(const std::string& path, Kind& kind, FileId& id) const {
    std::string p;
    if (int e = resolve(path, false, p, 0)) return e;
    const Node* n = find(p);
    kind = n->type == Node::Type::file ? Kind::regular : n->type == Node::Type::dir ? Kind::directory : Kind::other;
    id = {1, n->inode};
    // The race: the file is replaced by a link once it has been checked.
    if (auto s = swaps_.find(p); s != swaps_.end()) {
        nodes_[p] = Node{Node::Type::link, s->second, n->inode + 1000000};
        swaps_.erase(s);
    }
    return 0;
}

int FakeFiles::read_file(const std::string& real, std::size_t limit, Opened& out) const {
    std::string p;
    if (int e = resolve(real, false, p, 0)) return e;  // links before the last are followed, as open() does
    const Node* n = find(p);
    if (n->type == Node::Type::link) return ELOOP;  // O_NOFOLLOW
    out.kind = n->type == Node::Type::file ? Kind::regular : n->type == Node::Type::dir ? Kind::directory : Kind::other;
    out.id = {1, n->inode};
    out.opened = p;
    if (out.kind != Kind::regular) return 0;
    if (n->data.size() > limit) out.too_large = true;
    else out.data = n->data;
    return 0;
}

// ---- IncludeResolver ----

IncludeResolver::IncludeResolver(const IncludeFiles& fs, const std::string& input, const std::vector<std::string>& extra,
                                 std::size_t top_size)
    : fs_(fs) {
    constexpr std::size_t kLeast = std::size_t{64} << 20;
    budget_ = top_size > (SIZE_MAX / 10) ? SIZE_MAX : std::max(kLeast, top_size * 10);
    auto add = [&](const std::string& folder) {
        std::string real;
        if (fs_.real_path(folder.empty() ? "." : folder, real) != 0) return;  // a folder that is not there allows nothing
        if (std::find(folders_.begin(), folders_.end(), real) == folders_.end()) folders_.push_back(real);
    };
    bool unnamed = input.empty() || input == "-" || input == "<stdin>";
    add(unnamed ? std::string(".") : folder_of(input));
    std::string cwd = fs_.working_directory();
    if (!cwd.empty() && std::find(folders_.begin(), folders_.end(), cwd) == folders_.end()) folders_.push_back(cwd);
    for (const auto& f : extra) add(f);
}

bool IncludeResolver::inside(const std::string& real) const {
    return std::any_of(folders_.begin(), folders_.end(), [&](const std::string& f) { return within(real, f); });
}

IncludeResolver::Result IncludeResolver::refuse_outside() const {
    return {nullptr,
            "outside the folders splice may read for it (the input's folder and the working directory); "
            "allow its folder with --include-path DIR",
            kExitData};
}

IncludeResolver::Result IncludeResolver::check(const std::string& path, std::string& real) {
    if (int e = fs_.real_path(path, real)) {
        if (e == ELOOP) return {nullptr, "symbolic link loop", kExitData};
        // A missing file outside is refused as outside (its nearest folder
        // that exists decides): no probing of what exists elsewhere.
        std::string parent, up = path;
        for (;;) {
            while (up.size() > 1 && up.back() == '/') up.pop_back();
            auto slash = up.rfind('/');
            up = slash == std::string::npos ? std::string(".") : slash == 0 ? std::string("/") : up.substr(0, slash);
            if (fs_.real_path(up, parent) == 0) break;
            parent.clear();
            if (up == "." || up == "/") break;
        }
        if (!parent.empty() && (is_system_path(parent) || !inside(parent))) return refuse_outside();
        return {nullptr, "cannot open: " + std::string(std::strerror(e)), kExitData};
    }
    if (is_system_path(real)) return {nullptr, "refused: under /proc or /sys (system files are never read)", kExitData};
    if (!inside(real)) return refuse_outside();
    return {};
}

IncludeResolver::Result IncludeResolver::open(const std::string& path, bool text) {
    std::string real;
    if (auto known = real_of_.find(path); known != real_of_.end()) {
        real = known->second;
    } else {
        if (Result r = check(path, real); r.status) return r;
        real_of_[path] = real;
    }
    const std::size_t left = budget_ - used_;
    auto cached = cache_.find(real);
    if (cached == cache_.end()) {
        IncludeFiles::Kind kind{};
        IncludeFiles::FileId id{};
        if (int e = fs_.identify(real, kind, id)) return {nullptr, "cannot open: " + std::string(std::strerror(e)), kExitData};
        if (kind == IncludeFiles::Kind::directory) return {nullptr, "is a directory", kExitData};
        if (kind != IncludeFiles::Kind::regular) return {nullptr, "not a regular file (a device, FIFO or socket)", kExitData};
        IncludeFiles::Opened o;
        int e = fs_.read_file(real, left, o);
        const std::string changed = "the file changed while it was being opened (a link swapped in?)";
        if (e == ELOOP) return {nullptr, changed, kExitData};
        if (e) return {nullptr, "cannot open: " + std::string(std::strerror(e)), kExitData};
        if (o.id != id || (!o.opened.empty() && o.opened != real)) return {nullptr, changed, kExitData};
        if (o.kind != IncludeFiles::Kind::regular) return {nullptr, "not a regular file (a device, FIFO or socket)", kExitData};
        if (!o.too_large && text) {
            if (const void* nul = std::memchr(o.data.data(), '\0', o.data.size()))
                return {nullptr,
                        "holds a NUL byte (at byte " +
                            std::to_string(static_cast<const char*>(nul) - o.data.data() + 1) +
                            "): not a text file, none of it is read",
                        kExitData};
            for (std::size_t i = 0; i < o.data.size();) {
                char32_t cp;
                const char* why = "";
                std::size_t n = decode_utf8(o.data, i, cp, why);
                if (n == 0)
                    return {nullptr,
                            "not valid UTF-8 (at byte " + std::to_string(i + 1) + ": " + why + "), none of it is read",
                            kExitData};
                i += n;
            }
        }
        auto f = std::make_unique<File>();
        f->real = real;
        f->id = o.id;
        f->data = std::move(o.data);
        if (o.too_large) f->data.clear();
        // A file too large for what is left is not kept; the bound is reported below.
        if (o.too_large) {
            return {nullptr,
                    "the files this input includes pass " + std::to_string(budget_) +
                        " bytes in all (the larger of 64 MiB and 10 times the input; an include bomb?)",
                    kExitData};
        }
        cached = cache_.emplace(real, std::move(f)).first;
    }
    const File& f = *cached->second;
    const std::size_t cost = f.data.size() + kInclusionCost;
    if (cost > left)
        return {nullptr,
                "the files this input includes pass " + std::to_string(budget_) +
                    " bytes in all (the larger of 64 MiB and 10 times the input; an include bomb?)",
                kExitData};
    used_ += cost;
    return {&f, {}, 0};
}

}  // namespace splice::formats
