// landmarker: the one command-line tool. The subcommands live in tools/commands/, one per file.
#include "cli.h"

int main(int argc, char** argv) { return landmarker::cli::Main(argc, argv); }
