#include <splice/formats/output.hpp>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <pthread.h>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/input.hpp>

#include "byte_buffer.hpp"

namespace splice::formats {
namespace {

constexpr std::size_t kSignalStackBytes = 64 * 1024;

// The temporaries to remove when a signal ends the process. Several outputs
// may be open at once (golden -j writes from worker threads, a batch with
// --depfile holds every output until its rules are written), so each has a
// slot: a path on the heap and an atomic state, which is all the cleanup
// reads; it calls only async-signal-safe functions (unlink, sigaction,
// raise). Slots come in chunks of 64, a new chunk linked in when all are
// taken (never freed), so any number of outputs is covered.
//
// The handler (installed only by remove_temporaries_on_signals) removes
// them, calls the program's hook, and the process then dies of the same
// signal under the disposition it had before (SIG_DFL, or a sanitizer's
// handler): a signal someone sent is raised again, a real fault returns and
// repeats. It runs on an alternate stack of the thread that registered an
// output, so a stack overflow is covered too. SIGKILL cannot be caught.
enum SlotState : int { kFree = 0, kFilling = 1, kReady = 2 };
struct SlotChunk {
    static constexpr std::size_t kSize = 64;
    std::atomic<int> state[kSize];
    std::atomic<char*> path[kSize];  // owned; replaced only while the slot is kFilling
    std::size_t capacity[kSize];     // of path[i], for its next owner (never read by the handler)
    std::atomic<SlotChunk*> next{nullptr};
};
SlotChunk g_slots;
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<char*>::is_always_lock_free,
              "the handler reads slot states and paths");

constexpr int kCleanupSignals[] = {SIGINT,  SIGTERM, SIGHUP,  SIGQUIT,   SIGPIPE, SIGXFSZ, SIGXCPU, SIGALRM,
                                   SIGUSR1, SIGUSR2, SIGVTALRM, SIGPROF, SIGSYS,  SIGTRAP, SIGABRT, SIGSEGV,
                                   SIGBUS,  SIGFPE,  SIGILL};
constexpr std::size_t kSignalCount = sizeof kCleanupSignals / sizeof kCleanupSignals[0];
struct sigaction g_previous[kSignalCount];
std::once_flag g_install_once;
std::atomic<bool> g_installed{false};  // outputs then give their thread an alternate signal stack
void (*g_before_death)() noexcept = nullptr;

bool is_fault(int sig) { return sig == SIGSEGV || sig == SIGBUS || sig == SIGFPE || sig == SIGILL; }

// A temporary being created and registered (Output's constructor), and
// whether a handler has begun: the handler, which may run on any thread,
// waits for creations under way to register their file, and none starts
// after it (SignalsHeld only keeps the signal off the creating thread).
std::atomic<int> g_creating{0};
std::atomic<bool> g_dying{false};
static_assert(std::atomic<int>::is_always_lock_free, "the handler reads the count");

extern "C" void remove_temp_and_die(int sig, siginfo_t* info, void*) {
    g_dying.store(true, std::memory_order_seq_cst);
    // At most 1 s (a creation takes microseconds; bounded so a fault inside
    // one cannot hang the process).
    for (int waited = 0; g_creating.load(std::memory_order_seq_cst) > 0 && waited < 1000; ++waited) {
        struct timespec one_ms {0, 1000 * 1000};
        nanosleep(&one_ms, nullptr);
    }
    remove_temporaries();
    if (g_before_death) g_before_death();
    for (std::size_t i = 0; i < kSignalCount; ++i) {
        if (kCleanupSignals[i] != sig) continue;
        struct sigaction before = g_previous[i];
        if (before.sa_handler == SIG_IGN) before.sa_handler = SIG_DFL;  // a fault cannot be ignored
        sigaction(sig, &before, nullptr);
    }
    if (!is_fault(sig) || !info || info->si_code <= 0) raise(sig);  // sent (kill, abort): delivered on return
}

void install_handlers() {
    struct sigaction sa {};
    sa.sa_sigaction = remove_temp_and_die;
    sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
    sigemptyset(&sa.sa_mask);
    for (std::size_t i = 0; i < kSignalCount; ++i) {
        int sig = kCleanupSignals[i];
        sigaction(sig, nullptr, &g_previous[i]);
        if (!is_fault(sig) && sig != SIGABRT && g_previous[i].sa_handler == SIG_IGN) continue;  // nohup, background jobs
        sigaction(sig, &sa, nullptr);
    }
}

// The slot now holding `path` (chunk k, index i: k·64 + i).
std::size_t register_temp(const std::string& path) {
    if (g_installed.load(std::memory_order_acquire)) use_alternate_signal_stack();
    std::size_t base = 0;
    for (SlotChunk* c = &g_slots;; base += SlotChunk::kSize) {
        for (std::size_t i = 0; i < SlotChunk::kSize; ++i) {
            int expected = kFree;
            if (!c->state[i].compare_exchange_strong(expected, kFilling, std::memory_order_acq_rel)) continue;
            char* p = c->path[i].load(std::memory_order_relaxed);
            if (!p || c->capacity[i] <= path.size()) {
                delete[] p;
                c->capacity[i] = std::max<std::size_t>(path.size() + 1, 256);
                p = new char[c->capacity[i]];
                c->path[i].store(p, std::memory_order_relaxed);
            }
            std::memcpy(p, path.c_str(), path.size() + 1);
            c->state[i].store(kReady, std::memory_order_release);
            return base + i;
        }
        SlotChunk* next = c->next.load(std::memory_order_acquire);
        if (!next) {
            auto* fresh = new SlotChunk();
            if (c->next.compare_exchange_strong(next, fresh, std::memory_order_acq_rel)) next = fresh;
            else delete fresh;  // another thread linked one first: `next` is it
        }
        c = next;
    }
}

void unregister_temp(std::size_t slot) {
    if (slot == static_cast<std::size_t>(-1)) return;
    SlotChunk* c = &g_slots;
    for (; slot >= SlotChunk::kSize && c; slot -= SlotChunk::kSize) c = c->next.load(std::memory_order_acquire);
    if (c) c->state[slot].store(kFree, std::memory_order_release);
}

// The termination signals held back while a temporary is created and
// registered, so that none arrives between the two (the handler would not
// know the file yet). Faults are not blocked: they are synchronous.
class SignalsHeld {
public:
    SignalsHeld() {
        sigset_t set;
        sigemptyset(&set);
        for (int sig : kCleanupSignals)
            if (!is_fault(sig) && sig != SIGABRT) sigaddset(&set, sig);
        pthread_sigmask(SIG_BLOCK, &set, &old_);
    }
    ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

private:
    sigset_t old_;
};

std::string errno_text(int e) { return std::strerror(e); }

thread_local CommitGroup* t_group = nullptr;  // the Scope open on this thread

mode_t current_umask() {
    mode_t m = umask(0);
    umask(m);
    return m;
}

}  // namespace

