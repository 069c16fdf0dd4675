// `scout view DIR_OR_FILE`: serves a replay.html on localhost and prints its
// address. The server is Python's http.server (/usr/bin/python3 is already one
// of scout's dependencies, for the Python package): a replay is static files,
// and a C++ HTTP server would be one more thing to write and keep safe.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "scout/core/error.hpp"
#include "scout/viewer/replay_document.hpp"

namespace scout::cli {
namespace {

struct ViewOptions {
  std::string target;
  int port = 8000;
  std::string bind = "127.0.0.1";
  std::string python = "python3";
};

void view(const ViewOptions& o) {
  namespace fs = std::filesystem;
  fs::path file = o.target;
  std::error_code ec;
  if (fs::is_directory(file, ec)) file /= "replay.html";
  if (!fs::is_regular_file(file, ec)) {
    throw Error(file.string() +
                ": no such file (expected a replay.html, or a folder holding one: " +
                "scout run --out DIR writes DIR/replay.html)");
  }
  if (o.port < 1 || o.port > 65535) {
    throw ParameterError("--port", std::to_string(o.port), "1 .. 65535");
  }
  // A clear error now for a file that is not a replay, rather than a blank page later.
  (void)viewer::readReplayData(file);
  const fs::path dir = fs::absolute(file).parent_path();
  std::cout << "serving " << file.string() << " at http://" << o.bind << ':' << o.port << '/'
            << file.filename().string() << "  (Ctrl-C to stop)" << std::endl;
  const std::string port = std::to_string(o.port);
  std::vector<std::string> args{o.python, "-m",   "http.server", port,
                                "--bind", o.bind, "--directory", dir.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execvp(argv[0], argv.data());
  throw Error("cannot start " + o.python + " -m http.server: " + std::strerror(errno) +
              " (scripts/install-deps.sh installs python3)");
}

}  // namespace

void addViewCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Serve a replay.html on localhost (for replays too large to open from disk)");
  cmd->add_option("target", o->target, "A replay.html, or a folder holding one")->required();
  cmd->add_option("--port", o->port, "Port")->capture_default_str();
  cmd->add_option("--bind", o->bind, "Address to listen on")->capture_default_str();
  cmd->add_option("--python", o->python, "The Python that runs http.server")->capture_default_str();
  cmd->callback([o, &exit_code] {
    view(*o);
    exit_code = 0;
  });
}

}  // namespace scout::cli
