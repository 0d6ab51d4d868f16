// plots.cpp — find python3 and tools/plot.py, run it, and tell a missing matplotlib from a failure.
#include "commands/plots.h"

#include "commands/cli.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

extern char** environ;

namespace {

constexpr int kExitNoMatplotlib = 3; // tools/plot.py's exit code when `import matplotlib` fails
constexpr size_t kMaxOutput = 4000;  // characters of the script's output kept for the message

// Runs argv[0] (searched on PATH) with stdout and stderr into one pipe; returns the exit status
// (-1 when it could not start: errno in spawnError) and the output.
int runCapturing(const std::vector<std::string>& args, std::string& output, int& spawnError) {
  int pipeFds[2];
  if (pipe(pipeFds) != 0) {
    spawnError = errno;
    return -1;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  spawnError = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipeFds[1]);
  if (spawnError == 0) {
    char buffer[1024];
    ssize_t n;
    while ((n = read(pipeFds[0], buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR))
      if (n > 0) output.append(buffer, size_t(n));
  }
  close(pipeFds[0]);
  if (spawnError != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  if (text.size() > kMaxOutput) text = "..." + text.substr(text.size() - kMaxOutput);
  return text;
}

} // namespace

std::string plotPython() {
  if (const char* python = std::getenv("TEXFILTER_PYTHON"); python && *python) return python;
  if (access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

std::string plotScript() {
  if (const char* script = std::getenv("TEXFILTER_PLOT_SCRIPT"); script && *script) return script;
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    std::filesystem::path installed = exe.parent_path().parent_path() / "share/texfilter/plot.py";
    if (std::filesystem::is_regular_file(installed, ec)) return installed.string();
  }
  return TEXFILTER_PLOT_SCRIPT_SOURCE;
}

PlotResult runPlotScript(const std::string& kind, const std::vector<std::string>& args) {
  PlotResult result;
  std::string python = plotPython(), script = plotScript();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec)) {
    result.message = "the plotting script " + script + " is missing (a broken install; TEXFILTER_PLOT_SCRIPT names another)";
    return result;
  }
  std::vector<std::string> command = {python, script, kind};
  command.insert(command.end(), args.begin(), args.end());
  std::string output;
  int spawnError = 0;
  int code = runCapturing(command, output, spawnError);
  if (code == -1) {
    result.status = spawnError == ENOENT ? PlotStatus::Unavailable : PlotStatus::Failed;
    result.message = python + " cannot be run (" + std::strerror(spawnError) + ")" +
                     (spawnError == ENOENT ? ": install the Debian package python3 and python3-matplotlib" : "");
  } else if (code == kExitNoMatplotlib) {
    result.status = PlotStatus::Unavailable;
    result.message = trimmed(output);
  } else if (code != 0) {
    result.message = script + " " + kind + " failed (exit " + std::to_string(code) + "): " + trimmed(output);
  } else {
    result.status = PlotStatus::Ok;
  }
  return result;
}

bool writeReportAndPlots(const std::string& folder, const std::string& kind, const std::string& target,
                         const std::vector<std::string>& files, nlohmann::json& report, std::string& error) {
  std::string path = folder + "/report.json";
  if (!writeJsonFile(path, report, error)) return false;
  PlotResult plots = runPlotScript(kind, {path, target});
  if (plots.status == PlotStatus::Failed) {
    error = plots.message;
    return false;
  }
  std::string names;
  for (const std::string& f : files) names += (names.empty() ? "" : ", ") + f;
  if (plots.status == PlotStatus::Unavailable) printError("warning: " + kind + ": no plots (" + names + "): " + plots.message);
  bool drawn = plots.status == PlotStatus::Ok;
  report["plots"] = {{"status", drawn ? "drawn" : "skipped"},
                     {"files", drawn ? nlohmann::json(files) : nlohmann::json::array()},
                     {"message", plots.message}};
  return writeJsonFile(path, report, error);
}
