#include "commands.hpp"

namespace scout::cli {
void addPathCommand(CLI::App& app, int& exit_code) { (void)app; (void)exit_code; }
}  // namespace scout::cli
