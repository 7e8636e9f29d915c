// The shared main() of the command-line tools: parse the options, answer
// --help, run, and turn any exception into "NAME: message" with status 1
// (status 2 for a bad command line, as the parser reports it).
#pragma once

#include <cstdio>
#include <exception>

namespace flatslide {

template <class Options, class Parse, class Help, class Run>
int cli_main(const char* name, int argc, char** argv, Parse parse, Help help, Run run) {
  Options options;
  bool want_help = false;
  try {
    if (!parse(argc, argv, options, want_help)) return 2;
    if (want_help) {
      help();
      return 0;
    }
    return run(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 1;
  }
}

}  // namespace flatslide
