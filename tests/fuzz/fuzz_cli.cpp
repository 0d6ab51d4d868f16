// fuzz_cli.cpp — mutation fuzzing of the whole command line (docs/testing.md, "Fuzzing").
// Mutates the shipped scenes (tests/fuzz/mutate.h, fixed seed) and runs each mutant through
// `texfilter render` (every 8th through `compare`) at a small size, in a forked child of this
// process that calls the same runCommandLine as texfilter's main (built into this executable
// from host/commands/main.cpp), so no run pays for loading the libraries again.
// A mutant fails the test when its child exits with anything but 0, 1 or 2, dies of a signal,
// runs past the timeout, prints sanitizer or validation-layer output, or leaves a partial output
// behind on failure (or none on success).
//
//   texfilter_fuzz_cli SOURCE_DIR WORK_DIR [--seed N] [--count N] [--jobs N] [--timeout S]
// TEXFILTER_FUZZ_SEED and TEXFILTER_FUZZ_COUNT override the seed and count (for long runs).
// Exit 0: all passed; 1: a mutant failed (its scene is kept in WORK_DIR/failures); 77: no device.
#include "commands/cli.h"
#include "mutate.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  std::string sourceDir, workDir;
  uint64_t seed = 20261222;
  int count = 300;
  int jobs = 2;
  double timeout = 30.0;
};

struct Mutant {
  int index = 0;
  fs::path dir;
  std::vector<std::string> args; // argv[1..] of the command
  bool compare = false;
  pid_t pid = -1;
  Clock::time_point start;
};

const char* const kFilters[] = {"hw-trilinear", "hw-aniso16", "trilinear", "ewa", "ripmap", "bilinear", "supersample"};

std::string readText(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The child: output into log, then the command line as texfilter's main runs it.
[[noreturn]] void runChild(const Mutant& m) {
  std::string log = (m.dir / "log").string();
  std::FILE* f = std::freopen(log.c_str(), "w", stdout);
  if (!f || dup2(fileno(stdout), STDERR_FILENO) < 0) _exit(120);
  std::vector<std::string> args = m.args;
  args.insert(args.begin(), "texfilter");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int code = runCommandLine(int(args.size()), argv.data());
  std::fflush(nullptr);
  _exit(code);
}

pid_t start(Mutant& m) {
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid == 0) runChild(m);
  m.pid = pid;
  m.start = Clock::now();
  return pid;
}

// What is wrong with a finished mutant's run, or "".
std::string judge(const Mutant& m, int status) {
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  int code = WEXITSTATUS(status);
  if (code != 0 && code != 1 && code != 2) return "exit code " + std::to_string(code);
  std::string log = readText(m.dir / "log");
  for (const char* bad : {"AddressSanitizer", "LeakSanitizer", "runtime error:", "validation message", "Validation Error"})
    if (log.find(bad) != std::string::npos) return std::string("printed '") + bad + "'";
  if (code != 0 && log.find("texfilter: ") == std::string::npos) return "failed without a message";
  // Outputs: whole on success, nothing at all (no temporary, no staging, no DIR) on failure.
  const fs::path out = m.dir / (m.compare ? "cmp" : "out.png");
  if (code == 0 && !fs::exists(out)) return "exit 0 without its output";
  for (const auto& entry : fs::directory_iterator(m.dir)) {
    std::string name = entry.path().filename().string();
    if (name == "scene.toml" || name == "log" || (code == 0 && entry.path() == out)) continue;
    return "left " + name + " behind (exit " + std::to_string(code) + ")";
  }
  return "";
}

bool parseOptions(Options& o, int argc, char** argv) {
  if (argc < 3) return false;
  o.sourceDir = argv[1];
  o.workDir = argv[2];
  for (int i = 3; i + 1 < argc; i += 2) {
    std::string key = argv[i], value = argv[i + 1];
    if (key == "--seed") o.seed = std::stoull(value);
    else if (key == "--count") o.count = std::stoi(value);
    else if (key == "--jobs") o.jobs = std::max(1, std::stoi(value));
    else if (key == "--timeout") o.timeout = std::stod(value);
    else return false;
  }
  if (const char* s = std::getenv("TEXFILTER_FUZZ_SEED")) o.seed = std::stoull(s);
  if (const char* s = std::getenv("TEXFILTER_FUZZ_COUNT")) o.count = std::stoi(s);
  return true;
}

