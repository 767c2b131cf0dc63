// A build step, not a shipped tool: writes hoopd/msg/State's IDL (io/status/state_idl.hpp) to
// the file its one argument names, for idlc (io/dds/CMakeLists.txt). It lives beside the table
// it reads because io/dds, which needs its output, sits below tools/.

#include <cstdio>
#include <exception>
#include <fstream>

#include "io/status/state_idl.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.idl\n", argc > 0 ? argv[0] : "hoop_state_idl");
    return 2;
  }
  try {
    const std::string text = hoop::status::state_idl();
    std::ofstream out(argv[1], std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::fprintf(stderr, "hoop_state_idl: cannot write %s\n", argv[1]);
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hoop_state_idl: %s\n", e.what());
    return 1;
  }
  return 0;
}
