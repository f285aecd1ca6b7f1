#include "app/crash_log.h"

#include <execinfo.h>
#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iterator>

namespace app {
namespace {

char g_crash_path[512];
// The handled signals' names, looked up at install time: strsignal is not async-signal-safe.
constexpr int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
char g_signal_name[std::size(kFatalSignals)][64];

const char* signal_name(int sig) {
    for (std::size_t i = 0; i < std::size(kFatalSignals); ++i)
        if (kFatalSignals[i] == sig) return g_signal_name[i];
    return "unknown signal";
}

std::string log_path() {
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
    return ((ec ? std::filesystem::path("/tmp") : dir) / ("rendu-backtrace-" + std::to_string(::getpid()) + ".txt")).string();
}

// Only calls that are safe in a signal handler: open, write, close, strlen, _exit; backtrace and
// backtrace_symbols_fd, which glibc documents as not allocating once libgcc is loaded (install_crash_handlers).
void on_fatal_signal(int sig) {
    void* frames[64];
    const int count = backtrace(frames, 64);
    const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
        const char* name = signal_name(sig);
        (void)!::write(fd, "fatal signal: ", 14);
        (void)!::write(fd, name, std::strlen(name));
        (void)!::write(fd, "\n", 1);
        backtrace_symbols_fd(frames, count, fd);
        ::close(fd);
    }
    const char* head = "rendu: crashed (";
    (void)!::write(STDERR_FILENO, head, std::strlen(head));
    const char* name = signal_name(sig);
    (void)!::write(STDERR_FILENO, name, std::strlen(name));
    const char* mid = "); stack trace in ";
    (void)!::write(STDERR_FILENO, mid, std::strlen(mid));
    (void)!::write(STDERR_FILENO, g_crash_path, std::strlen(g_crash_path));
    (void)!::write(STDERR_FILENO, "\n", 1);
    ::_exit(128 + sig);
}

}  // namespace

void install_crash_handlers() {
    const std::string path = log_path();
    std::snprintf(g_crash_path, sizeof g_crash_path, "%s", path.c_str());
    void* warm_up[1];
    backtrace(warm_up, 1);  // loads libgcc now: the first call may allocate, which a signal handler must not
    for (std::size_t i = 0; i < std::size(kFatalSignals); ++i) {
        std::snprintf(g_signal_name[i], sizeof g_signal_name[i], "%s", strsignal(kFatalSignals[i]));
        std::signal(kFatalSignals[i], on_fatal_signal);
    }
}

std::string write_stack_log(const void* const* frames, int count, const std::string& what) {
    const std::string path = log_path();
    std::FILE* file = std::fopen(path.c_str(), "w");
    if (!file) return "";
    std::fprintf(file, "internal error: %s\n", what.c_str());
    std::fflush(file);
    backtrace_symbols_fd(const_cast<void* const*>(frames), count, fileno(file));
    std::fclose(file);
    return path;
}

}  // namespace app
