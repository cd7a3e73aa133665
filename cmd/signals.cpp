// splice's signal policy and its child registry: the handlers are installed
// first thing in main (formats' cleanup of temporaries, output.hpp), and a
// signal that ends splice first stops the children golden is waiting for.
// This file names namespace splice; spawn.cpp cannot (its <fcntl.h>
// declares ::splice()), so the registry is reached through spawn.hpp's
// global functions.
#include <signal.h>
#include <sys/wait.h>
#include <time.h>

#include <atomic>
#include <cstddef>

#include <splice/formats/output.hpp>

#include "signals.hpp"
#include "spawn.hpp"

namespace {

// Children to stop before dying: pids in atomic slots, 0 when free. 64
// slots: golden runs at most kMaxJobs (32) stages at once.
constexpr std::size_t kSlots = 64;
std::atomic<pid_t> g_child[kSlots];
static_assert(std::atomic<pid_t>::is_always_lock_free, "the handler reads child pids");
// Set by the handler before it looks at the slots: no child starts after it.
std::atomic<bool> g_stopping{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the handler sets the flag");

// SIGTERM to every registered child, then wait for each (they remove their
// temporaries and die); one that is still alive after 5 s gets SIGKILL.
// Async-signal-safe: kill, waitpid, nanosleep.
void stop_children() noexcept {
    g_stopping.store(true, std::memory_order_seq_cst);
    bool any = false;
    for (auto& c : g_child)
        if (pid_t pid = c.load(std::memory_order_acquire); pid > 0) kill(pid, SIGTERM), any = true;
    if (!any) return;
    for (int waited_ms = 0;; waited_ms += 10) {
        bool alive = false;
        for (auto& c : g_child) {
            pid_t pid = c.load(std::memory_order_acquire);
            if (pid <= 0) continue;
            pid_t r = waitpid(pid, nullptr, WNOHANG);
            if (r == 0) alive = true;  // still running (r < 0: reaped by its waiting thread)
            else c.store(0, std::memory_order_release);
        }
        if (!alive) break;
        if (waited_ms >= 5000) {
            for (auto& c : g_child)
                if (pid_t pid = c.load(std::memory_order_acquire); pid > 0) kill(pid, SIGKILL);
            break;
        }
        struct timespec ten_ms {0, 10 * 1000 * 1000};
        nanosleep(&ten_ms, nullptr);
    }
    // The other threads went on while the children stopped (writing a diff
    // image, say): their temporaries go too.
    splice::formats::remove_temporaries();
}

}  // namespace

bool splice_stopping() { return g_stopping.load(std::memory_order_seq_cst); }

std::size_t splice_register_child(pid_t pid) {
    splice::formats::use_alternate_signal_stack();
    std::size_t slot = kSlots;
    for (std::size_t i = 0; i < kSlots && slot == kSlots; ++i) {
        pid_t expected = 0;
        if (g_child[i].compare_exchange_strong(expected, pid, std::memory_order_seq_cst)) slot = i;
    }
    // The handler sets the flag, then reads the slots; this thread stored the
    // pid, then reads the flag (both sequentially consistent): either the
    // handler sees the pid, or this thread sees the flag and stops the child.
    if (g_stopping.load(std::memory_order_seq_cst)) kill(pid, SIGTERM);
    return slot;
}

void splice_unregister_child(std::size_t slot) {
    if (slot < kSlots) g_child[slot].store(0, std::memory_order_release);
}

namespace splice::cmd {

void install_signal_handlers() { formats::remove_temporaries_on_signals(stop_children); }

}  // namespace splice::cmd
