#include "sim/experiment/study_processes.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>

#include "sim/experiment/controller_catalogue.h"
#include "sim/experiment/first_line.h"
#include "sim/experiment/study.h"
#include "sim/experiment/trial.h"
#include "sim/experiment/trial_record_json.h"

namespace corridor::sim::experiment {

namespace {

// False when the other end has gone (the worker or the study ended).
bool writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Takes the first `count` lines off the front of `buffer`, if it holds that many.
bool takeLines(std::string& buffer, int count, std::vector<std::string>& lines) {
  std::size_t end = 0;
  for (int i = 0; i < count; ++i) {
    end = buffer.find('\n', end);
    if (end == std::string::npos) return false;
    ++end;
  }
  lines.clear();
  std::size_t start = 0;
  for (int i = 0; i < count; ++i) {
    const std::size_t stop = buffer.find('\n', start);
    lines.push_back(buffer.substr(start, stop - start));
    start = stop + 1;
  }
  buffer.erase(0, end);
  return true;
}

// The next trial number from fd; std::nullopt at the end of the input.
std::optional<std::size_t> readTrialNumber(int fd, std::string& buffer) {
  char chunk[256];
  for (std::size_t end = buffer.find('\n');; end = buffer.find('\n')) {
    if (end != std::string::npos) {
      const std::size_t number = std::stoul(buffer.substr(0, end));
      buffer.erase(0, end + 1);
      return number;
    }
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::nullopt;
    buffer.append(chunk, static_cast<std::size_t>(n));
  }
}

// One trial's answer: "R j seconds\nJSON\n", or "E j\nmessage\n" when it threw.
std::string trialAnswer(const spec::StudySpec& study, const std::vector<StudyJob>& jobs,
                        std::size_t j, const StudyRunOptions& options) {
  try {
    const auto start = std::chrono::steady_clock::now();
    const std::string json = toJsonLine(runStudyJob(study, jobs.at(j), options));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char header[64];
    std::snprintf(header, sizeof header, "R %zu %.17g\n", j, seconds);
    return header + json + "\n";
  } catch (const std::exception& e) {
    return "E " + std::to_string(j) + "\n" + firstLine(e.what()) + "\n";
  }
}

// A worker's life: a trial number in, its answer out, until the study closes the pipe.
int serveTrials(int job_fd, int answer_fd, const spec::StudySpec& study,
                const std::vector<StudyJob>& jobs, const StudyRunOptions& options) {
  try {
    if (options.fork_hooks.after_in_child) options.fork_hooks.after_in_child();
    std::string buffer;
    while (const auto j = readTrialNumber(job_fd, buffer)) {
      if (!writeAll(answer_fd, trialAnswer(study, jobs, *j, options))) break;
    }
    if (options.fork_hooks.child_exiting) options.fork_hooks.child_exiting();
    return 0;
  } catch (...) {
    return 70;
  }
}

struct Worker {
  pid_t pid = -1;
  int job_fd = -1;     // this process writes trial numbers here
  int answer_fd = -1;  // and reads the answers here
  std::string buffer;
  std::optional<std::size_t> job;  // the trial it is running
};

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Starts a worker; the child closes what this process holds of the workers before it.
Worker startWorker(const std::vector<Worker>& started, const spec::StudySpec& study,
                   const std::vector<StudyJob>& jobs, const StudyRunOptions& options) {
  // Close-on-exec: a program a controller starts must not hold a worker's pipe open.
  int to_child[2], from_child[2];
  if (::pipe2(to_child, O_CLOEXEC) != 0) {
    throw std::system_error(errno, std::generic_category(), "pipe");
  }
  if (::pipe2(from_child, O_CLOEXEC) != 0) {
    ::close(to_child[0]);
    ::close(to_child[1]);
    throw std::system_error(errno, std::generic_category(), "pipe");
  }
  std::fflush(nullptr);  // nothing buffered is written twice
  if (options.fork_hooks.before) options.fork_hooks.before();
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const Worker& w : started) {
      if (w.job_fd >= 0) ::close(w.job_fd);
      if (w.answer_fd >= 0) ::close(w.answer_fd);
    }
    ::close(to_child[1]);
    ::close(from_child[0]);
    const int status = serveTrials(to_child[0], from_child[1], study, jobs, options);
    // Not exit(): the parent's buffers, atexit handlers and destructors are the parent's.
    ::_exit(status);
  }
  const int fork_errno = errno;
  if (options.fork_hooks.after_in_parent) options.fork_hooks.after_in_parent();
  ::close(to_child[0]);
  ::close(from_child[1]);
  Worker w;
  w.pid = pid;
  w.job_fd = to_child[1];
  w.answer_fd = from_child[0];
  if (pid < 0) {
    closeFd(w.job_fd);
    closeFd(w.answer_fd);
    throw std::system_error(fork_errno, std::generic_category(), "fork");
  }
  return w;
}

std::string describeExit(int status) {
  if (WIFSIGNALED(status)) return std::string("killed by ") + strsignal(WTERMSIG(status));
  return "exit status " + std::to_string(WEXITSTATUS(status));
}

