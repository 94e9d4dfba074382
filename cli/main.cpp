// SPDX-License-Identifier: GPL-2.0-or-later
// cli/main.cpp: the mathc-verify executable.
#include "cli/cli.hpp"

int main(int argc, char** argv) { return mathc::cli::main(argc, argv); }