void remove_temporaries() noexcept {
    for (SlotChunk* c = &g_slots; c; c = c->next.load(std::memory_order_acquire))
        for (std::size_t i = 0; i < SlotChunk::kSize; ++i)
            if (c->state[i].load(std::memory_order_acquire) == kReady)
                if (const char* p = c->path[i].load(std::memory_order_acquire)) unlink(p);
}

void remove_temporaries_on_signals(void (*before_death)() noexcept) {
    std::call_once(g_install_once, [before_death] {
        g_before_death = before_death;
        install_handlers();
        g_installed.store(true, std::memory_order_release);
    });
}

void use_alternate_signal_stack() {
    thread_local bool done = false;
    if (done) return;
    done = true;
    stack_t current {};
    if (sigaltstack(nullptr, &current) == 0 && !(current.ss_flags & SS_DISABLE)) return;  // a sanitizer's, say
    thread_local std::unique_ptr<char[]> stack(new char[kSignalStackBytes]);
    stack_t st {};
    st.ss_sp = stack.get();
    st.ss_size = kSignalStackBytes;
    sigaltstack(&st, nullptr);
}

Output::Output(const std::string& path, bool streamable, const std::string& input)
    : path_(path), display_(path == "-" ? "<stdout>" : path), to_stdout_(path == "-"), streamable_(streamable) {
    // Small first: a figure's few KiB stay in malloc's heap (no mmap, munmap
    // or page faults for a 1 MiB block); make_room grows it to kWriteChunk.
    resize_buffer(buf_, buf_size_, kFirstBuffer, 0);
    if (to_stdout_) {
        fd_ = STDOUT_FILENO;
        return;
    }
    refuse_overwriting(path, {input});  // 64, before anything is created
    struct stat target {};
    bool exists = stat(path.c_str(), &target) == 0;
    if (exists && S_ISDIR(target.st_mode)) throw Error(kExitCantCreate, display_ + ": is a directory");
    if (exists && !S_ISREG(target.st_mode)) {
        // A device, FIFO or socket (/dev/null, /dev/stdout, a named pipe): write
        // to it directly, like standard output. Renaming over it would replace it.
        direct_ = std::fopen(path.c_str(), "we");
        if (!direct_) throw Error(kExitCantCreate, display_ + ": cannot open: " + errno_text(errno));
        fd_ = fileno(direct_);
        to_stdout_ = true;
        return;
    }
    if (exists) {
        // Write through a symbolic link: the temporary goes beside the real file.
        if (char* real = realpath(path.c_str(), nullptr)) {
            path_ = real;
            std::free(real);
        }
    }
    std::string dir = ".", base = path_;
    if (auto slash = path_.rfind('/'); slash != std::string::npos) {
        dir = slash == 0 ? "/" : path_.substr(0, slash);
        base = path_.substr(slash + 1);
    }
    const std::string pattern = (dir == "/" ? "" : dir) + "/." + base + ".XXXXXX";
    for (int attempt = 0;; ++attempt) {
        temp_ = pattern;
        // Created and registered with no termination signal in between: one
        // arriving then waits until the handler knows the file.
        SignalsHeld held;
        g_creating.fetch_add(1, std::memory_order_seq_cst);
        while (g_dying.load(std::memory_order_seq_cst)) {  // the process is being ended by a signal: create nothing
            g_creating.fetch_sub(1, std::memory_order_seq_cst);
            struct timespec ten_ms {0, 10 * 1000 * 1000};
            nanosleep(&ten_ms, nullptr);
            g_creating.fetch_add(1, std::memory_order_seq_cst);
        }
        fd_ = mkstemp(temp_.data());
        if (fd_ >= 0) signal_slot_ = register_temp(temp_);
        g_creating.fetch_sub(1, std::memory_order_seq_cst);
        if (fd_ >= 0) break;
        int e = errno;
        temp_.clear();
        // A missing folder is made (mkdir -p), as -o DIR/ and --depfile make theirs.
        if ((e == ENOENT || e == ENOTDIR) && attempt == 0 && dir != "." && dir != "/") {
            make_dirs(dir);
            continue;
        }
        throw Error(kExitCantCreate, display_ + ": cannot create: " + errno_text(e));
    }
    group_ = t_group;
}

