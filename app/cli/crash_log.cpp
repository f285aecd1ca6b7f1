#include "app/cli/crash_log.h"

#include <dlfcn.h>
#include <execinfo.h>
#include <fcntl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iterator>

namespace app {
namespace {

// Everything the handler needs is found at install time and kept here: the handler itself only calls functions that
// are async-signal-safe (open, write, close, dup2, execve, waitpid, _exit, the raw fork system call), plus backtrace
// and backtrace_symbols_fd, which glibc documents as not allocating once libgcc is loaded (install_crash_handlers).
char g_crash_path[512];
constexpr int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
char g_signal_name[std::size(kFatalSignals)][64];  // strsignal is not async-signal-safe: looked up beforehand
char g_executable[512];                              // this program's file, for addr2line
const char* g_addr2line = nullptr;                   // binutils' addr2line, when installed
std::uintptr_t g_load_base = 0;                      // where the executable is mapped (it is position-independent)
// The handler's own stack: a stack overflow leaves none to run it on. The main thread's, where a deep recursion
// would happen (the loaders, the scene reader); worker threads run the pipeline's bounded loops.
alignas(16) char g_signal_stack[64 * 1024];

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

void write_text(int fd, const char* text) { (void)!::write(fd, text, std::strlen(text)); }

// "0x" and the hex digits of v into out (at least 19 bytes), without printf.
void format_hex(std::uintptr_t v, char* out) {
    char digits[16];
    int n = 0;
    do {
        digits[n++] = "0123456789abcdef"[v & 0xf];
        v >>= 4;
    } while (v != 0);
    *out++ = '0';
    *out++ = 'x';
    while (n > 0) *out++ = digits[--n];
    *out = '\0';
}

// addr2line, in a child process, writes each frame's function, file and line into the log. A return address points
// after its call, so one byte is taken off to name the call's own line.
void symbolize(void* const* frames, int count, int fd) {
    if (g_addr2line == nullptr || g_executable[0] == '\0') return;
    static char hex[64][20];
    static char* argv[64 + 8];
    int argc = 0;
    argv[argc++] = const_cast<char*>("addr2line");
    argv[argc++] = const_cast<char*>("--functions");
    argv[argc++] = const_cast<char*>("--demangle");
    argv[argc++] = const_cast<char*>("--inlines");
    argv[argc++] = const_cast<char*>("--pretty-print");
    argv[argc++] = const_cast<char*>("-e");
    argv[argc++] = g_executable;
    for (int i = 0; i < count && i < 64; ++i) {
        format_hex(reinterpret_cast<std::uintptr_t>(frames[i]) - g_load_base - 1, hex[i]);
        argv[argc++] = hex[i];
    }
    argv[argc] = nullptr;
    write_text(fd, "\nfunctions, files and lines (addr2line; frames outside rendu have no file or line):\n");
    const long child = ::syscall(SYS_fork);  // the system call: glibc's fork() runs atfork handlers
    if (child == 0) {
        ::dup2(fd, STDOUT_FILENO);
        ::dup2(fd, STDERR_FILENO);
        char* const env[] = {nullptr};
        ::execve(g_addr2line, argv, env);
        ::_exit(127);
    }
    if (child > 0) {
        int status = 0;
        ::waitpid(static_cast<pid_t>(child), &status, 0);
    }
}

void on_fatal_signal(int sig) {
    void* frames[64];
    const int count = backtrace(frames, 64);
    const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
        write_text(fd, "fatal signal: ");
        write_text(fd, signal_name(sig));
        write_text(fd, "\n");
        backtrace_symbols_fd(frames, count, fd);
        symbolize(frames, count, fd);
        ::close(fd);
    }
    write_text(STDERR_FILENO, "rendu: crashed (");
    write_text(STDERR_FILENO, signal_name(sig));
    write_text(STDERR_FILENO, "); stack trace in ");
    write_text(STDERR_FILENO, g_crash_path);
    write_text(STDERR_FILENO, "\n");
    ::_exit(128 + sig);
}

const char* find_addr2line() {
    for (const char* path : {"/usr/bin/addr2line", "/bin/addr2line", "/usr/local/bin/addr2line"})
        if (::access(path, X_OK) == 0) return path;
    return nullptr;
}

volatile bool g_stop_recursing = false;  // never set: the recursion below must not be provably infinite

[[gnu::noinline]] int overflow_stack(int depth) {
    volatile char frame[1024];
    frame[0] = static_cast<char>(depth);
    if (g_stop_recursing) return frame[0];
    return overflow_stack(depth + 1) + frame[0];
}

}  // namespace

void crash_on_purpose(const std::string& kind) {
    if (kind == "stack-overflow") std::exit(overflow_stack(0));
    if (kind == "segv") std::raise(SIGSEGV);
    if (kind == "abort") std::abort();
}

void install_crash_handlers() {
    const std::string path = log_path();
    std::snprintf(g_crash_path, sizeof g_crash_path, "%s", path.c_str());
    void* warm_up[1];
    backtrace(warm_up, 1);  // loads libgcc now: the first call may allocate, which a signal handler must not
    const ssize_t n = ::readlink("/proc/self/exe", g_executable, sizeof g_executable - 1);
    g_executable[n > 0 ? n : 0] = '\0';
    Dl_info self{};
    if (::dladdr(reinterpret_cast<void*>(&install_crash_handlers), &self) != 0)
        g_load_base = reinterpret_cast<std::uintptr_t>(self.dli_fbase);
    g_addr2line = find_addr2line();

    stack_t alternate{};
    alternate.ss_sp = g_signal_stack;
    alternate.ss_size = sizeof g_signal_stack;
    ::sigaltstack(&alternate, nullptr);
    struct sigaction action{};
    action.sa_handler = on_fatal_signal;
    action.sa_flags = SA_ONSTACK | SA_RESETHAND;  // a second fault inside the handler ends the process at once
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < std::size(kFatalSignals); ++i) {
        std::snprintf(g_signal_name[i], sizeof g_signal_name[i], "%s", strsignal(kFatalSignals[i]));
        ::sigaction(kFatalSignals[i], &action, nullptr);
    }
}

std::string write_stack_log(const void* const* frames, int count, const std::string& what) {
    const std::string path = log_path();
    std::FILE* file = std::fopen(path.c_str(), "w");
    if (!file) return "";
    std::fprintf(file, "internal error: %s\n", what.c_str());
    std::fflush(file);
    backtrace_symbols_fd(const_cast<void* const*>(frames), count, fileno(file));
    symbolize(const_cast<void* const*>(frames), count, fileno(file));
    std::fclose(file);
    return path;
}

}  // namespace app
