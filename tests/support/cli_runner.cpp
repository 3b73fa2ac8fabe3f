#include "cli_runner.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace mcid::test {

namespace {
std::string tempDir() {
  static const std::string dir = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("mcid_test_" + std::to_string(static_cast<long>(::getpid())));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

CliResult runMcid(const std::string& args) {
  static int counter = 0;
  const std::string base = tempDir() + "/cli" + std::to_string(counter++);
  const std::string cmd =
      std::string(MCID_EXE) + " " + args + " >" + base + ".out 2>" + base + ".err";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  return r;
}

std::string writeTempFile(const std::string& name, const std::string& content) {
  const std::string path = tempDir() + "/" + name;
  std::ofstream(path) << content;
  return path;
}

std::string sourceRoot() { return MCID_SOURCE_ROOT; }

}  // namespace mcid::test