Output::~Output() {
    if (!committed_) discard();
}

void Output::discard() noexcept {
    if (direct_) std::fclose(direct_);
    else if (fd_ >= 0 && !to_stdout_) close(fd_);
    direct_ = nullptr;
    fd_ = -1;
    if (!temp_.empty()) {
        unlink(temp_.c_str());
        unregister_temp(signal_slot_);
        temp_.clear();
    }
}

void Output::write_all(const char* p, std::size_t n) {
    int fd = fd_;
    while (n > 0) {
        ssize_t w = ::write(fd, p, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            throw Error(kExitIo, display_ + ": write error: " + errno_text(errno));
        }
        p += w;
        n -= static_cast<std::size_t>(w);
    }
}

void Output::flush_buffer() {
    write_all(buf_.get(), len_);
    flushed_ += len_;
    len_ = 0;
}

void Output::make_room(std::size_t n) {
    // Files flush whenever the buffer fills; stdout only once past kHoldBytes
    // and only when the format allows it.
    // A file's buffer first grows to kWriteChunk, so writes stay large.
    bool may_flush = !to_stdout_ ? buf_size_ >= kWriteChunk : (streamable_ && (flushed_ > 0 || len_ >= kHoldBytes));
    if (may_flush && len_ > 0) flush_buffer();
    if (len_ + n > buf_size_) {
        // Grow geometrically, but a streamable stdout never past the hold size.
        std::size_t want = std::max(buf_size_ * 2, len_ + n);
        if (to_stdout_ && streamable_) want = std::max(std::min(want, kHoldBytes + (1u << 20)), len_ + n);
        resize_buffer(buf_, buf_size_, want, len_);
    }
}