// Runs `texfilter info` once in a child: 77 when there is no device (then the test is skipped).
int probeDevice(const Options& o) {
  Mutant probe;
  probe.dir = fs::path(o.workDir) / "probe";
  fs::create_directories(probe.dir);
  probe.args = {"info"};
  start(probe);
  int status = 0;
  waitpid(probe.pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

Mutant makeMutant(const Options& o, int index, const std::vector<std::string>& texts, fuzz::Random& random) {
  Mutant m;
  m.index = index;
  m.dir = fs::path(o.workDir) / ("m" + std::to_string(index));
  fs::create_directories(m.dir);
  std::ofstream(m.dir / "scene.toml", std::ios::binary) << fuzz::mutate(texts[random.next(texts.size())], random);
  const std::string scene = (m.dir / "scene.toml").string();
  m.compare = index % 8 == 7;
  if (m.compare)
    m.args = {"compare", "--scene", scene, "--width", "32", "--height", "18", "--spp", "2", "--filters",
              "hw-trilinear,ewa", "--quiet", "--out", (m.dir / "cmp").string()};
  else
    m.args = {"render", "--scene", scene, "--filter", kFilters[random.next(std::size(kFilters))], "--width", "40",
              "--height", "24", "--out", (m.dir / "out.png").string()};
  return m;
}

} // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parseOptions(o, argc, argv)) {
    std::fprintf(stderr, "usage: texfilter_fuzz_cli SOURCE_DIR WORK_DIR [--seed N] [--count N] [--jobs N] [--timeout S]\n");
    return 2;
  }
  std::error_code ec;
  fs::remove_all(o.workDir, ec);
  fs::create_directories(fs::path(o.workDir) / "failures");
  int probe = probeDevice(o);
  if (probe != 0) {
    std::printf("SKIP: texfilter info exited %d: no usable Vulkan device\n", probe);
    return 77;
  }
  std::vector<std::string> texts = fuzz::shippedSceneTexts(o.sourceDir);
  std::printf("fuzz: %d mutants of %zu shipped scenes, seed %llu, %d jobs, timeout %.0f s\n", o.count, texts.size(),
              (unsigned long long)o.seed, o.jobs, o.timeout);
  fuzz::Random random(o.seed);
  std::map<pid_t, Mutant> running;
  std::map<int, int> exits; // exit code -> count
  int next = 0, failed = 0;
  const Clock::time_point begin = Clock::now();
  while (next < o.count || !running.empty()) {
    while (next < o.count && int(running.size()) < o.jobs) {
      Mutant m = makeMutant(o, next++, texts, random);
      pid_t pid = start(m);
      running[pid] = m;
    }
    int status = 0;
    pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      for (auto& [p, m] : running)
        if (std::chrono::duration<double>(Clock::now() - m.start).count() > o.timeout) kill(p, SIGKILL);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    Mutant m = running[pid];
    running.erase(pid);
    std::string problem = judge(m, status);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) problem = "timed out after " + std::to_string(int(o.timeout)) + " s";
    if (WIFEXITED(status)) exits[WEXITSTATUS(status)]++;
    if (!problem.empty()) {
      failed++;
      const fs::path kept = fs::path(o.workDir) / "failures" / ("mutant-" + std::to_string(m.index) + ".toml");
      fs::copy_file(m.dir / "scene.toml", kept, fs::copy_options::overwrite_existing, ec);
      std::printf("FAIL mutant %d (%s): %s\n  scene kept: %s\n  log:\n%s\n", m.index, m.args[0].c_str(),
                  problem.c_str(), kept.c_str(), readText(m.dir / "log").c_str());
    } else {
      fs::remove_all(m.dir, ec);
    }
  }
  std::printf("fuzz: %d mutants in %.1f s: exit 0 x%d, 1 x%d, 2 x%d; %d failed\n", o.count,
              std::chrono::duration<double>(Clock::now() - begin).count(), exits[0], exits[1], exits[2], failed);
  return failed == 0 ? 0 : 1;
}
