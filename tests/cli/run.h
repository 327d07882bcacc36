// Runs the shadelab executable and captures what it prints.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace shadelab {

struct CommandResult {
    int exit_code = -1;
    std::string out, err;
};

// A fresh directory, removed with everything in it at the end of the test.
class TempDir {
public:
    TempDir() {
        std::string pattern = (std::filesystem::temp_directory_path() / "shadelab-test-XXXXXX").string();
        root_ = mkdtemp(pattern.data());
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(root_, ec);
    }
    std::string path(const std::string& name) const { return (root_ / name).string(); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(root_ / name, std::ios::binary) << text;
        return path(name);
    }

private:
    std::filesystem::path root_;
};

inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs shadelab with `args` (no shell), standard input read from the file
// `stdin_path` (a device or a FIFO too).
inline CommandResult run_shadelab_with_stdin_file(const std::vector<std::string>& args, const std::string& stdin_path) {
    TempDir dir;
    const std::string out = dir.path("stdout"), err = dir.path("stderr");
    const pid_t pid = fork();
    if (pid == 0) {
        std::vector<char*> argv;
        std::string exe = SHADELAB_EXE;
        argv.push_back(exe.data());
        std::vector<std::string> copy = args;
        for (std::string& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        if (!freopen(stdin_path.c_str(), "rb", stdin) || !freopen(out.c_str(), "wb", stdout) ||
            !freopen(err.c_str(), "wb", stderr))
            _exit(127);
        execv(exe.c_str(), argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = read_file(out);
    r.err = read_file(err);
    return r;
}

// Runs shadelab with `args` (no shell), standard input from `input` text.
inline CommandResult run_shadelab(const std::vector<std::string>& args, const std::string& input = "") {
    TempDir dir;
    return run_shadelab_with_stdin_file(args, dir.write("stdin", input));
}

}  // namespace shadelab
