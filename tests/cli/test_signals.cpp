// Cleanup on any death: a fatal signal raised inside a library
// (SIGABRT from a failed allocation, SIGSEGV, SIGBUS, SIGFPE, SIGILL) removes
// the temporary output like SIGTERM and SIGINT do, and the process dies of
// that same signal. Each signal is sent to the real binary while it waits on
// its standard input with the temporary open (no crash switch in splice).
#include <doctest/doctest.h>

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <sys/resource.h>

#include <cstdlib>

#include <chrono>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>

#include "support.hpp"

extern char** environ;

namespace {

// Sanitizer runtimes catch SIGSEGV, SIGBUS and SIGFPE themselves (and would
// exit 1 with a report): the child's environment lets them through to
// splice's handler.
std::vector<std::string> child_environment() {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "ASAN_OPTIONS=", 13) != 0 && std::strncmp(*e, "UBSAN_OPTIONS=", 14) != 0) env.emplace_back(*e);
    for (const char* var : {"ASAN_OPTIONS", "UBSAN_OPTIONS"}) {
        const char* old = std::getenv(var);
        std::string v = std::string(var) + "=" + (old ? std::string(old) + ":" : std::string());
        env.push_back(v + "handle_segv=0:handle_sigbus=0:handle_sigfpe=0:handle_sigill=0:handle_abort=0");
    }
    return env;
}

std::vector<char*> pointers(std::vector<std::string>& v) {
    std::vector<char*> p;
    for (auto& s : v) p.push_back(s.data());
    p.push_back(nullptr);
    return p;
}

struct Death {
    bool signaled = false;
    int signal = 0;
    std::vector<std::string> left;  // names in the output directory afterwards
    bool saw_temp = false;
};

// Starts `splice ARGS -o DIR/out.svg` reading stdin from a pipe kept open,
// waits for the temporary beside the target, sends `sig`.
Death kill_mid_run(int sig, std::vector<std::string> args) {
    test::TempDir dir;
    std::string out = dir.file("out.svg");
    args.push_back("-o");
    args.push_back(out);
    int in_pipe[2];
    REQUIRE(pipe(in_pipe) == 0);
    // No core files from the deliberate deaths (the limit is inherited).
    struct rlimit none {0, 0};
    setrlimit(RLIMIT_CORE, &none);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, in_pipe[0], 0);
    posix_spawn_file_actions_addclose(&fa, in_pipe[1]);
    args.insert(args.begin(), SPLICE_BINARY);
    std::vector<std::string> env = child_environment();
    auto argv = pointers(args), envp = pointers(env);
    pid_t pid = -1;
    REQUIRE(posix_spawn(&pid, SPLICE_BINARY, &fa, nullptr, argv.data(), envp.data()) == 0);
    posix_spawn_file_actions_destroy(&fa);
    close(in_pipe[0]);
    std::string some = "0 0\n1 1\n2 0\n";
    REQUIRE(write(in_pipe[1], some.data(), some.size()) == static_cast<ssize_t>(some.size()));
    Death d;
    for (int i = 0; i < 2500 && dir.list().empty(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    auto names = dir.list();
    d.saw_temp = names.size() == 1 && names[0].rfind(".out.svg.", 0) == 0;
    kill(pid, sig);
    int st = 0;
    waitpid(pid, &st, 0);
    close(in_pipe[1]);
    d.signaled = WIFSIGNALED(st);
    d.signal = d.signaled ? WTERMSIG(st) : 0;
    d.left = dir.list();
    return d;
}

}  // namespace

TEST_CASE("every fatal signal removes the temporary, and splice dies of that signal") {
    for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGQUIT, SIGTERM, SIGINT, SIGHUP, SIGPIPE, SIGXFSZ, SIGALRM,
                    SIGUSR1, SIGUSR2, SIGXCPU}) {
        CAPTURE(strsignal(sig));
        Death d = kill_mid_run(sig, {"convert", "-"});
        CHECK(d.saw_temp);
        CHECK(d.signaled);
        CHECK(d.signal == sig);
        CHECK(d.left.empty());  // neither the temporary nor out.svg
    }
}

TEST_CASE("SIGKILL cannot be caught: the temporary .NAME.XXXXXX stays (documented)") {
    Death d = kill_mid_run(SIGKILL, {"convert", "-"});
    CHECK(d.signal == SIGKILL);
    REQUIRE(d.left.size() == 1);
    CHECK(d.left[0].rfind(".out.svg.", 0) == 0);
    CHECK(d.left[0].size() == std::string(".out.svg.XXXXXX").size());
}

