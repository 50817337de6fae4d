#include "sweep/local_runner.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

namespace has::sweep {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// fork + exec of one job: cwd = dir, stdin /dev/null, stdout and stderr to its log.
// Only async-signal-safe calls between fork and exec (everything is prepared before).
pid_t start_job(const Job& job, const std::string& dir, const std::string& executable) {
  const fs::path result = fs::path(dir) / fs::path(job.done_file).parent_path();
  std::error_code ignored;
  fs::create_directories(result, ignored);
  const std::string log = (fs::path(dir) / job.log).string();
  std::vector<std::string> words{executable};
  words.insert(words.end(), job.args.begin(), job.args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;  // the parent, or -1
  const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  const int in = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (out < 0 || in < 0 || chdir(dir.c_str()) != 0 || dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(out, 2) < 0)
    _exit(126);
  execv(executable.c_str(), argv.data());
  const char* why = strerror(errno);
  (void)!write(2, "hybrid-studio sweep: cannot start the job: ", 43);
  (void)!write(2, why, strlen(why));
  (void)!write(2, "\n", 1);
  _exit(127);
}

void append_status(const std::string& log, int status) {
  FILE* f = std::fopen(log.c_str(), "a");
  if (!f) return;
  if (WIFSIGNALED(status)) std::fprintf(f, "sweep: the job was killed by signal %d (%s)\n", WTERMSIG(status), strsignal(WTERMSIG(status)));
  else std::fprintf(f, "sweep: the job exited with status %d\n", WEXITSTATUS(status));
  std::fclose(f);
}

}  // namespace

RunReport run_jobs_locally(const std::vector<Job>& jobs, const std::string& dir, const std::string& executable,
                           int workers, std::ostream& progress) {
  RunReport report;
  const Clock::time_point begin = Clock::now();
  Clock::time_point next_line = begin + std::chrono::seconds(1);
  std::map<pid_t, const Job*> running;
  std::size_t next = 0, todo = 0;
  for (const Job& j : jobs) todo += job_complete(j, dir) ? 0 : 1;
  report.skipped = jobs.size() - todo;
  auto line = [&] {
    progress << "sweep: " << report.succeeded + report.failed << "/" << todo << " run (" << report.failed
             << " failed, " << report.skipped << " already complete)" << std::endl;
  };
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < workers) {
      const Job& j = jobs[next++];
      if (job_complete(j, dir)) continue;
      const pid_t pid = start_job(j, dir, executable);
      if (pid < 0) {  // no process: recorded as that job's failure, the others go on
        ++report.failed;
        FILE* f = std::fopen((fs::path(dir) / j.log).c_str(), "w");
        if (f) std::fprintf(f, "sweep: cannot start the job: fork: %s\n", strerror(errno)), std::fclose(f);
        continue;
      }
      running[pid] = &j;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && job_complete(*it->second, dir);
    if (ok) ++report.succeeded;
    else ++report.failed, append_status((fs::path(dir) / it->second->log).string(), status);
    running.erase(it);
    if (Clock::now() >= next_line) {
      line();
      next_line = Clock::now() + std::chrono::seconds(1);
    }
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
  line();
  return report;
}

}  // namespace has::sweep
