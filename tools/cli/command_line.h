// The small command-line conventions every Versor program shares: a usage error names the program
// and points at --help, an option's value is the next argument, and a failure is a message and
// exit status 2, never an abort.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <utility>
#include <vector>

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

// Calls on_argument(arg, value) for each argument after the program's name, where value() is the
// option's value (the next argument; a usage error with `status` when there is none). --help and
// -h print `usage` to stdout and exit with status 0.
template <class OnArgument>
void for_each_argument(int argc, char** argv, const char* program, const char* usage, int status,
                       OnArgument&& on_argument) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(usage, stdout);
      std::exit(0);
    }
    on_argument(arg, [&] { return option_value(argc, argv, i, program, status); });
  }
}

// One of the named values of an option, or a usage error listing the names ("--pipeline wants
// forward or deferred, got 'x'").
template <class T>
T choice_value(const std::string& option, const std::string& text,
               const std::vector<std::pair<const char*, T>>& choices, const char* program,
               int status) {
  std::string listed;
  for (size_t i = 0; i < choices.size(); ++i) {
    if (text == choices[i].first) return choices[i].second;
    listed += (i == 0                    ? ""
               : i + 1 == choices.size() ? " or "
                                         : ", ") +
              std::string(choices[i].first);
  }
  usage_error(program, option + " wants " + listed + ", got '" + text + "'", status);
}

// An option's value as a whole number from `least` to `most`, or as a real number (finite) from
// `least` to `most`; otherwise a usage error "OPTION wants WHAT, got 'TEXT'".
inline long whole_value(const std::string& option, const std::string& text, const std::string& what,
                        long least, long most, const char* program, int status) {
  char* end = nullptr;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < least || n > most)
    usage_error(program, option + " wants " + what + ", got '" + text + "'", status);
  return n;
}
inline float real_value(const std::string& option, const std::string& text, const std::string& what,
                        float least, float most, const char* program, int status) {
  char* end = nullptr;
  const float x = std::strtof(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(x) || !(x >= least) || !(x <= most))
    usage_error(program, option + " wants " + what + ", got '" + text + "'", status);
  return x;
}

// "a whole number from LEAST to MOST", as count_value's messages say it.
inline std::string whole_number_from(long least, long most) {
  return "a whole number from " + std::to_string(least) + " to " + std::to_string(most);
}

// A count or index option's value: a whole number from `least` to `most`; a usage error naming
// the option otherwise.
inline int count_value(const std::string& option, const std::string& text, const char* program,
                       int status, long most = 1000000, long least = 0) {
  return int(
      whole_value(option, text, whole_number_from(least, most), least, most, program, status));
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
