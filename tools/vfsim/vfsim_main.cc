// The vfsim program: its command line is vfsim::Main (tools/vfsim/cli.h).
#include "tools/vfsim/cli.h"

int main(int argc, char** argv) { return vfsim::Main(argc, argv); }
