#ifndef TOPOGRID_TESTS_HOST_CLI_RUN_H
#define TOPOGRID_TESTS_HOST_CLI_RUN_H
// Runs the built `topogrid` with an exact argument vector (no shell: names with any bytes, empty
// arguments), its stdout and stderr captured. A run that hangs is ended by SIGALRM after
// `seconds`, so a test that would wait forever fails instead.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "host_fixture.h"

namespace host_test {

struct cli_result {
  int exit_code = -1;  // -1: ended by a signal
  int signal = 0;
  std::string out, err;
  // Lines on stderr.
  long err_lines() const { return static_cast<long>(std::count(err.begin(), err.end(), '\n')); }
};

inline cli_result run_cli(const std::vector<std::string>& args, unsigned seconds = 60,
                          const std::string& shell_prefix = "") {
  scratch_dir logs;
  const std::string out = logs.file("out"), err = logs.file("err");
  std::vector<std::string> argv;
  if (!shell_prefix.empty()) {
    // For a resource limit: sh -c 'PREFIX; exec "$0" "$@"' BINARY ARGS...
    argv = {"/bin/sh", "-c", shell_prefix + "; exec \"$0\" \"$@\"", TOPOGRID_BINARY};
  } else {
    argv = {TOPOGRID_BINARY};
  }
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = fork();
  if (pid == 0) {
    if (!freopen(out.c_str(), "wb", stdout) || !freopen(err.c_str(), "wb", stderr)) _exit(125);
    std::vector<char*> v;
    for (std::string& a : argv) v.push_back(&a[0]);
    v.push_back(nullptr);
    alarm(seconds);
    execv(v[0], v.data());
    _exit(127);
  }
  cli_result r;
  int status = 0;
  if (pid > 0 && waitpid(pid, &status, 0) == pid) {
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  }
  r.out = read_all(out);
  r.err = read_all(err);
  return r;
}

}  // namespace host_test

#endif
