// vfsim's whole command line as a function, for a program of one's own:
// register laws (or link a plugin's code in), then hand over argc and argv.
//
//   int main(int argc, char** argv) {
//     vfsim::RegisterLaw<MyParams, MyLaw>("my_law", "...");
//     return vfsim::Main(argc, argv);
//   }
//
// Returns the exit code: 0 success, 2 bad input, 3 a run stopped on a fault
// or was interrupted, 1 cannot render or an internal error. It installs
// vfsim's SIGINT/SIGTERM handlers (Ctrl-C stops the runs at their next tick).
#pragma once

namespace vfsim {

int Main(int argc, char** argv);

}  // namespace vfsim