void Output::patch(std::size_t at, std::string_view bytes) {
    if (at >= flushed_) {
        bytes.copy(buf_.get() + (at - flushed_), bytes.size());
        return;
    }
    // Only files flush before commit when patching is needed (stdout SVG is held).
    std::size_t done = 0;
    while (done < bytes.size()) {
        ssize_t w = pwrite(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(at + done));
        if (w < 0) {
            if (errno == EINTR) continue;
            throw Error(kExitIo, display_ + ": write error: " + errno_text(errno));
        }
        done += static_cast<std::size_t>(w);
    }
}

void Output::commit() {
    flush_buffer();
    if (to_stdout_) {
        if (direct_ && std::fclose(direct_) != 0) {
            direct_ = nullptr;
            throw Error(kExitIo, display_ + ": write error: " + errno_text(errno));
        }
        direct_ = nullptr;
        committed_ = true;
        return;
    }
    // No fsync: like gcc, make and rsvg-convert, a figure tool leaves
    // durability across power loss to the file system. What protects make is
    // the rename: the target is either the old file or the complete new one.
    // Every write, close and rename error is still checked.
    if (fchmod(fd_, 0666 & ~current_umask()) != 0)
        throw Error(kExitIo, display_ + ": cannot set mode: " + errno_text(errno));
    if (close(fd_) != 0) {
        fd_ = -1;
        throw Error(kExitIo, display_ + ": write error: " + errno_text(errno));
    }
    fd_ = -1;
    if (group_) {
        // Finished under its temporary name; the group renames it (or removes it).
        group_->add(CommitGroup::Pending{temp_, path_, display_, signal_slot_});
        temp_.clear();
        signal_slot_ = static_cast<std::size_t>(-1);
        committed_ = true;
        return;
    }
    if (rename(temp_.c_str(), path_.c_str()) != 0)
        throw Error(kExitCantCreate, display_ + ": cannot create: " + errno_text(errno));
    unregister_temp(signal_slot_);
    temp_.clear();
    committed_ = true;
}

// ---- CommitGroup ----

CommitGroup::~CommitGroup() {
    for (auto& p : pending_) {
        unlink(p.temp.c_str());
        unregister_temp(p.slot);
    }
}

void CommitGroup::add(Pending p) {
    std::lock_guard<std::mutex> lock(m_);
    pending_.push_back(std::move(p));
}

void CommitGroup::commit() {
    std::lock_guard<std::mutex> lock(m_);
    for (std::size_t i = 0; i < pending_.size(); ++i) {
        Pending& p = pending_[i];
        if (rename(p.temp.c_str(), p.path.c_str()) != 0) {
            int e = errno;
            std::string display = p.display;
            pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(i));  // the rest: removed
            throw Error(kExitCantCreate, display + ": cannot create: " + errno_text(e));
        }
        unregister_temp(p.slot);
    }
    pending_.clear();
}

CommitGroup::Scope::Scope(CommitGroup& group) : previous_(t_group) { t_group = &group; }
CommitGroup::Scope::~Scope() { t_group = previous_; }

}  // namespace splice::formats
