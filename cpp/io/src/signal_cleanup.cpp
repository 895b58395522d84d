// The table of things to clean up on SIGINT, SIGTERM and SIGHUP, and the handler that does it
// (microimpact/io/signal_cleanup.hpp).
#include "microimpact/io/signal_cleanup.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>
#include <utility>

#include <dirent.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace microimpact {
namespace {

constexpr std::size_t path_capacity = 4096;
enum State : int { vacant = 0, filling, file, directory, tree, child };

// A slot is written by one thread at a time (claimed with a compare-exchange) and read by
// the handler in any thread. The generation is bumped before the path changes, so that the
// handler can tell a path it copied whole from one overwritten meanwhile (a seqlock).
struct Slot {
    std::atomic<int> state{vacant};
    std::atomic<unsigned> generation{0};
    std::atomic<long> pid{0};
    char path[path_capacity];
};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<unsigned>::is_always_lock_free &&
              std::atomic<long>::is_always_lock_free);

// 1 MiB of zero pages, of which only the slots used are ever touched.
Slot table[signal_cleanup_slots];

// The slot's path (or pid) if the slot holds `kind` and did not change while it was read.
bool stable_read(const Slot& s, int kind, char* path, long& pid) {
    const unsigned before = s.generation.load(std::memory_order_acquire);
    if (s.state.load(std::memory_order_acquire) != kind) return false;
    std::size_t i = 0;
    for (; i + 1 < path_capacity && s.path[i] != '\0'; ++i) path[i] = s.path[i];
    path[i] = '\0';
    pid = s.pid.load(std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_acquire);
    return s.generation.load(std::memory_order_relaxed) == before &&
           s.state.load(std::memory_order_relaxed) == kind;
}

// Removes `name` in the directory `dir_fd` with everything below it, on the stack alone (no
// allocation): what a staging directory holds is a few levels deep.
void remove_tree_at(int dir_fd, const char* name, int depth) {
    if (::unlinkat(dir_fd, name, 0) == 0 || (errno != EISDIR && errno != EPERM) || depth > 16) return;
    const int fd = ::openat(dir_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    alignas(dirent64) char buf[2048];
    // Entries removed while reading may shift the listing: read it again (a few times at most,
    // should something refuse to go).
    for (int pass = 0, removed = 1; removed != 0 && pass < 4; ++pass) {
        removed = 0;
        ::lseek(fd, 0, SEEK_SET);
        for (ssize_t n; (n = ::getdents64(fd, buf, sizeof buf)) > 0;)
            for (ssize_t at = 0; at < n;) {
                const auto* e = reinterpret_cast<const dirent64*>(buf + at);
                at += e->d_reclen;
                if (std::strcmp(e->d_name, ".") == 0 || std::strcmp(e->d_name, "..") == 0) continue;
                remove_tree_at(fd, e->d_name, depth + 1);
                removed = 1;
            }
    }
    ::close(fd);
    ::unlinkat(dir_fd, name, AT_REMOVEDIR);
}

// A tree that other threads of the program may still be writing into (a sweep's rows, a
// figure's table): renamed first (PATH~, still hidden debris), so that no thread can create
// anything in it by its path any more, then removed.
void remove_tree_away(char* path) {
    const std::size_t n = std::strlen(path);
    if (n + 2 > path_capacity) return remove_tree_at(AT_FDCWD, path, 0);
    char moved[path_capacity];
    std::memcpy(moved, path, n);
    moved[n] = '~';
    moved[n + 1] = '\0';
    remove_tree_at(AT_FDCWD, ::rename(path, moved) == 0 ? moved : path, 0);
}

extern "C" void clean_up_and_reraise(int sig) {
    const int saved_errno = errno;
    char path[path_capacity];
    long pid = 0;
    // Children first, so that none writes into a folder while it is being emptied.
    for (const Slot& s : table)
        if (stable_read(s, child, path, pid) && pid > 0) {
            ::kill(static_cast<pid_t>(pid), SIGKILL);
            while (::waitpid(static_cast<pid_t>(pid), nullptr, 0) < 0 && errno == EINTR) {
            }
        }
    for (const Slot& s : table)
        if (stable_read(s, file, path, pid)) ::unlink(path);
    for (const Slot& s : table)
        if (stable_read(s, directory, path, pid)) ::rmdir(path);
    for (const Slot& s : table)
        if (stable_read(s, tree, path, pid)) remove_tree_away(path);
    errno = saved_errno;
    // SA_RESETHAND restored the default action; the signal is blocked while this handler
    // runs, so it is delivered, and ends the process, as soon as the handler returns.
    ::raise(sig);
}

void install_handlers() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction old {};
            // Only where the default action would end the process: an ignored signal (nohup,
            // a background job) stays ignored, and a handler someone else installed stays.
            if (::sigaction(sig, nullptr, &old) != 0 || (old.sa_flags & SA_SIGINFO) != 0 ||
                old.sa_handler != SIG_DFL)
                continue;
            struct sigaction sa {};
            sa.sa_handler = clean_up_and_reraise;
            sigemptyset(&sa.sa_mask);
            for (const int other : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, other);
            sa.sa_flags = SA_RESETHAND;
            ::sigaction(sig, &sa, nullptr);
        }
    });
}

int acquire(int kind, const char* path, long pid) {
    if (path != nullptr && std::strlen(path) >= path_capacity) return -1;
    install_handlers();
    for (int i = 0; i < signal_cleanup_slots; ++i) {
        Slot& s = table[i];
        int expected = vacant;
        if (!s.state.compare_exchange_strong(expected, filling, std::memory_order_acq_rel)) continue;
        s.generation.fetch_add(1, std::memory_order_relaxed);
        std::atomic_thread_fence(std::memory_order_release);
        std::strcpy(s.path, path != nullptr ? path : "");
        s.pid.store(pid, std::memory_order_relaxed);
        s.state.store(kind, std::memory_order_release);
        return i;
    }
    return -1;
}

}  // namespace

SignalCleanup::SignalCleanup(const std::filesystem::path& path, Kind kind)
    : slot_(acquire(kind == Kind::file ? file : kind == Kind::directory ? directory : tree, path.c_str(), 0)) {}

SignalCleanup SignalCleanup::child(long pid) {
    SignalCleanup c;
    c.slot_ = acquire(State::child, nullptr, pid);
    return c;
}

SignalCleanup::SignalCleanup(SignalCleanup&& other) noexcept : slot_(std::exchange(other.slot_, -1)) {}

SignalCleanup& SignalCleanup::operator=(SignalCleanup&& other) noexcept {
    if (this != &other) {
        release();
        slot_ = std::exchange(other.slot_, -1);
    }
    return *this;
}

void SignalCleanup::release() {
    if (slot_ < 0) return;
    table[slot_].state.store(vacant, std::memory_order_release);
    slot_ = -1;
}

}  // namespace microimpact