TEST_CASE("SIGTERM to `golden check -j 2` stops its stages: no temporary file is left anywhere") {
    // Two cases whose first stage (convert) reads a FIFO that the test keeps
    // open after a few points: each child holds a temporary in the output
    // folder and waits. SIGTERM goes to the golden process only (as a CI
    // timeout sends it); it must pass it on and wait, so the children remove
    // their temporaries before it dies.
    test::TempDir dir;
    std::string suite = dir.file("suite");
    std::string out = dir.file("out");
    REQUIRE(test::sh("mkdir -p '" + suite + "' '" + out + "'") == 0);
    std::vector<std::string> fifos;
    std::string manifest = "# two cases that wait on their input\n";
    for (const char* name : {"one", "two"}) {
        std::string fifo = suite + "/" + name + ".pts";
        REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
        fifos.push_back(fifo);
        manifest += std::string(name) + " " + name + ".pts convert --to svg | render --width 50\n";
    }
    std::ofstream(suite + "/MANIFEST") << manifest;
    std::vector<std::string> args{SPLICE_BINARY, "golden", "check", suite + "/MANIFEST", "--out", out, "-j", "2"};
    std::vector<std::string> env = child_environment();
    auto argv = pointers(args), envp = pointers(env);
    pid_t pid = -1;
    REQUIRE(posix_spawn(&pid, SPLICE_BINARY, nullptr, nullptr, argv.data(), envp.data()) == 0);
    // "r+" (O_RDWR) opens a FIFO without waiting for the reader; the test
    // keeps it open. (<fcntl.h> is not included: its ::splice() hides namespace splice.)
    std::vector<std::FILE*> writers;
    for (const auto& f : fifos) {
        std::FILE* w = std::fopen(f.c_str(), "r+");
        REQUIRE(w != nullptr);
        std::fputs("0 0\n1 1\n2 0\n", w);
        std::fflush(w);
        writers.push_back(w);
    }
    auto temporaries = [&] {
        int n = 0;
        for (const auto& name : test::TempDir::list_of(out))
            if (!name.empty() && name[0] == '.') ++n;
        return n;
    };
    for (int i = 0; i < 2500 && temporaries() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    CHECK(temporaries() == 2);  // both stages are running, each with its temporary
    kill(pid, SIGTERM);
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(WIFSIGNALED(st));
    CHECK(WTERMSIG(st) == SIGTERM);
    CHECK(temporaries() == 0);
    for (const auto& name : test::TempDir::list_of(out)) CHECK(name.find(".svg") == std::string::npos);  // no stage output
    for (std::FILE* w : writers) std::fclose(w);
}

TEST_CASE("SIGTERM to `golden check -j 2` starts no new stage once the signal has arrived") {
    // Four cases whose stage reads a FIFO kept open: two run, two wait for a
    // thread. SIGTERM stops the two running stages; their threads must not
    // start the next cases' (each stage's log is made as it starts). A few
    // runs: the start used to come 10-20 ms after the signal, every time.
    for (int run = 0; run < 3; ++run) {
        test::TempDir dir;
        std::string suite = dir.file("suite"), out = dir.file("out");
        REQUIRE(test::sh("mkdir -p '" + suite + "' '" + out + "'") == 0);
        std::vector<std::string> fifos;
        std::string manifest;
        for (const char* name : {"one", "two", "three", "four"}) {
            std::string fifo = suite + "/" + name + ".pts";
            REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
            fifos.push_back(fifo);
            manifest += std::string(name) + " " + name + ".pts convert --to svg | render --width 50\n";
        }
        std::ofstream(suite + "/MANIFEST") << manifest;
        std::vector<std::string> args{SPLICE_BINARY, "golden", "check", suite + "/MANIFEST", "--out", out, "-j", "2"};
        std::vector<std::string> env = child_environment();
        auto argv = pointers(args), envp = pointers(env);
        pid_t pid = -1;
        REQUIRE(posix_spawn(&pid, SPLICE_BINARY, nullptr, nullptr, argv.data(), envp.data()) == 0);
        std::vector<std::FILE*> writers;
        for (const auto& f : fifos) {
            std::FILE* w = std::fopen(f.c_str(), "r+");
            REQUIRE(w != nullptr);
            writers.push_back(w);
        }
        auto count = [&](const std::string& what) {
            int n = 0;
            for (const auto& name : test::TempDir::list_of(out))
                if (name.find(what) != std::string::npos) ++n;
            return n;
        };
        for (int i = 0; i < 2500 && count(".stage1.log") < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
        REQUIRE(count(".stage1.log") == 2);  // two stages running
        kill(pid, SIGTERM);
        int st = 0;
        waitpid(pid, &st, 0);
        CHECK(WIFSIGNALED(st));
        CHECK(count(".stage1.log") == 2);  // no third case started
        CHECK(count(".stage2.log") == 0);
        for (const auto& name : test::TempDir::list_of(out)) CHECK(name[0] != '.');  // no temporary
        for (std::FILE* w : writers) std::fclose(w);  // an orphan stage, were there one, would read EOF and end
    }
}
