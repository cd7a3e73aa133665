// Output: atomic files and held-back standard output.
//
// A regular file is written to a temporary beside the target (".NAME." plus a
// random suffix from mkstemp),
// checked on every write (not fsync'ed: see commit()), given the mode the umask allows and
// renamed into place by commit(). Until then the target is untouched; on any
// error or destruction the temporary is removed, and on a termination signal
// (SIGINT, SIGTERM, SIGHUP, …) or fatal signal (SIGABRT, SIGSEGV, SIGBUS,
// SIGFPE, SIGILL, SIGQUIT) too once the program has called
// remove_temporaries_on_signals() (below); only SIGKILL (the out-of-memory
// killer) can leave it then.
//
// A target whose folder is missing gets it made (mkdir -p), as -o DIR/ does.
// A target that is the input (the same file, through links too) is refused
// before anything is created (refuse_overwriting, files.hpp: 64).
//
// A target that exists and is not a regular file (/dev/null, /dev/stdout, a
// FIFO) is written directly, like standard output; a symbolic link is written
// through (the temporary goes beside the file it names).
//
// Standard output ("-") is held in memory up to kHoldBytes so that a run that
// fails early writes nothing; past that a streamable output is flushed as it
// goes (a later failure is then signalled by the exit status only). A
// non-streamable output (an SVG document, whose header is patched at the
// end) is held whole.
#pragma once

#include <cstddef>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>


namespace splice::formats {

// ---- Temporaries and signals ----
// Every Output writing a file registers its temporary (fixed slots in static
// storage) until it is committed or discarded. formats/ installs no signal
// handler by itself: handlers are process-wide, the program's to choose. A
// program calls remove_temporaries_on_signals() once, before its first Output
// (splice does, first thing in main), or calls remove_temporaries() from a
// handler of its own.

// Unlinks every registered temporary. Async-signal-safe (unlink only).
void remove_temporaries() noexcept;

// Installs, on the first call (later calls do nothing), a handler on each of
// the 19 signals whose default action ends the process: termination signals
// (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGXFSZ, SIGXCPU, SIGALRM,
// SIGUSR1, SIGUSR2, SIGVTALRM, SIGPROF, SIGSYS, SIGTRAP; not those the parent
// left ignored, as nohup does) and faults raised inside a library (SIGABRT
// from an abort or a failed allocation, SIGSEGV, SIGBUS, SIGFPE, SIGILL). It
// calls remove_temporaries(), then `before_death` (may be null; it must be
// async-signal-safe: splice stops its child processes there), and the
// process then dies of the same signal under the disposition it had before.
// Every thread that opens an Output afterwards gets an alternate signal
// stack, so that a stack overflow runs the handler too.
void remove_temporaries_on_signals(void (*before_death)() noexcept = nullptr);

// Gives the calling thread an alternate signal stack (once), unless it has
// one already (a sanitizer's, say).
void use_alternate_signal_stack();

class CommitGroup;

class Output {
public:
    static constexpr std::size_t kFirstBuffer = 16u << 10;  // grown on demand
    static constexpr std::size_t kWriteChunk = 1u << 20;    // a file is written in chunks of this
    static constexpr std::size_t kHoldBytes = 1u << 20;  // 64 MiB before 0.2: 137 MiB peaks on a pipe

    // `path` "-" means standard output. `input` (may be empty or "-") is refused
    // as a target when it names the same file (64). Throws Error (73) when the
    // temporary cannot be created.
    Output(const std::string& path, bool streamable, const std::string& input = {});
    ~Output();
    Output(const Output&) = delete;
    Output& operator=(const Output&) = delete;

    void write(std::string_view s) {
        if (len_ + s.size() > buf_size_) make_room(s.size());
        s.copy(buf_.get() + len_, s.size());
        len_ += s.size();
    }
    void put(char c) {
        if (len_ + 1 > buf_size_) make_room(1);
        buf_[len_++] = c;
    }
    // Room for `n` bytes at the end; advance with `advance(end)`.
    char* reserve(std::size_t n) {
        if (len_ + n > buf_size_) make_room(n);
        return buf_.get() + len_;
    }
    void advance(char* end) { len_ = static_cast<std::size_t>(end - buf_.get()); }

    // Bytes written so far (the offset of the next byte).
    std::size_t offset() const { return flushed_ + len_; }
    // Overwrites bytes already written (same length). For held stdout or files.
    void patch(std::size_t at, std::string_view bytes);

    // What was written, for a standard output that is held whole (not
    // streamable) and not committed: batches collect each input's result so.
    std::string_view held() const { return {buf_.get(), len_}; }

    // Makes the output final: renames the file into place, or writes stdout.
    // A file opened while a CommitGroup::Scope was open on this thread is
    // finished (written, closed) but left under its temporary name: the
    // group renames it.
    void commit();
    const std::string& name() const { return display_; }

private:
    void make_room(std::size_t n);
    void flush_buffer();
    void write_all(const char* p, std::size_t n);
    void discard() noexcept;

    std::string path_, display_, temp_;
    int fd_ = -1;
    std::FILE* direct_ = nullptr;  // a device or FIFO named by -o, written like stdout
    bool to_stdout_;
    bool streamable_;
    bool committed_ = false;
    std::size_t signal_slot_ = static_cast<std::size_t>(-1);  // where a signal finds temp_ (output.cpp)
    CommitGroup* group_ = nullptr;  // commit() hands the temporary to it
    std::unique_ptr<char[]> buf_;  // buf_size_ bytes, grown without zeroing (output.cpp)
    std::size_t buf_size_ = 0;
    std::size_t len_ = 0;
    std::size_t flushed_ = 0;
};

// Files committed together or not at all (an output and its depfile): while
// a Scope is open on a thread, every file Output opened on that thread is
// only finished by its commit(); the group's commit() then renames them all,
// in the order they were committed, and its destructor removes every one
// still pending (an error, or a depfile that could not be written). The
// temporaries stay registered for the signal handlers until renamed.
// Thread-safe: the jobs of a batch commit into one group.
class CommitGroup {
public:
    CommitGroup() = default;
    ~CommitGroup();
    CommitGroup(const CommitGroup&) = delete;
    CommitGroup& operator=(const CommitGroup&) = delete;

    // Renames every pending file into place (73 when one cannot be: the
    // rest are removed).
    void commit();

    class Scope {
    public:
        explicit Scope(CommitGroup& group);
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        CommitGroup* previous_;
    };

private:
    friend class Output;
    struct Pending {
        std::string temp, path, display;
        std::size_t slot;
    };
    void add(Pending p);
    std::mutex m_;
    std::vector<Pending> pending_;
};

}  // namespace splice::formats
