// The splkit program: one executable, subcommands (DESIGN.md, command-line contract). Each subcommand is a
// Command (Command.h) beside what it runs; CommandLine.h parses the command line and reports errors.

#include <iostream>

#include "modules/app/CommandLine.h"

#ifndef SPLKIT_VERSION
#define SPLKIT_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  return splkit::runCommandLine(argc, argv, std::cout, std::cerr, SPLKIT_VERSION);
}
