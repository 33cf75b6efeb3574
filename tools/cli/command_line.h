// The small command-line conventions every Versor program shares: a usage error names the program
// and points at --help, an option's value is the next argument, and a failure is a message and
// exit status 2, never an abort.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "versor/error.h"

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

// A count or index option's value: a whole number from `least` to `most`; a usage error naming
// the option otherwise.
inline int count_value(const std::string& option, const std::string& text, const char* program,
                       int status, long most = 1000000, long least = 0) {
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < least || n > most)
    usage_error(program,
                option + " wants a whole number from " + std::to_string(least) + " to " +
                    std::to_string(most) + ", got '" + text + "'",
                status);
  return int(n);
}

// Runs the program's work and returns its exit status; a versor::Error or any other exception
// becomes "PROGRAM: message" on stderr and exit status 2.
template <class Body>
int run_reporting_errors(const char* program, Body&& body) {
  try {
    return body();
  } catch (const versor::Error& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
  } catch (const std::exception& e) {
    // Not an error Versor anticipated (those are versor::Error): still a message, not an abort.
    std::fprintf(stderr, "%s: unexpected error: %s\n", program, e.what());
  }
  return 2;
}

}  // namespace versor::cli
