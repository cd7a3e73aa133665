// Test helpers: temporary files, collecting converted curves, running the
// real binary with given stdin and capturing stdout, stderr and the status.
#pragma once

#include <poll.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <splice/basis.hpp>
#include <splice/formats/errors.hpp>
#include <splice/formats/pts_reader.hpp>

namespace test {

// A fresh directory under $TMPDIR, removed at exit of the scope.
class TempDir {
public:
    TempDir() {
        const char* base = std::getenv("TMPDIR");
        std::string tmpl = std::string(base ? base : "/tmp") + "/splice-test-XXXXXX";
        path_ = mkdtemp(tmpl.data()) ? tmpl : "";
    }
    ~TempDir() {
        if (!path_.empty()) std::system(("rm -rf '" + path_ + "'").c_str());
    }
    std::string file(const std::string& name) const { return path_ + "/" + name; }
    std::string write(const std::string& name, const std::string& content) const {
        std::ofstream(file(name), std::ios::binary) << content;
        return file(name);
    }
    const std::string& path() const { return path_; }
    // Names in the directory (for "no stray temporary" checks).
    std::vector<std::string> list() const { return list_of(path_); }
    static std::vector<std::string> list_of(const std::string& dir) {
        std::vector<std::string> out;
        FILE* p = popen(("ls -A '" + dir + "'").c_str(), "r");
        char line[4096];
        while (p && std::fgets(line, sizeof line, p)) {
            std::string s = line;
            if (!s.empty() && s.back() == '\n') s.pop_back();
            out.push_back(s);
        }
        if (p) pclose(p);
        return out;
    }

private:
    std::string path_;
};

inline std::string slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

struct Curve {
    splice::formats::CurveInfo info;
    std::vector<splice::CubicBezier> segments;
    std::vector<bool> is_line;
    std::vector<std::vector<double>> points;
};

class Collect : public splice::formats::CurveHandler {
public:
    std::vector<Curve> curves;
    void begin_curve(const splice::formats::CurveInfo& info) override { curves.push_back({info, {}, {}, {}}); }
    void control_point(std::span<const double> r) override { curves.back().points.emplace_back(r.begin(), r.end()); }
    void segment(const splice::CubicBezier& c) override {
        curves.back().segments.push_back(c);
        curves.back().is_line.push_back(false);
    }
    void line(splice::Vec2 a, splice::Vec2 b) override {
        curves.back().segments.push_back(splice::CubicBezier::line(a, b));
        curves.back().is_line.push_back(true);
    }
    void end_curve() override {}
};

// Reads .pts text through the real reader; throws formats::Error like it.
inline std::vector<Curve> read_text(const std::string& text, const splice::formats::Overrides& o = {},
                                    const std::string& name = "t.pts") {
    TempDir dir;
    std::string path = dir.write(name, text);
    splice::formats::LineReader in(path);
    Collect c;
    splice::formats::read_pts(in, o, c);
    return c.curves;
}

// The message of the error reading `text` raises (with the temp path replaced by "t.pts").
inline std::string error_of(const std::string& text, int* status = nullptr,
                            const splice::formats::Overrides& o = {}) {
    TempDir dir;
    std::string path = dir.write("t.pts", text);
    try {
        splice::formats::LineReader in(path);
        Collect c;
        splice::formats::read_pts(in, o, c);
    } catch (const splice::formats::Error& e) {
        if (status) *status = e.exit_code();
        std::string m = e.what();
        if (m.rfind(path, 0) == 0) m = "t.pts" + m.substr(path.size());
        return m;
    }
    return "(no error)";
}

struct Run {
    int status = -1;     // exit status, or 128 + signal number
    bool signaled = false;
    long max_rss_kib = 0;  // peak resident memory of the child
    std::string out, err;
};

// Runs the splice binary with `args`, feeding `input` on stdin.
// `timeout_s` > 0 kills a hung run with SIGALRM (status 142).
inline Run run(const std::vector<std::string>& args, const std::string& input = "", const std::string& cwd = "",
               unsigned timeout_s = 0) {
    std::signal(SIGPIPE, SIG_IGN);
    int in_pipe[2], out_pipe[2], err_pipe[2];
    if (pipe(in_pipe) || pipe(out_pipe) || pipe(err_pipe)) return {};
    pid_t pid = fork();
    if (pid == 0) {
        dup2(in_pipe[0], 0);
        dup2(out_pipe[1], 1);
        dup2(err_pipe[1], 2);
        close(in_pipe[1]);
        close(out_pipe[0]);
        close(err_pipe[0]);
        if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(127);
        if (timeout_s > 0) alarm(timeout_s);  // pending alarms survive execve
        std::vector<char*> argv;
        std::string bin = SPLICE_BINARY;
        argv.push_back(bin.data());
        std::vector<std::string> copy = args;
        for (auto& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(bin.c_str(), argv.data());
        _exit(127);
    }
    close(in_pipe[0]);
    close(out_pipe[1]);
    close(err_pipe[1]);
    Run r;
    std::size_t written = 0;
    bool in_open = true;
    if (input.empty()) {
        close(in_pipe[1]);
        in_open = false;
    }
    bool out_open = true, err_open = true;
    while (out_open || err_open) {
        pollfd fds[3];
        int n = 0;
        int iout = -1, ierr = -1, iin = -1;
        if (out_open) { fds[n] = {out_pipe[0], POLLIN, 0}; iout = n++; }
        if (err_open) { fds[n] = {err_pipe[0], POLLIN, 0}; ierr = n++; }
        if (in_open) { fds[n] = {in_pipe[1], POLLOUT, 0}; iin = n++; }
        if (poll(fds, static_cast<nfds_t>(n), -1) < 0) break;
        char buf[65536];
        if (iout >= 0 && fds[iout].revents) {
            ssize_t k = read(out_pipe[0], buf, sizeof buf);
            if (k <= 0) out_open = false; else r.out.append(buf, static_cast<std::size_t>(k));
        }
        if (ierr >= 0 && fds[ierr].revents) {
            ssize_t k = read(err_pipe[0], buf, sizeof buf);
            if (k <= 0) err_open = false; else r.err.append(buf, static_cast<std::size_t>(k));
        }
        if (iin >= 0 && fds[iin].revents) {
            // POLLOUT means room for at least one page: a 4096-byte write does not block.
            ssize_t k = write(in_pipe[1], input.data() + written, std::min<std::size_t>(4096, input.size() - written));
            if (k > 0) written += static_cast<std::size_t>(k);
            if (k < 0 || written == input.size()) {
                close(in_pipe[1]);
                in_open = false;
            }
        }
    }
    if (in_open) close(in_pipe[1]);
    close(out_pipe[0]);
    close(err_pipe[0]);
    int st = 0;
    struct rusage ru {};
    wait4(pid, &st, 0, &ru);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    r.signaled = WIFSIGNALED(st);
    r.max_rss_kib = ru.ru_maxrss;
    return r;
}

// Seeded generator; SPLICE_TEST_SEED overrides the seed (printed by tests on failure).
// The numbers of each non-empty line of a text output ("x y" rows).
inline std::vector<std::vector<double>> rows(const std::string& text) {
    std::vector<std::vector<double>> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::istringstream ls(line);
        std::vector<double> r;
        double v;
        while (ls >> v) r.push_back(v);
        out.push_back(r);
    }
    return out;
}

// Failed as the house says: nothing on stdout, one "splice: " line on stderr.
inline bool one_line_error(const Run& r) {
    return r.out.empty() && r.err.rfind("splice: ", 0) == 0 && r.err.find('\n') == r.err.size() - 1;
}

inline std::mt19937_64& rng() {
    static std::mt19937_64 g([] {
        const char* s = std::getenv("SPLICE_TEST_SEED");
        return s ? std::strtoull(s, nullptr, 10) : 20261212ULL;
    }());
    return g;
}

inline double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng()); }

struct Size {
    unsigned w = 0, h = 0;
};

// Width and height from a PNG's IHDR (the test does not trust splice's reader).
inline Size png_size(const std::string& path) {
    std::string d = test::slurp(path);
    if (d.size() < 24 || d.compare(1, 3, "PNG") != 0) return {};
    auto be = [&](std::size_t i) {
        return (unsigned(static_cast<unsigned char>(d[i])) << 24) | (unsigned(static_cast<unsigned char>(d[i + 1])) << 16) |
               (unsigned(static_cast<unsigned char>(d[i + 2])) << 8) | unsigned(static_cast<unsigned char>(d[i + 3]));
    };
    return {be(16), be(20)};
}

inline int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

// Every point of a chain times s·2^k (scale-robustness tests).
inline std::vector<splice::CubicBezier> scaled_chain(const std::vector<splice::CubicBezier>& chain, double s, int k = 0) {
    auto f = [&](splice::Vec2 p) { return splice::Vec2{std::ldexp(s * p.x, k), std::ldexp(s * p.y, k)}; };
    std::vector<splice::CubicBezier> out;
    for (const auto& c : chain) out.push_back({f(c.p0), f(c.p1), f(c.p2), f(c.p3)});
    return out;
}

}  // namespace test
