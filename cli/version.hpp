// SPDX-License-Identifier: GPL-2.0-or-later
// cli/version.hpp: what `mathc-verify --version` prints.
#pragma once

#include <string>

namespace mathc::cli {

/// The version, the git commit the program was built from, and the versions of GiNaC, CLN, FLINT and Eigen it was
/// built with; two lines. Defined in a file written at build time (cli/version_info.cmake).
std::string version_text();

}  // namespace mathc::cli
