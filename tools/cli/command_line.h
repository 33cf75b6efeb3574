// The small command-line conventions every Versor program shares: a usage error names the program
// and points at --help, and an option's value is the next argument.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace versor::cli {

// Prints "PROGRAM: MESSAGE" and "(see PROGRAM --help)" to stderr and exits with `status`.
[[noreturn]] inline void usage_error(const char* program, const std::string& message, int status) {
  std::fprintf(stderr, "%s: %s\n(see %s --help)\n", program, message.c_str(), program);
  std::exit(status);
}

// The argument after argv[i], the value of the option argv[i]; advances i. A usage error when the
// option is the last argument.
inline std::string option_value(int argc, char** argv, int& i, const char* program, int status) {
  if (i + 1 >= argc) usage_error(program, std::string(argv[i]) + " needs a value", status);
  return argv[++i];
}

}  // namespace versor::cli