// Hands out trials and gathers answers until every worker has ended.
class Dispatcher {
 public:
  Dispatcher(const spec::StudySpec& study, const std::vector<StudyJob>& jobs,
             const StudyRunOptions& options, std::vector<TrialRecord>& records,
             std::vector<char>& ran)
      : study_(study), jobs_(jobs), options_(options), records_(records), ran_(ran) {}

  void run(std::vector<Worker>& workers) {
    for (Worker& w : workers) assign(w);
    for (;;) {
      std::vector<pollfd> fds;
      std::vector<Worker*> owners;
      for (Worker& w : workers) {
        if (w.answer_fd < 0) continue;
        fds.push_back({w.answer_fd, POLLIN, 0});
        owners.push_back(&w);
      }
      if (fds.empty()) break;
      if (::poll(fds.data(), fds.size(), -1) < 0) {
        if (errno == EINTR) continue;  // a signal: the stop flag is read at the next hand-out
        throw std::system_error(errno, std::generic_category(), "poll");
      }
      for (std::size_t i = 0; i < fds.size(); ++i) {
        if (fds[i].revents != 0) readFrom(*owners[i]);
      }
    }
    for (Worker& w : workers) reap(w);
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  bool stopped() const {
    return failure_ != nullptr || (options_.stop != nullptr && options_.stop->load());
  }

  void assign(Worker& w) {
    w.job.reset();
    if (stopped() || next_ >= jobs_.size()) return closeFd(w.job_fd);
    w.job = next_++;
    if (!writeAll(w.job_fd, std::to_string(*w.job) + "\n")) closeFd(w.job_fd);
  }

  void readFrom(Worker& w) {
    char chunk[65536];
    const ssize_t n = ::read(w.answer_fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) return;
    if (n <= 0) {
      closeFd(w.answer_fd);
      closeFd(w.job_fd);
      // A worker gone in the middle of a trial stops the study now, not after the others.
      if (w.job) reap(w);
      return;
    }
    w.buffer.append(chunk, static_cast<std::size_t>(n));
    std::vector<std::string> lines;
    while (takeLines(w.buffer, 2, lines)) {
      take(lines);
      assign(w);
    }
  }

  // One answer: the record and its progress call, or the trial's error.
  void take(const std::vector<std::string>& lines) {
    try {
      std::size_t j = 0;
      double seconds = 0.0;
      if (lines[0][0] == 'E') throw std::runtime_error(lines[1]);
      if (std::sscanf(lines[0].c_str(), "R %zu %lf", &j, &seconds) != 2 || j >= jobs_.size()) {
        throw std::runtime_error("a worker process answered '" + lines[0] + "'");
      }
      records_[j] = trialRecordFromJson(lines[1]);
      ran_[j] = 1;
      if (options_.progress) options_.progress(records_[j], seconds);
    } catch (...) {
      if (!failure_) failure_ = std::current_exception();
    }
  }

  void reap(Worker& w) {
    if (w.pid < 0) return;
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    w.pid = -1;
    if (w.job && !failure_) {
      const StudyJob& job = jobs_[*w.job];
      failure_ = std::make_exception_ptr(std::runtime_error(
          "the worker process running trial " + std::to_string(job.index) + " of " +
          job.condition->name + " ended (" + describeExit(status) + ")"));
    }
  }

  const spec::StudySpec& study_;
  const std::vector<StudyJob>& jobs_;
  const StudyRunOptions& options_;
  std::vector<TrialRecord>& records_;
  std::vector<char>& ran_;
  std::size_t next_ = 0;
  std::exception_ptr failure_;
};

}  // namespace

void runJobsInProcesses(const spec::StudySpec& study, const std::vector<StudyJob>& jobs,
                        const StudyRunOptions& options, std::vector<TrialRecord>& records,
                        std::vector<char>& ran) {
  if (jobs.empty()) return;
  // A worker that died must not take this process with it when its pipe is written.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  std::vector<Worker> workers;
  const std::size_t count =
      std::min<std::size_t>(jobs.size(), static_cast<std::size_t>(std::max(1, options.threads)));
  std::exception_ptr failure;
  try {
    for (std::size_t k = 0; k < count; ++k) {
      workers.push_back(startWorker(workers, study, jobs, options));
    }
  } catch (const std::system_error&) {
    if (workers.empty()) failure = std::current_exception();  // else: fewer workers than asked
  }
  if (!failure) {
    try {
      Dispatcher(study, jobs, options, records, ran).run(workers);
    } catch (...) {
      failure = std::current_exception();
    }
  }
  // After a failure of this process's own (poll, a worker that could not be started), no worker
  // is left running or unreaped.
  for (Worker& w : workers) {
    closeFd(w.job_fd);
    closeFd(w.answer_fd);
    if (w.pid > 0) {
      ::kill(w.pid, SIGTERM);
      while (::waitpid(w.pid, nullptr, 0) < 0 && errno == EINTR) {
      }
    }
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace corridor::sim::experiment
