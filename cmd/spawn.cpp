#include "spawn.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>

extern char** environ;

int splice_run_and_wait(const std::vector<std::string>& argv, const std::string& log_path) {
    std::vector<char*> args;
    std::vector<std::string> copy = argv;
    for (auto& a : copy) args.push_back(a.data());
    args.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    // Signals stay blocked from before the spawn until the child is
    // registered, so a SIGTERM meant for this run cannot miss the child
    // (the handler passes it on); the child starts with none blocked.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t none, all, before;
    sigemptyset(&none);
    sigfillset(&all);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
    pthread_sigmask(SIG_BLOCK, &all, &before);
    pid_t pid = 0;
    int rc = splice_stopping() ? ECANCELED : posix_spawn(&pid, args[0], &fa, &attr, args.data(), environ);
    std::size_t slot = rc == 0 ? splice_register_child(pid) : 0;
    pthread_sigmask(SIG_SETMASK, &before, nullptr);
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        errno = rc;
        return -1;
    }
    // Wait without reaping, forget the child, then reap: its pid cannot be
    // reused while still registered (a signal would reach another process).
    siginfo_t info {};
    while (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT) < 0 && errno == EINTR) {}
    splice_unregister_child(slot);
    int st = 0;
    int waited = 0;
    while ((waited = waitpid(pid, &st, 0)) < 0 && errno == EINTR) {}
    if (waited < 0) return -1;
    if (WIFEXITED(st)) return WEXITSTATUS(st);
    return 128 + WTERMSIG(st);
}
