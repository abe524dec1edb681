// The whole `rasterkit` process behind main(): parse argv, run the command, return the exit
// status (tools/main.cpp). Declared apart from tools/command_line.h so that main.cpp does not
// compile the command-line parser's library (CLI11) once more.
#pragma once

namespace rk::cli {

int rasterkit_main(int argc, char** argv);

}  // namespace rk::cli
