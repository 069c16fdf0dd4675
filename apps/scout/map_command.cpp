#include "commands.hpp"

namespace scout::cli {
void addMapCommand(CLI::App& app, int& exit_code) { (void)app; (void)exit_code; }
}  // namespace scout::cli
